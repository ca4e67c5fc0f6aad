#include "cpm/reference/track_study.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <stdexcept>
#include <system_error>

#include "cpm/output/format.hpp"
#include "cpm/output/staged_directory.hpp"
#include "cpm/reference/gm_phd.hpp"
#include "cpm/reference/tracking_scenario.hpp"

namespace cpm::reference {

namespace {

namespace fs = std::filesystem;

const std::map<std::string, std::function<ScenarioSpec()>>& scenarios() {
  static const std::map<std::string, std::function<ScenarioSpec()>> m = {
      {"vo-ma-2006", vo_ma_2006_spec},
      {"crossing", crossing_spec},
  };
  return m;
}

using output::format;

}  // namespace

std::vector<std::string> track_study_scenarios() {
  std::vector<std::string> out;
  for (const auto& [name, f] : scenarios()) out.push_back(name);
  return out;
}

TrackStudySummary run_track_study(const TrackStudyOptions& options) {
  auto it = scenarios().find(options.scenario);
  if (it == scenarios().end()) {
    std::string known;
    for (const auto& n : track_study_scenarios()) known += (known.empty() ? "" : ", ") + n;
    throw std::invalid_argument("track study: unknown scenario \"" + options.scenario + "\" (known: " + known + ")");
  }
  if (options.output.empty()) throw std::invalid_argument("track study: no output directory given");
  output::StagedDirectory out(options.output, "track study");  // before the run: fail fast
  const ScenarioRun run = simulate(it->second(), options.seed);
  GmPhdFilter filter(run.spec.filter);
  const OspaParameters op{100.0, 1.0};

  std::string truth_csv = "t,id,x,y\n", est_csv = "t,label,x,y\n",
              ospa_csv = "t,ospa,cardinality_truth,cardinality_estimate\n";
  TrackStudySummary s{};
  s.ospa_c = op.c;
  s.ospa_p = op.p;
  std::set<TrackLabel> labels;
  double sum_ospa = 0, sum_abs = 0, sum_signed = 0, sum_truth = 0;
  for (const auto& scan : run.scans) {
    const auto estimates = filter.step(scan.measurements);
    std::vector<Eigen::Vector2d> x, y;
    for (const auto& tr : scan.truth) {
      x.push_back(tr.state.head<2>());
      truth_csv += format("%.6g,%d,%.3f,%.3f\n", scan.t, tr.id, tr.state(0), tr.state(1));
    }
    for (const auto& e : estimates) {
      y.push_back(e.state.head<2>());
      labels.insert(e.label);
      est_csv +=
          format("%.6g,%llu,%.3f,%.3f\n", scan.t, static_cast<unsigned long long>(e.label), e.state(0), e.state(1));
    }
    const double d = ospa(x, y, op);
    const long ce = cardinality_error(y.size(), x.size());
    ospa_csv += format("%.6g,%.6g,%zu,%zu\n", scan.t, d, x.size(), y.size());
    sum_ospa += d;
    sum_abs += std::abs(static_cast<double>(ce));
    sum_signed += static_cast<double>(ce);
    sum_truth += static_cast<double>(x.size());
    s.estimates += estimates.size();
  }
  s.steps = run.scans.size();
  s.labels = labels.size();
  const double n = static_cast<double>(s.steps);
  s.mean_ospa = sum_ospa / n;
  s.mean_abs_cardinality_error = sum_abs / n;
  s.mean_cardinality_error = sum_signed / n;
  s.mean_truth_cardinality = sum_truth / n;
  out.write("truth.csv", truth_csv);
  out.write("estimates.csv", est_csv);
  out.write("ospa.csv", ospa_csv);
  out.commit();
  return s;
}

}  // namespace cpm::reference
