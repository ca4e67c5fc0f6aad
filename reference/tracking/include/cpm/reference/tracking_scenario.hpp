// Scenario generator: truth trajectories of a constant-velocity model with
// process noise, detections with probability p_D and Gaussian position error,
// and Poisson clutter uniform over the surveillance region, all drawn from one
// std::mt19937_64 seeded by the caller, so tests, the bench and the study see
// the same scans for the same seed.
//
// vo_ma_2006_spec() is the linear example of Vo & Ma 2006 section VI
// (docs/tracking.md says which figures are the paper's and which were chosen).
#pragma once
#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "cpm/reference/gm_phd.hpp"

namespace cpm::reference {

struct TargetPlan {
  int id = 0;          ///< > 0, unique
  int birth_step = 1;  ///< first step the target exists (steps count from 1)
  int death_step = 0;  ///< last step it exists; 0: to the end
  TrackState initial = TrackState::Zero();
  /// > 0: spawned from that target at birth_step: the position is the parent's there, the
  /// velocity is initial's. The parent must be born earlier.
  int spawned_from = 0;
};

struct ScenarioSpec {
  std::string name;
  int steps = 100;
  /// The truth's process noise (m/s^2), separate from the filter's sigma_v: see docs/tracking.md.
  double truth_sigma_v = 0.1;
  /// The filter's models, and the sensor the scans are drawn from (p_D, sigma, clutter, region).
  GmPhdParameters filter;
  std::vector<TargetPlan> targets;
};

struct TruthTarget {
  int id = 0;
  TrackState state = TrackState::Zero();
};

struct ScenarioScan {
  int step = 0;                    ///< 1 ..
  double t = 0;                    ///< s: step * period
  std::vector<TruthTarget> truth;  ///< the targets inside the region, in plan order
  /// Detections (inside the region) and clutter, shuffled: the order says nothing.
  std::vector<Measurement> measurements;
};

struct ScenarioRun {
  ScenarioSpec spec;
  std::uint64_t seed = 0;
  std::vector<ScenarioScan> scans;
};

/// Throws std::invalid_argument for a bad spec (ids, steps, spawn parents, filter parameters).
ScenarioRun simulate(const ScenarioSpec& spec, std::uint64_t seed);

/// "vo-ma-2006": region [-1000, 1000]^2, T = 1 s, 100 steps, sigma_v = 5, sigma = 10 m,
/// p_S = 0.99, p_D = 0.98, lambda_c = 12.5e-6 m^-2, T = 1e-5, U = 4, J_max = 100; two
/// targets from the paper's birth points and a third spawned from the first at k = 66.
ScenarioSpec vo_ma_2006_spec();

/// "crossing": two targets at constant velocity (no process noise) crossing in an X at right
/// angles, through the same point at the same time (k = 21), in light clutter (2 per scan on
/// average); the filter's sigma_v = 1 m/s^2, the paper's other models. 40 steps. The test of
/// label persistence.
ScenarioSpec crossing_spec();

/// The labels a filter run over `run` gives each truth of crossing_spec(): the nearest estimate's
/// (within 30 m) before (k 5..15) and after (k 27..) the meeting at k = 21.
struct CrossingLabels {
  std::map<int, std::set<TrackLabel>> before, after;
  std::map<int, int> steps_seen_after;
  /// One label per target before, the same after, and the two differ.
  bool kept() const;
};
CrossingLabels crossing_labels(const ScenarioRun& run);

}  // namespace cpm::reference
