#include "cpm/reference/irsu/run.hpp"

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "cpm/capture/pcap_writer.hpp"
#include "cpm/output/format.hpp"
#include "cpm/output/gnuplot.hpp"
#include "cpm/output/staged_directory.hpp"
#include "cpm/reference/irsu/radio.hpp"

namespace cpm::reference::irsu {

namespace {

using output::format;

const char* kind_name(scene::Kind k) { return scene::to_string(k).data(); }

nlohmann::json to_json(const Metrics& m, const MetricsOptions& mo, const scene::Scenario& sc, const IrsuOptions& o,
                       std::size_t steps) {
  nlohmann::json j;
  j["scenario"] = sc.name;
  j["seed"] = sc.seed;
  j["cpm_version"] = o.cpm_version;
  j["steps"] = steps;
  j["step_s"] = o.step_s;
  j["ground_truth"] = {{"rate_hz", 1.0 / mo.sample_period_s}, {"rtk_sigma_m", mo.rtk_sigma_m}, {"gate_m", mo.gate_m}};
  j["position_rmse_m"] = m.rmse_m;
  j["mean_nees"] = m.mean_nees;
  j["samples"] = m.samples;
  j["missed"] = m.missed;
  j["bands"] = nlohmann::json::array();
  for (const auto& b : m.bands)
    j["bands"].push_back({{"from_m", b.from_m},
                          {"to_m", b.to_m},
                          {"samples", b.samples},
                          {"missed", b.missed},
                          {"rmse_m", b.rmse_m},
                          {"mean_nees", b.mean_nees}});
  j["road_users"] = nlohmann::json::array();
  nlohmann::json range = nlohmann::json::object();
  for (const auto& u : m.road_users) {
    nlohmann::json r{{"name", u.name},
                     {"class", kind_name(u.kind)},
                     {"samples", u.samples},
                     {"missed", u.missed},
                     {"rmse_m", u.rmse_m},
                     {"mean_nees", u.mean_nees},
                     {"present_steps", u.present_steps},
                     {"tracked_steps", u.tracked_steps},
                     {"labels", u.labels},
                     {"label_switches", u.label_switches},
                     {"approached", u.approached}};
    r["first_tracked_s"] = u.first_tracked_s ? nlohmann::json(*u.first_tracked_s) : nlohmann::json(nullptr);
    r["detection_range_m"] = u.detection_range_m ? nlohmann::json(*u.detection_range_m) : nlohmann::json(nullptr);
    j["road_users"].push_back(r);
    // Per class, only road users that came from farther away: the others were tracked where
    // they appeared, which says nothing about range.
    if (u.approached && u.detection_range_m) {
      auto& c = range[kind_name(u.kind)];
      if (c.is_null() || c.get<double>() < *u.detection_range_m) c = *u.detection_range_m;
    }
  }
  j["detection_range_m"] = range;
  j["false_track_steps"] = m.false_track_steps;
  j["track_steps"] = m.track_steps;
  j["cpms"] = m.cpms;
  j["cpm_bytes"] = m.cpm_bytes;
  return j;
}

/// gnuplot's data of one polygon (closed) per block.
void polygon(std::string& out, const std::vector<scene::Vec2>& pts) {
  for (const auto& p : pts) out += format("%.3f,%.3f\n", p.x, p.y);
  if (!pts.empty()) out += format("%.3f,%.3f\n", pts.front().x, pts.front().y);
  out += "\n\n";
}

}  // namespace

RunSummary run(const scene::Scenario& scenario, const RunOptions& options) {
  output::StagedDirectory st(options.output, "irsu");  // before the run: fail fast
  IrsuOptions io;
  io.cpm_version = options.cpm_version;
  Irsu irsu(scenario, io);
  MetricsOptions mo;
  mo.seed = scenario.seed + 1;
  MetricsRecorder rec(scenario, mo);

  std::string truth = "t,id,class,x,y\n";
  std::string detections = "t,camera,class,score,x,y,cov_xx,cov_xy,cov_yy,points\n";
  std::string tracks = "t,label,class,x,y,cov_xx,cov_xy,cov_yy\n";
  capture::Bytes pcap;
  capture::PcapWriter writer(pcap);
  if (auto s = writer.write_header(); !s) throw std::runtime_error("irsu: cpm.pcap: " + s.error);
  // The step whose camera view is drawn: the middle of the run (the first with a box from then on).
  std::optional<Step> shown;
  std::string birdseye_tracks;
  std::size_t steps = 0;
  double farthest_m = 0;
  while (!irsu.done()) {
    Step s = irsu.step();
    ++steps;
    for (const auto& t : s.truth) farthest_m = std::max(farthest_m, t.position_m.norm());
    for (const auto& t : s.truth)
      truth += format("%.1f,%s,%s,%.3f,%.3f\n", s.t_s, scenario.road_users[t.road_user].name.c_str(), kind_name(t.kind),
                      t.position_m.x(), t.position_m.y());
    for (const auto& d : s.detector.detections)
      detections +=
          format("%.1f,%s,%s,%.3f,%.3f,%.3f,%.6f,%.6f,%.6f,%d\n", s.t_s, io.rig.cameras[d.camera].name.c_str(),
                 kind_name(d.kind), d.score, d.position_m.x(), d.position_m.y(), d.covariance_m2(0, 0),
                 d.covariance_m2(0, 1), d.covariance_m2(1, 1), d.points);
    for (const auto& t : s.tracks)
      tracks += format("%.1f,%llu,%s,%.3f,%.3f,%.6f,%.6f,%.6f\n", s.t_s, static_cast<unsigned long long>(t.label),
                       kind_name(t.kind), t.state(0), t.state(1), t.position_covariance(0, 0),
                       t.position_covariance(0, 1), t.position_covariance(1, 1));
    for (const auto& c : s.cpms) {
      const auto f = radio_frame(c, io);
      if (f.empty()) throw std::runtime_error("irsu: a CPM too large for one frame");
      if (auto w = writer.write(capture_timestamp(c.capture_unix_s), f); !w)
        throw std::runtime_error("irsu: cpm.pcap: " + w.error);
    }
    if (!shown && s.t_s >= scenario.duration_s / 2) {
      bool any = false;
      for (const auto& b : s.boxes) any = any || !b.empty();
      if (any) shown = s;
    }
    rec.add(s);
  }
  const Metrics m = rec.finish();

  st.write("cpm.pcap", std::string(pcap.begin(), pcap.end()));
  st.write("truth.csv", truth);
  st.write("detections.csv", detections);
  st.write("tracks.csv", tracks);
  st.write("metrics.json", to_json(m, mo, scenario, io, steps).dump(2) + "\n");

  if (options.figures) {
    // Bird's-eye view: buildings, the cameras' fields of view, truth lines, tracks by label.
    std::string geo;
    for (const auto& b : scenario.buildings) polygon(geo, b.footprint_m);
    st.write("fig-birdseye-buildings.dat", geo);
    std::string fov;
    for (const auto& c : io.rig.cameras) {
      // As far out as the road users go, so that the rays do not set the plot's scale.
      const double r = std::max(10.0, farthest_m + 2), y0 = c.mount.yaw_deg, h = c.hfov_deg / 2;
      for (double a : {y0 + h, y0 - h}) {
        const double rad = a * M_PI / 180;
        fov += format("0,0\n%.3f,%.3f\n\n\n", r * std::cos(rad), r * std::sin(rad));
      }
    }
    st.write("fig-birdseye-fov.dat", fov);
    std::string errs;
    for (const auto& sm : rec.samples())
      if (sm.tracked)
        errs += format("%.3f,%.4f,%s\n", sm.distance_m, sm.error_m, scenario.road_users[sm.road_user].name.c_str());
    st.write("fig-error-vs-distance.dat", errs);
    std::ostringstream gp;
    gp << "set terminal pngcairo size 1000,800 font 'sans,10'\nset output 'fig-birdseye.png'\n"
       << "set datafile separator ','\nset size ratio -1\nset grid\nset key outside right\n"
       << "set xlabel 'x East (m)'\nset ylabel 'y North (m)'\n"
       << "set title \"" << scenario.name << ": tracks (points, by label) against ground truth (lines), IRSU frame\"\n"
       << "plot 'truth.csv' every ::1 using 4:5 with points pt 7 ps 0.15 lc rgb 'black' title 'truth', \\\n"
       << "     'tracks.csv' every ::1 using 4:5:2 with points pt 7 ps 0.3 lc variable title 'tracks', \\\n"
       << "     'fig-birdseye-buildings.dat' using 1:2 with lines lw 2 lc rgb 'gray30' title 'buildings' noenhanced, "
          "\\\n"
       << "     'fig-birdseye-fov.dat' using 1:2 with lines dt 2 lc rgb 'gray60' title 'camera fields of view', \\\n"
       << "     '+' using (0):(0) every ::0::0 with points pt 5 ps 1.5 lc rgb 'red' title 'IRSU'\n";
    st.write("fig-birdseye.gp", gp.str());
    st.path("fig-birdseye.png");
    output::run_gnuplot(st, options.gnuplot, "fig-birdseye.gp");

    std::ostringstream ge;
    ge << "set terminal pngcairo size 900,500 font 'sans,10'\nset output 'fig-error-vs-distance.png'\n"
       << "set datafile separator ','\nset grid\nset xlabel 'distance from the IRSU (m)'\nset ylabel 'position error "
          "(m)'\n"
       << "set yrange [0:0.5<*]\n"  // the paper's 0.4 m line inside the plot
       << "set title \"" << scenario.name << ": track error at the 1 Hz ground-truth samples (RMSE "
       << format("%.3f", m.rmse_m) << " m)\"\n"
       << "plot 'fig-error-vs-distance.dat' using 1:2 with points pt 7 ps 0.6 title 'samples', 0.4 lw 2 title "
          "'paper: RMSE < 0.4 m'\n";
    st.write("fig-error-vs-distance.gp", ge.str());
    st.path("fig-error-vs-distance.png");
    output::run_gnuplot(st, options.gnuplot, "fig-error-vs-distance.gp");

    // One camera image: projected lidar returns coloured by range, the classifier's boxes.
    std::string pts, boxes;
    std::size_t cam = 0;
    std::ostringstream gc;
    if (shown) {
      for (std::size_t i = 0; i < shown->boxes.size(); ++i)
        if (!shown->boxes[i].empty()) {
          cam = i;
          break;
        }
      const auto& c = io.rig.cameras[cam];
      for (const auto& p : shown->scan)
        if (auto px = c.project(p.position_m)) pts += format("%.1f,%.1f,%.2f\n", px->x(), px->y(), p.range_m);
      int n = 0;
      for (const auto& b : shown->boxes[cam]) {
        ++n;
        gc << "set object " << n << " rect from " << b.u_min << "," << b.v_min << " to " << b.u_max << "," << b.v_max
           << " fs empty border lc rgb '" << (b.road_user < 0 ? "red" : "green") << "' lw 2\n"
           << "set label " << n << " '" << kind_name(b.kind) << format(" %.2f", b.score) << "' at " << b.u_min << ","
           << b.v_min - 8 << " tc rgb 'white'\n";
      }
    }
    st.write("fig-camera.dat", pts);
    const auto& c = io.rig.cameras[cam];
    std::ostringstream head;
    head << "set terminal pngcairo size 1280,960 font 'sans,12'\nset output 'fig-camera.png'\n"
         << "set object 1000 rect from graph 0,0 to graph 1,1 behind fc rgb 'black' fs solid\n"
         << "set xrange [0:" << c.width_px << "]\nset yrange [" << c.height_px << ":0]\nset size ratio -1\n"
         << "set datafile separator ','\nset cblabel 'lidar range (m)'\nset palette rgb 33,13,10\nunset key\n"
         << "set title \"" << scenario.name << ", " << c.name << format(", t = %.1f s", shown ? shown->t_s : 0.0)
         << ": lidar returns projected into the image, the classifier's boxes (green: true, red: false)\"\n";
    std::string plot =
        pts.empty() ? "plot 1/0\n" : "plot 'fig-camera.dat' using 1:2:3 with points pt 7 ps 0.4 lc palette\n";
    st.write("fig-camera.gp", head.str() + gc.str() + plot);
    st.path("fig-camera.png");
    output::run_gnuplot(st, options.gnuplot, "fig-camera.gp");
  }
  RunSummary out;
  out.metrics = m;
  out.steps = steps;
  out.files = st.commit();
  return out;
}

}  // namespace cpm::reference::irsu
