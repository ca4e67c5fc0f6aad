#include "cpm/reference/scenario/run.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "cpm/output/format.hpp"
#include "cpm/output/gnuplot.hpp"
#include "cpm/output/staged_directory.hpp"

namespace cpm::reference::scenario {

namespace {

constexpr double kDeg = std::numbers::pi / 180;

using output::format;

const char* class_name(RoadUserClass c) { return to_string(c).data(); }  // string literals

nlohmann::json xy(const Eigen::Vector2d& p) {
  return {std::round(p.x() * 1000) / 1000, std::round(p.y() * 1000) / 1000};
}

bool segments_cross(scene::Vec2 a, scene::Vec2 b, scene::Vec2 c, scene::Vec2 d) {
  auto cross = [](scene::Vec2 o, scene::Vec2 p, scene::Vec2 q) {
    return (p.x - o.x) * (q.y - o.y) - (p.y - o.y) * (q.x - o.x);
  };
  const double d1 = cross(c, d, a), d2 = cross(c, d, b), d3 = cross(a, b, c), d4 = cross(a, b, d);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0));
}

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(std::min<double>(v.size() - 1, std::floor(q * (v.size() - 1) + 0.5)))];
}

}  // namespace

double footprint_distance(double cx, double cy, double heading_deg, double length, double width, double px, double py) {
  const double h = heading_deg * kDeg, dx = px - cx, dy = py - cy;
  const double lx = std::cos(h) * dx + std::sin(h) * dy, ly = -std::sin(h) * dx + std::cos(h) * dy;
  const double ox = std::max(0.0, std::abs(lx) - length / 2), oy = std::max(0.0, std::abs(ly) - width / 2);
  return std::hypot(ox, oy);
}

bool blocked(const std::vector<scene::Building>& buildings, scene::Vec2 a, scene::Vec2 b) {
  for (const auto& bl : buildings) {
    const auto& f = bl.footprint_m;
    for (std::size_t i = 0, j = f.size() - 1; i < f.size(); j = i++)
      if (segments_cross(a, b, f[j], f[i])) return true;
  }
  return false;
}

RunSummary run(const Definition& def, const RunOptions& options) {
  output::StagedDirectory st(options.output, "scenario");  // before the run: fail fast
  RunnerOptions ro;
  ro.seed = options.seed;
  Runner runner(def, ro);
  const auto& vp = runner.vehicle();

  std::string trajectories = "t,actor,x,y,heading_deg,speed\n";
  std::string tracks = "t,label,class,x,y,cov_xx,cov_xy,cov_yy\n";
  std::string paths = "t,x,y\n", speeds = "t,speed,stop_at_m,planned\n", cav_line, users_points;
  // The bird's-eye view's extent: where the road users and the IRSU are, and a margin.
  double lo_x = 0, hi_x = 0, lo_y = 0, hi_y = 0;
  std::size_t steps = 0;
  // Per road user: the CAV's first track of it, its first line of sight, the closest approach.
  struct Seen {
    double first_track_s = -1, first_track_distance_m = 0, first_sight_s = -1, min_distance_m = 1e9;
  };
  std::map<std::string, Seen> seen;
  std::vector<double> planning_ms;
  int planned = 0, replans = 0, reception_errors = 0;
  std::map<std::string, int> failures;
  double sigma_max = 0, max_speed = 0;
  std::vector<std::pair<double, double>> stops;  // [start, end] of the CAV at rest
  std::vector<nlohmann::json> sigma_series;
  StepRecord shown;
  bool have_shown = false;
  while (!runner.done()) {
    StepRecord r = runner.step();
    ++steps;
    const auto& cav = r.actors.front();
    for (const auto& a : r.actors)
      trajectories +=
          format("%.1f,%s,%.3f,%.3f,%.2f,%.3f\n", r.t_s, a.actor.c_str(), a.x, a.y, a.heading_deg, a.speed_mps);
    cav_line += format("%.3f,%.3f\n", cav.x, cav.y);
    for (std::size_t i = 1; i < r.actors.size(); ++i) {
      users_points += format("%.3f,%.3f\n", r.actors[i].x, r.actors[i].y);
      lo_x = std::min(lo_x, r.actors[i].x), hi_x = std::max(hi_x, r.actors[i].x);
      lo_y = std::min(lo_y, r.actors[i].y), hi_y = std::max(hi_y, r.actors[i].y);
    }
    for (const auto& t : r.tracks)
      tracks += format("%.1f,%llu,%s,%.3f,%.3f,%.6f,%.6f,%.6f\n", r.t_s, static_cast<unsigned long long>(t.label),
                       class_name(t.cls), t.state(0), t.state(1), t.cov(0, 0), t.cov(0, 1), t.cov(1, 1));
    for (std::size_t i = 1; i < r.actors.size(); ++i) {
      const auto& a = r.actors[i];
      auto& s = seen[a.actor];
      s.min_distance_m = std::min(s.min_distance_m,
                                  footprint_distance(cav.x, cav.y, cav.heading_deg, vp.length_m, vp.width_m, a.x, a.y));
      if (s.first_sight_s < 0 && !blocked(def.scene.buildings, {cav.x, cav.y}, {a.x, a.y})) s.first_sight_s = r.t_s;
      if (s.first_track_s < 0)
        for (const auto& t : r.tracks)
          if (std::hypot(t.state(0) - a.x, t.state(1) - a.y) < 1.5) {
            s.first_track_s = r.t_s;
            s.first_track_distance_m = std::hypot(cav.x - a.x, cav.y - a.y);
            break;
          }
    }
    if (r.planning_ms > 0) planning_ms.push_back(r.planning_ms), ++replans, planned += r.planned ? 1 : 0;
    if (!r.plan_failure.empty()) ++failures[r.plan_failure];
    if (options.trace && (!r.plan_failure.empty() || r.stop_at_m))
      std::fprintf(stderr, "t %.1f: plan %s; stop %s at %.2f m; %zu tracks\n", r.t_s,
                   r.plan_failure.empty() ? "found" : r.plan_failure.c_str(), r.stop_reason.c_str(),
                   r.stop_at_m.value_or(-1), r.tracks.size());
    reception_errors += r.reception_errors;
    sigma_max = std::max(sigma_max, r.sigma_position_m);
    max_speed = std::max(max_speed, cav.speed_mps);
    if (cav.speed_mps < 0.05) {
      if (stops.empty() || stops.back().second < r.t_s - 0.15) stops.push_back({r.t_s, r.t_s});
      stops.back().second = r.t_s;
    }
    speeds += format("%.1f,%.3f,%s,%d\n", r.t_s, cav.speed_mps, r.stop_at_m ? format("%.2f", *r.stop_at_m).c_str() : "",
                     r.planned ? 1 : 0);
    if (!r.path.empty() && std::lround(r.t_s * 10) % 10 == 0)
      for (const auto& q : r.path) paths += format("%.1f,%.3f,%.3f\n", r.t_s, q.x, q.y);
    // The figure's moment: the first step that stops for something, else the middle.
    // (By hand: the first step with a track, which the driver may not see yet.)
    const bool manual = !def.cav.manual_road_user.empty();
    if (manual ? !have_shown && !r.tracks.empty()
               : !r.path.empty() &&
                     (!have_shown || (shown.stop_reason.empty() && !r.stop_reason.empty() && r.stop_reason != "goal")))
      shown = r, have_shown = true;
  }

  nlohmann::json scene_json;
  scene_json["buildings"] = nlohmann::json::array();
  for (const auto& b : def.scene.buildings) {
    nlohmann::json poly = nlohmann::json::array();
    for (const auto& p : b.footprint_m) poly.push_back(xy({p.x, p.y}));
    scene_json["buildings"].push_back(poly);
  }
  scene_json["crosswalks"] = scene_json["stop_lines"] = scene_json["lane_centrelines"] = nlohmann::json::array();
  for (const auto& l : def.map.lanelets) {
    nlohmann::json line = nlohmann::json::array();
    for (const auto& p : l.crosswalk ? l.outline() : l.centreline(1.0)) line.push_back(xy(p));
    scene_json[l.crosswalk ? "crosswalks" : "lane_centrelines"].push_back(line);
  }
  for (const auto& s : def.map.stop_lines)
    scene_json["stop_lines"].push_back({xy(s.points.front()), xy(s.points.back())});
  scene_json["cav"] = {{"length", vp.length_m}, {"width", vp.width_m}};
  scene_json["irsu"] = {0.0, 0.0};

  nlohmann::json m;
  m["scenario"] = def.name;
  m["seed"] = options.seed;
  m["cpm_version"] = def.cpm_version;
  m["steps"] = steps;
  m["v2x"] = {{"enabled", def.cav.v2x.enabled},
              {"cpms_on_air", runner.link().on_air().size()},
              {"lost", runner.link().lost()},
              {"reception_errors", reception_errors}};
  m["cav"] = {{"driven", def.cav.manual_road_user.empty() ? "autonomous" : "by hand"}, {"max_speed_mps", max_speed}};
  nlohmann::json st_json = nlohmann::json::array();
  for (auto [a, b] : stops) st_json.push_back({{"from_s", a}, {"to_s", b}});
  m["cav"]["stops"] = st_json;
  m["localisation"] = {{"max_sigma_m", sigma_max}};
  if (replans > 0)
    m["planning"] = {{"replans", replans},
                     {"found", planned},
                     {"wall_ms_median", percentile(planning_ms, 0.5)},
                     {"wall_ms_p95", percentile(planning_ms, 0.95)},
                     {"failures", failures}};
  for (const auto& [name, s] : seen) {
    nlohmann::json u;
    u["first_track_s"] = s.first_track_s >= 0 ? nlohmann::json(s.first_track_s) : nlohmann::json(nullptr);
    u["first_track_distance_m"] =
        s.first_track_s >= 0 ? nlohmann::json(s.first_track_distance_m) : nlohmann::json(nullptr);
    u["first_line_of_sight_s"] = s.first_sight_s >= 0 ? nlohmann::json(s.first_sight_s) : nlohmann::json(nullptr);
    u["min_footprint_distance_m"] = s.min_distance_m;
    m["road_users"][name] = u;
  }

  st.write("cpm.pcap", [&] {
    const auto p = runner.link().pcap();
    return std::string(p.begin(), p.end());
  }());
  st.write("trajectories.csv", trajectories);
  st.write("cav_tracks.csv", tracks);
  st.write("scene.json", scene_json.dump(1) + "\n");
  st.write("metrics.json", m.dump(2) + "\n");

  if (options.figures) {
    std::string geo, lanes, walks;
    auto poly = [&](std::string& out, const std::vector<Eigen::Vector2d>& pts, bool close) {
      for (const auto& p : pts) out += format("%.3f,%.3f\n", p.x(), p.y());
      if (close && !pts.empty()) out += format("%.3f,%.3f\n", pts.front().x(), pts.front().y());
      out += "\n\n";
    };
    for (const auto& b : def.scene.buildings) {
      std::vector<Eigen::Vector2d> pts;
      for (const auto& p : b.footprint_m) pts.emplace_back(p.x, p.y);
      poly(geo, pts, true);
    }
    for (const auto& l : def.map.lanelets) {
      if (l.crosswalk) {
        poly(walks, l.outline(), true);
        continue;
      }
      poly(lanes, l.left.points, false);
      poly(lanes, l.right.points, false);
    }
    for (const auto& s : def.map.stop_lines) poly(walks, s.points, false);
    st.write("fig-map-buildings.dat", geo);
    st.write("fig-map-lanes.dat", lanes);
    st.write("fig-map-crossings.dat", walks);
    st.write("fig-paths.csv", paths);
    st.write("fig-speed.csv", speeds);
    // The 95 % ellipses of the shown step's tracks, and its path.
    std::string ellipses, path;
    const double k95 = std::sqrt(-2 * std::log(0.05));
    for (const auto& t : shown.tracks) {
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> e(t.cov.topLeftCorner<2, 2>());
      const Eigen::Matrix2d a = e.eigenvectors() * e.eigenvalues().cwiseMax(0).cwiseSqrt().asDiagonal() * k95;
      for (int i = 0; i <= 36; ++i) {
        const double th = i * 10 * kDeg;
        const Eigen::Vector2d p = t.state.head<2>() + a * Eigen::Vector2d(std::cos(th), std::sin(th));
        ellipses += format("%.3f,%.3f\n", p.x(), p.y());
      }
      ellipses += "\n\n";
    }
    for (const auto& q : shown.path) path += format("%.3f,%.3f\n", q.x, q.y);
    st.write("fig-birdseye-cav.dat", cav_line);
    st.write("fig-birdseye-users.dat", users_points);
    st.write("fig-birdseye-ellipses.dat", ellipses);
    st.write("fig-birdseye-path.dat", path);
    const std::string title = def.name + (def.cav.v2x.enabled ? "" : " (no V2X)");
    std::ostringstream gp;
    gp << "set terminal pngcairo size 1100,800 font 'sans,10'\nset output 'fig-birdseye.png'\n"
       << "set datafile separator ','\nset size ratio -1\nset grid\nset key outside right\n"
       << "set xlabel 'x East (m)'\nset ylabel 'y North (m)'\n"
       << format("set xrange [%.0f:%.0f]\nset yrange [%.0f:%.0f]\n", lo_x - 15, hi_x + 15, lo_y - 15, hi_y + 15)
       << "set title \"" << title << ": the CAV's path and tracks (95 % ellipses at t = " << format("%.1f", shown.t_s)
       << " s)\" noenhanced\n"
       << "plot 'fig-map-lanes.dat' using 1:2 with lines lc rgb 'gray70' title 'lane bounds', \\\n"
       << "     'fig-map-crossings.dat' using 1:2 with lines lw 2 lc rgb 'gray40' title 'crossings, stop lines', \\\n"
       << "     'fig-map-buildings.dat' using 1:2 with filledcurves closed fs solid 0.3 lc rgb 'gray30' title "
          "'buildings', \\\n"
       << "     'fig-birdseye-cav.dat' using 1:2 with lines lw 2 lc rgb 'blue' title 'CAV (driven)', \\\n"
       << "     'fig-birdseye-users.dat' using 1:2 with points pt 7 ps 0.2 lc rgb 'black' title 'road users (truth)', "
          "\\\n"
       << "     'cav_tracks.csv' every ::1 using 4:5 with points pt 7 ps 0.15 lc rgb 'orange' title 'CAV tracks', \\\n"
       << "     'fig-birdseye-ellipses.dat' using 1:2 with lines lw 1.5 lc rgb 'red' title '95 % ellipses', \\\n"
       << "     'fig-birdseye-path.dat' using 1:2 with lines lw 2 dt 2 lc rgb 'dark-green' title 'planned path', \\\n"
       << "     '+' using (0):(0) every ::0::0 with points pt 5 ps 1.5 lc rgb 'red' title 'IRSU'\n";
    st.write("fig-birdseye.gp", gp.str());
    st.path("fig-birdseye.png");
    output::run_gnuplot(st, options.gnuplot, "fig-birdseye.gp");

    std::ostringstream sp;
    sp << "set terminal pngcairo size 1000,500 font 'sans,10'\nset output 'fig-speed.png'\n"
       << "set datafile separator ','\nset grid\nset xlabel 't (s)'\nset ylabel 'speed (m/s)'\n"
       << "set title \"" << title << ": the CAV's speed\" noenhanced\n"
       << "plot 'fig-speed.csv' every ::1 using 1:2 with lines lw 2 lc rgb 'blue' title 'speed'\n";
    st.write("fig-speed.gp", sp.str());
    st.path("fig-speed.png");
    output::run_gnuplot(st, options.gnuplot, "fig-speed.gp");

    planning::Pose2 origin;
    if (const auto* grid = runner.costmap(&origin)) {
      // The last step's cost map in the world frame, every other cell.
      std::string cells;
      for (int j = 0; j < grid->height(); j += 2) {
        for (int i = 0; i < grid->width(); i += 2) {
          const double gx = (i + 0.5) * grid->resolution(), gy = (j + 0.5) * grid->resolution();
          const double x = origin.x + std::cos(origin.yaw) * gx - std::sin(origin.yaw) * gy;
          const double y = origin.y + std::sin(origin.yaw) * gx + std::cos(origin.yaw) * gy;
          cells += format("%.2f,%.2f,%d\n", x, y, grid->at(i, j));
        }
      }
      st.write("fig-costmap.csv", cells);
      std::ostringstream cp;
      cp << "set terminal pngcairo size 1100,500 font 'sans,10'\nset output 'fig-costmap.png'\n"
         << "set datafile separator ','\nset size ratio -1\nset xlabel 'x East (m)'\nset ylabel 'y North (m)'\n"
         << "set palette defined (0 'white', 120 'light-blue', 200 'orange', 254 'black')\nset cbrange [0:254]\n"
         << "set title \"" << title << ": the last step's cost map (254 lethal) and path\" noenhanced\n"
         << "plot 'fig-costmap.csv' using 1:2:3 with points pt 5 ps 0.35 lc palette notitle, \\\n"
         << "     'fig-paths.csv' every ::1 using 2:3 with points pt 7 ps 0.1 lc rgb 'dark-green' title 'paths (1 "
            "Hz)'\n";
      st.write("fig-costmap.gp", cp.str());
      st.path("fig-costmap.png");
      output::run_gnuplot(st, options.gnuplot, "fig-costmap.gp");
    }
  }
  RunSummary out;
  out.metrics = m;
  out.steps = steps;
  out.files = st.commit();
  return out;
}

}  // namespace cpm::reference::scenario
