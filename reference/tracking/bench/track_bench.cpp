// The tracking study over seeds 1..N: mean OSPA (c = 100 m, p = 1) and mean |cardinality
// error| per seed, and their means over the seeds (the table of docs/tracking.md).
//   cpm-track-bench [N] [SCENARIO]       (defaults: 10 vo-ma-2006)
// The CSV files of each run go to a temporary directory, removed at the end.
//   cpm-track-bench --birth-scan
// The choice of the birth model: birth_rate x sigma_velocity on the Vo & Ma scenario over
// seeds 101..130, held out from the seeds the table reports.
//   cpm-track-bench --crossing-labels [N]
// Label persistence on the crossing scenario over seeds 1..N (default 100), with the filter's
// sigma_v = 1 (the scenario's) and 5 (the paper's), by the criterion of the Crossing test.
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <set>
#include <string>

#include "cpm/reference/gm_phd.hpp"
#include "cpm/reference/track_study.hpp"
#include "cpm/reference/tracking_scenario.hpp"

using namespace cpm::reference;

namespace {

int birth_scan() {
  std::printf("| birth_rate | sigma_velocity (m/s) | mean OSPA (m) | mean abs cardinality error | labels per run |\n");
  std::printf("|---:|---:|---:|---:|---:|\n");
  for (double rate : {0.01, 0.02, 0.05, 0.1, 0.2, 0.5})
    for (double sv : {10.0, 20.0, 30.0}) {
      double ospa_sum = 0, card_sum = 0, labels = 0;
      int steps = 0, runs = 0;
      for (std::uint64_t seed = 101; seed <= 130; ++seed, ++runs) {
        auto spec = vo_ma_2006_spec();
        spec.filter.birth.birth_rate = rate;
        spec.filter.birth.sigma_velocity = sv;
        const auto run = simulate(spec, seed);
        GmPhdFilter f(spec.filter);
        std::set<TrackLabel> seen;
        for (const auto& s : run.scans) {
          const auto e = f.step(s.measurements);
          std::vector<Eigen::Vector2d> x, y;
          for (const auto& t : s.truth) x.push_back(t.state.head<2>());
          for (const auto& t : e) y.push_back(t.state.head<2>()), seen.insert(t.label);
          ospa_sum += ospa(x, y, {100, 1});
          card_sum += std::abs(cardinality_error(y.size(), x.size()));
          ++steps;
        }
        labels += seen.size();
      }
      std::printf("| %.2f | %.0f | %.2f | %.3f | %.1f |\n", rate, sv, ospa_sum / steps, card_sum / steps,
                  labels / runs);
    }
  return 0;
}

int crossing_label_runs(unsigned long n) {
  std::printf("| filter sigma_v (m/s^2) | runs keeping both labels |\n|---:|---:|\n");
  for (double sv : {1.0, 5.0}) {
    unsigned long kept = 0;
    for (unsigned long seed = 1; seed <= n; ++seed) {
      auto spec = crossing_spec();
      spec.filter.motion.sigma_v = sv;
      kept += crossing_labels(simulate(spec, seed)).kept();  // the Crossing test's criterion
    }
    std::printf("| %.0f | %lu / %lu |\n", sv, kept, n);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && std::string(argv[1]) == "--birth-scan") return birth_scan();
  if (argc > 1 && std::string(argv[1]) == "--crossing-labels")
    return crossing_label_runs(argc > 2 ? std::strtoul(argv[2], nullptr, 10) : 100);
  const unsigned long n = argc > 1 ? std::strtoul(argv[1], nullptr, 10) : 10;
  const std::string scenario = argc > 2 ? argv[2] : "vo-ma-2006";
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("cpm-track-bench-" + std::to_string(::getpid()));
  std::printf("scenario %s, OSPA c = 100 m, p = 1\n\n", scenario.c_str());
  std::printf("| seed | mean OSPA (m) | mean abs cardinality error | mean cardinality error | labels |\n");
  std::printf("|---:|---:|---:|---:|---:|\n");
  double so = 0, sc = 0, ss = 0, sl = 0;
  try {
    for (unsigned long seed = 1; seed <= n; ++seed) {
      const auto s = run_track_study({scenario, seed, dir / std::to_string(seed)});
      std::printf("| %lu | %.2f | %.3f | %+.3f | %zu |\n", seed, s.mean_ospa, s.mean_abs_cardinality_error,
                  s.mean_cardinality_error, s.labels);
      so += s.mean_ospa, sc += s.mean_abs_cardinality_error, ss += s.mean_cardinality_error, sl += s.labels;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "cpm-track-bench: %s\n", e.what());
    fs::remove_all(dir);
    return 1;
  }
  fs::remove_all(dir);
  if (n > 0) std::printf("| **mean** | **%.2f** | **%.3f** | **%+.3f** | %.1f |\n", so / n, sc / n, ss / n, sl / n);
  return 0;
}
