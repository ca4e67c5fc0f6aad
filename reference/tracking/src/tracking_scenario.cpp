#include "cpm/reference/tracking_scenario.hpp"

#include <algorithm>
#include <map>
#include <random>
#include <set>
#include <stdexcept>

namespace cpm::reference {

namespace {

[[noreturn]] void bad(const std::string& what) { throw std::invalid_argument("scenario: " + what); }

void validate_spec(const ScenarioSpec& s) {
  validate(s.filter);
  if (s.steps < 1) bad("steps must be >= 1");
  if (!(s.truth_sigma_v >= 0)) bad("truth_sigma_v must be >= 0");
  std::map<int, const TargetPlan*> seen;
  for (const auto& t : s.targets) {
    const std::string id = "target " + std::to_string(t.id);
    if (t.id <= 0) bad(id + ": id must be > 0");
    if (seen.count(t.id)) bad(id + ": duplicate id");
    if (t.birth_step < 1 || t.birth_step > s.steps) bad(id + ": birth_step must be in [1, steps]");
    if (t.death_step != 0 && t.death_step < t.birth_step) bad(id + ": death_step before birth_step");
    if (!t.initial.allFinite()) bad(id + ": initial state is not finite");
    if (t.spawned_from != 0) {
      auto it = seen.find(t.spawned_from);
      // Listed earlier, so its state at birth_step is already drawn when the spawn needs it.
      if (it == seen.end()) bad(id + ": parent " + std::to_string(t.spawned_from) + " must be listed before it");
      const auto& p = *it->second;
      if (p.birth_step >= t.birth_step || (p.death_step != 0 && p.death_step < t.birth_step))
        bad(id + ": parent " + std::to_string(p.id) + " does not exist at step " + std::to_string(t.birth_step));
    }
    seen[t.id] = &t;
  }
}

}  // namespace

ScenarioRun simulate(const ScenarioSpec& spec, std::uint64_t seed) {
  validate_spec(spec);
  ScenarioRun run;
  run.spec = spec;
  run.seed = seed;
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n01(0.0, 1.0);
  std::uniform_real_distribution<double> u01(0.0, 1.0);

  const auto& sensor = spec.filter.sensor;
  const auto& region = sensor.region;
  const double t = spec.filter.motion.period_s;
  const CvPredictor motion(MotionModel{t, spec.truth_sigma_v, 1.0});
  std::poisson_distribution<int> clutter_count(sensor.clutter_density * region.area());
  std::uniform_real_distribution<double> ux(region.x_min, region.x_max), uy(region.y_min, region.y_max);

  std::map<int, TrackState> state;
  for (int k = 1; k <= spec.steps; ++k) {
    ScenarioScan scan;
    scan.step = k;
    scan.t = k * t;
    for (const auto& p : spec.targets) {
      const bool alive = k >= p.birth_step && (p.death_step == 0 || k <= p.death_step);
      if (!alive) {
        state.erase(p.id);
        continue;
      }
      if (k == p.birth_step) {
        TrackState x = p.initial;
        if (p.spawned_from != 0) x.head<2>() = state.at(p.spawned_from).head<2>();
        state[p.id] = x;
      } else {
        // Acceleration a ~ N(0, sigma^2 I) held over the period: x += G a, G = [T^2/2 I; T I].
        const double ax = spec.truth_sigma_v * n01(rng);
        const double ay = spec.truth_sigma_v * n01(rng);
        TrackState w;
        w << t * t / 2 * ax, t * t / 2 * ay, t * ax, t * ay;
        state[p.id] = motion.transition() * state[p.id] + w;
      }
      // The truth is what the sensor could see: a target outside the region is not in it.
      if (region.contains(state[p.id].head<2>())) scan.truth.push_back({p.id, state[p.id]});
    }
    for (const auto& x : scan.truth) {
      if (!(u01(rng) < sensor.p_detection)) continue;
      const double ex = sensor.sigma_position * n01(rng);  // one draw per statement: argument order is unspecified
      const double ey = sensor.sigma_position * n01(rng);
      const Measurement z(x.state(0) + ex, x.state(1) + ey);
      if (region.contains(z)) scan.measurements.push_back(z);  // nor a detection outside it
    }
    const int nc = clutter_count(rng);
    for (int i = 0; i < nc; ++i) {
      const double cx = ux(rng);
      scan.measurements.emplace_back(cx, uy(rng));
    }
    std::shuffle(scan.measurements.begin(), scan.measurements.end(), rng);
    run.scans.push_back(std::move(scan));
  }
  return run;
}

ScenarioSpec vo_ma_2006_spec() {
  ScenarioSpec s;
  s.name = "vo-ma-2006";
  s.steps = 100;
  s.truth_sigma_v = 0.1;
  // GmPhdParameters' defaults are the paper's models (and our birth scheme).
  s.filter = GmPhdParameters{};
  // Born at the paper's birth points (250, 250) and (-250, -250) at k = 1; velocities chosen
  // so that they end near (500, -900) and (900, -500) at k = 100 and cross (docs/tracking.md).
  TargetPlan t1{1, 1, 0, TrackState(250, 250, 2.5, -11.5), 0};
  TargetPlan t2{2, 1, 0, TrackState(-250, -250, 11.5, -2.5), 0};
  // Spawned from target 1 at k = 66, heading for about (-200, -750) at k = 100.
  TargetPlan t3{3, 66, 0, TrackState(0, 0, -18, -7.5), 1};
  s.targets = {t1, t2, t3};
  return s;
}

}  // namespace cpm::reference

namespace cpm::reference {

ScenarioSpec crossing_spec() {
  ScenarioSpec s;
  s.name = "crossing";
  s.steps = 40;
  s.truth_sigma_v = 0;  // constant velocity: the crossing happens where and when planned
  s.filter = GmPhdParameters{};
  // The targets do not manoeuvre: a filter that knows it (sigma_v = 1 m/s^2 rather than the
  // paper's 5) keeps their velocities, which is what tells them apart where they meet.
  s.filter.motion.sigma_v = 1.0;
  s.filter.sensor.clutter_density = 2.0 / s.filter.sensor.region.area();
  // Both at (0, 0) at k = 21, at right angles, 14.1 m/s each.
  s.targets = {TargetPlan{1, 1, 0, TrackState(-200, -200, 10, 10), 0},
               TargetPlan{2, 1, 0, TrackState(200, -200, -10, 10), 0}};
  return s;
}

CrossingLabels crossing_labels(const ScenarioRun& run) {
  GmPhdFilter f(run.spec.filter);
  CrossingLabels out;
  for (const auto& scan : run.scans) {
    const auto e = f.step(scan.measurements);
    for (const auto& t : scan.truth) {
      double best = 1e9;
      TrackLabel label = 0;
      for (const auto& s : e) {
        const double d = (s.state.head<2>() - t.state.head<2>()).norm();
        if (d < best) best = d, label = s.label;
      }
      if (best > 30) continue;  // a missed detection: no estimate this step
      if (scan.step >= 5 && scan.step <= 15) out.before[t.id].insert(label);
      if (scan.step >= 27) out.after[t.id].insert(label), ++out.steps_seen_after[t.id];
    }
  }
  return out;
}

bool CrossingLabels::kept() const {
  auto at = [](const std::map<int, std::set<TrackLabel>>& m, int id) {
    auto it = m.find(id);
    return it == m.end() ? std::set<TrackLabel>{} : it->second;
  };
  return at(before, 1).size() == 1 && at(before, 2).size() == 1 && at(after, 1) == at(before, 1) &&
         at(after, 2) == at(before, 2) && at(before, 1) != at(before, 2);
}

}  // namespace cpm::reference
