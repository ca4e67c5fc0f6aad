// cpm-reference: the studies of the reference cooperative-perception pipeline
// (docs/estimation.md, docs/tracking.md). Exit status: 0 done; 2 usage error or
// a study that could not complete (nothing is written then).
#include <malloc.h>
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <string>

#include "cli.hpp"
#include "cpm/reference/irsu/run.hpp"
#include "cpm/reference/scenario/run.hpp"
#include "cpm/reference/scene.hpp"
#include "cpm/reference/track_study.hpp"
#include "io.hpp"
#include "transform_study.hpp"

namespace {

using namespace cpm::tools;
namespace study = cpm::reference::study;

}  // namespace

int main(int argc, char** argv) {
  // The simulations allocate and free point clouds of megabytes every 100 ms step. Above glibc's
  // mmap threshold each goes back to the kernel and its pages fault in anew on the next step,
  // which in a virtual machine cost more than the simulation (urban-corner: 1.04 s against
  // 0.27 s, docs/benchmarks.md). Kept in the heap instead.
  // (A block of 8 MB or more, such as the planner's state arrays, still gets its own pages: the
  // kernel maps them lazily, zeroed.)
  mallopt(M_MMAP_THRESHOLD, 8 << 20);
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
  ignore_output_signals();
  CLI::App app{
      "The studies of the reference cooperative-perception pipeline built on the CPM codec.\n"
      "Exit status: 0 done; 2 usage error, or a study that could not complete (it then leaves no output files).",
      "cpm-reference"};
  one_line_usage_errors(app);
  app.require_subcommand(1);

  auto* ts = app.add_subcommand(
      "transform-study",
      "The paper's numerical study of the object transformation (Table I, Figs 9 and 10) through real CPMs:\n"
      "a sensing station at (100 m, 100 m) facing East (an IRSU in v2i, a CAV in v2v) sends every 100 ms a CPM\n"
      "with 20 static objects 5 .. 100 m ahead of it (sigma 0.5 m, 6 deg); the receiving CAV, driving East from\n"
      "(0 m, 75 m) at 2 m/s, decodes it and transforms each object into its own frame (unscented transform over\n"
      "both poses and the object). Writes into DIR: ellipses.csv (one row per time, object and sigma setting),\n"
      "summary.json (the paper's claims, UT vs linearisation vs Monte Carlo, where the Gaussian breaks down),\n"
      "fig-testN-ellipses.png (also -by-position) and fig-banana.png with their gnuplot sources.");
  study::Options o;
  std::string study_case, output;
  ts->add_option("--test", o.test,
                 "1: the CAV's sigma_heading 0.05, 0.5, 1, 1.5, 2 deg (sigma_pos 0.25 m); "
                 "2: its sigma_pos 0.005, 0.25, 0.5, 0.75, 1 m (sigma_heading 0.5 deg)")
      ->required()
      ->check(CLI::IsMember({1, 2}));
  ts->add_option("--case", study_case,
                 "v2i: the sensing station is an IRSU (sigma 0.005 m, epsilon heading); "
                 "v2v: a CAV with the receiving CAV's uncertainty")
      ->required()
      ->check(CLI::IsMember({"v2i", "v2v"}));
  ts->add_option("--cpm-version", o.cpm_version, "1: TR 103 562 CPMs, 2: TS 103 324 CPMs")
      ->check(CLI::IsMember({1, 2}))
      ->capture_default_str();
  ts->add_option("--output", output, "Directory for the outputs (created if missing)")->required()->type_name("DIR");
  ts->add_option("--duration", o.duration_s, "Seconds of driving (the CAV ends at x = 2 * duration)")
      ->check(CLI::Range(0.0, 600.0))
      ->capture_default_str();
  ts->add_option("--samples", o.monte_carlo_samples, "Monte Carlo samples per comparison")
      ->check(CLI::Range(100, 10'000'000))
      ->capture_default_str();
  ts->add_option("--seed", o.seed, "Seed of the Monte Carlo comparisons")->capture_default_str();
  bool no_figures = false;
  ts->add_flag("--no-figures", no_figures, "Do not draw the figures (no gnuplot needed)");
  ts->add_option("--gnuplot", o.gnuplot, "The gnuplot program")->capture_default_str();

  auto* tr = app.add_subcommand(
      "track-study",
      "The GM-PHD tracker (reference/tracking: constant-velocity prediction, Kalman update, measurement-driven\n"
      "birth, pruning and merging, labels) on a simulated scenario: vo-ma-2006 is the linear example of Vo & Ma\n"
      "(2006): [-1000, 1000]^2 m, 100 scans of 1 s, p_D 0.98, 50 clutter points per scan on average, three\n"
      "targets, one spawned at k = 66; crossing has two targets crossing. Writes into DIR truth.csv (t,id,x,y),\n"
      "estimates.csv (t,label,x,y) and ospa.csv (t,ospa,cardinality_truth,cardinality_estimate; OSPA c = 100 m,\n"
      "p = 1); prints the mean OSPA and cardinality error. docs/tracking.md has the parameters.");
  cpm::reference::TrackStudyOptions to;
  std::string track_output;
  tr->add_option("--scenario", to.scenario, "The scenario")
      ->check(CLI::IsMember(cpm::reference::track_study_scenarios()))
      ->capture_default_str();
  tr->add_option("--seed", to.seed, "Seed of the simulation (truth noise, detections, clutter)")->capture_default_str();
  tr->add_option("--output", track_output, "Directory for the outputs (created if missing)")
      ->required()
      ->type_name("DIR");

  auto* ir = app.add_subcommand(
      "irsu",
      "The reference IRSU on a scenario file (reference/scene/README.md): a 16-beam lidar and two cameras 45 deg\n"
      "apart simulated against the scene, the camera-lidar detector, a GM-PHD tracker per class and CPMs at 10 Hz.\n"
      "Writes into DIR cpm.pcap (the broadcast: Ethernet + GeoNetworking + BTP-B), truth.csv (t,id,class,x,y),\n"
      "detections.csv, tracks.csv (t,label,class,x,y,cov_xx,cov_xy,cov_yy), metrics.json (position RMSE against\n"
      "1 Hz ground truth per distance band, NEES, detection range, labels per road user) and the figures\n"
      "fig-camera.png, fig-birdseye.png, fig-error-vs-distance.png with their gnuplot sources; x East, y North in\n"
      "metres from the IRSU (reference/irsu/README.md). A scenario file that is not valid: exit 2, naming the member.");
  std::string scenario_file, irsu_output, irsu_gnuplot = "gnuplot";
  int irsu_version = 2;
  bool irsu_no_figures = false;
  ir->add_option("--scenario", scenario_file,
                 "The scenario file (JSON), e.g. reference/scene/scenarios/carpark-figure-eight.json")
      ->required()
      ->type_name("FILE");
  ir->add_option("--cpm-version", irsu_version, "1: TR 103 562 CPMs, 2: TS 103 324 CPMs")
      ->check(CLI::IsMember({1, 2}))
      ->capture_default_str();
  ir->add_option("--output", irsu_output, "Directory for the outputs (created if missing)")
      ->required()
      ->type_name("DIR");
  ir->add_flag("--no-figures", irsu_no_figures, "Do not draw the figures (no gnuplot needed)");
  ir->add_option("--gnuplot", irsu_gnuplot, "The gnuplot program")->capture_default_str();

  auto* sc = app.add_subcommand(
      "scenario",
      "A reference CAV scenario (reference/scenario/README.md): the IRSU senses the scene and broadcasts CPMs,\n"
      "the CAV receives them over an emulated V2X link, tracks and predicts the road users, and plans (cost map,\n"
      "hybrid A*) and drives. NAME is a bundled scenario (--list) or a scenario file. Writes into DIR\n"
      "trajectories.csv (t,actor,x,y,heading_deg,speed), cav_tracks.csv (t,label,class,x,y,cov_xx,cov_xy,cov_yy),\n"
      "scene.json, metrics.json, cpm.pcap and the figures fig-birdseye.png, fig-costmap.png, fig-speed.png; x East,\n"
      "y North in metres from the IRSU. A scenario that is not valid: exit 2, naming the member.");
  std::string scenario_name, scenario_output, scenario_gnuplot = "gnuplot";
  std::uint64_t scenario_seed = 0;
  bool scenario_list = false, scenario_no_figures = false, scenario_trace = false;
  sc->add_option("NAME", scenario_name, "A bundled scenario's name, or a scenario file (.json)");
  sc->add_flag("--list", scenario_list, "List the bundled scenarios and exit");
  sc->add_option("--seed", scenario_seed, "Added to every noise's seed: another draw, the same scenario")
      ->capture_default_str();
  sc->add_option("--output", scenario_output, "Directory for the outputs (created if missing)")->type_name("DIR");
  sc->add_flag("--no-figures", scenario_no_figures, "Do not draw the figures (no gnuplot needed)");
  sc->add_option("--gnuplot", scenario_gnuplot, "The gnuplot program")->capture_default_str();
  sc->add_flag("--trace", scenario_trace, "Each step the planner fails or the CAV has a stop point: why, on stderr");

  try {
    app.parse(argc, argv);
    if (*sc && !scenario_list && (scenario_name.empty() || scenario_output.empty()))
      throw CLI::RequiredError(scenario_name.empty() ? "NAME" : "--output");
  } catch (const CLI::ParseError& e) {
    int rc = app.exit(e);
    return rc == 0 ? kOk : kUsage;
  }
  try {
    if (*ts) {
      o.study_case = study_case == "v2v" ? study::Case::v2v : study::Case::v2i;
      o.figures = !no_figures;
      const auto out = study::run(o, output);
      std::fprintf(stderr, "cpm-reference transform-study: test %d, %s, CPM v%d: %zu rows\n", o.test,
                   study_case.c_str(), o.cpm_version, out.rows);
      for (const auto& f : out.files) std::printf("%s\n", f.string().c_str());
    } else if (*ir) {
      std::string err;
      const auto text = read_all(scenario_file, err);
      if (!text) throw std::runtime_error(scenario_file + ": " + err);
      const auto parsed = cpm::reference::scene::parse(*text);
      if (!parsed) throw std::runtime_error(scenario_file + ": " + parsed.error->to_string());
      namespace irsu = cpm::reference::irsu;
      irsu::RunOptions ro;
      ro.cpm_version = irsu_version;
      ro.output = irsu_output;
      ro.figures = !irsu_no_figures;
      ro.gnuplot = irsu_gnuplot;
      const auto r = irsu::run(*parsed.scenario, ro);
      const auto& m = r.metrics;
      std::fprintf(stderr,
                   "cpm-reference irsu: %s, CPM v%d: %zu steps, %d CPMs; position RMSE %.3f m over %d samples "
                   "(%d missed), mean NEES %.2f\n",
                   parsed.scenario->name.c_str(), irsu_version, r.steps, m.cpms, m.rmse_m, m.samples - m.missed,
                   m.missed, m.mean_nees);
      for (const auto& f : r.files) std::printf("%s\n", f.string().c_str());
    } else if (*sc) {
      namespace scn = cpm::reference::scenario;
      if (scenario_list) {
        std::string list;
        for (const auto& b : scn::bundled(CPM_CAV_SCENARIOS_DIR)) list += b.name + "  " + b.summary + "\n";
        std::string err;
        if (!write_stdout(list, err)) throw std::runtime_error(err.empty() ? "standard output" : err);
        return kOk;
      }
      // A name without a folder or an extension is a bundled scenario.
      const bool bundled_name =
          scenario_name.find('/') == std::string::npos && std::filesystem::path(scenario_name).extension() != ".json";
      const std::string file =
          bundled_name ? std::string(CPM_CAV_SCENARIOS_DIR) + "/" + scenario_name + ".json" : scenario_name;
      if (bundled_name && !std::filesystem::exists(file))
        throw std::runtime_error("scenario \"" + scenario_name + "\" is not bundled (--list names them)");
      auto parsed = scn::load(file);
      if (!parsed) throw std::runtime_error((bundled_name ? scenario_name : file) + ": " + parsed.error->to_string());
      scn::RunOptions ro;
      ro.seed = scenario_seed;
      ro.output = scenario_output;
      ro.figures = !scenario_no_figures;
      ro.gnuplot = scenario_gnuplot;
      ro.trace = scenario_trace;
      const auto r = scn::run(*parsed.definition, ro);
      std::fprintf(stderr, "cpm-reference scenario: %s, seed %llu: %zu steps, %zu CPMs on the air\n",
                   parsed.definition->name.c_str(), static_cast<unsigned long long>(scenario_seed), r.steps,
                   r.metrics["v2x"]["cpms_on_air"].get<std::size_t>());
      for (const auto& f : r.files) std::printf("%s\n", f.string().c_str());
    } else if (*tr) {
      to.output = track_output;
      const auto s = cpm::reference::run_track_study(to);
      std::fprintf(stderr,
                   "cpm-reference track-study: %s, seed %llu: %zu steps, mean OSPA %.3f m (c = %g m, p = %g), "
                   "mean |cardinality error| %.3f, %zu labels\n",
                   to.scenario.c_str(), static_cast<unsigned long long>(to.seed), s.steps, s.mean_ospa, s.ospa_c,
                   s.ospa_p, s.mean_abs_cardinality_error, s.labels);
      for (const char* f : {"truth.csv", "estimates.csv", "ospa.csv"})
        std::printf("%s\n", (std::filesystem::path(track_output) / f).string().c_str());
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "cpm-reference: %s\n", e.what());
    return kUsage;
  }
  // The list of files on stdout: a write error is an I/O error (the files are written).
  std::string err;
  if (!write_stdout("", err)) {
    if (!err.empty()) std::fprintf(stderr, "cpm-reference: %s\n", err.c_str());
    return kUsage;
  }
  return kOk;
}
