// How fast along the planned path: the map's limit where each pose is, slower in curves
// (lateral acceleration), zero a margin before a point the CAV must stop at, and reachable from
// the current speed within the acceleration and a comfortable deceleration.
#pragma once
#include <optional>
#include <vector>

#include "cpm/reference/planning/grid.hpp"

namespace cpm::reference::control {

struct SpeedOptions {
  double accel_mps2 = 1.0;
  double comfort_decel_mps2 = 2.0;
  double max_lateral_accel_mps2 = 1.5;
};

struct SpeedProfile {
  std::vector<double> s_m;    ///< arc length of each pose from the first
  std::vector<double> v_mps;  ///< the speed to have there
  /// The acceleration to command now, toward the speed a short way along the profile.
  double accel_mps2 = 0;
  /// The stop could not be made at the comfortable deceleration: this is what it needs.
  double needed_decel_mps2 = 0;
};

/// `limits_mps`: the map's limit at each pose of `path`; `stop_at_m`: the arc length by which the
/// CAV must be at rest (already less any margin), if any; `v0`: the speed now.
SpeedProfile speed_profile(const std::vector<planning::Pose2>& path, const std::vector<double>& limits_mps,
                           std::optional<double> stop_at_m, double v0_mps, double dt_s, const SpeedOptions& o = {});

}  // namespace cpm::reference::control
