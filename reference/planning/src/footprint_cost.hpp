// The cost a pose puts its footprint on: the costliest cell under its circle centres. One look-up
// serves both the collision check (>= Grid::kLethal: does not fit, as Footprint::fits) and the
// cost term of the search and the smoother.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "cpm/reference/planning/grid.hpp"

namespace cpm::reference::planning::detail {

/// With the cosine and sine of the pose's yaw already known.
inline std::uint8_t footprint_cost(const Grid& grid, const Footprint& fp, const Pose2& pose, double c, double s) {
  std::uint8_t worst = 0;
  for (double d : fp.circle_offsets_m) {
    worst = std::max(worst, grid.cost_at(pose.x + d * c, pose.y + d * s));
    if (worst >= Grid::kLethal) break;
  }
  return worst;
}

inline std::uint8_t footprint_cost(const Grid& grid, const Footprint& fp, const Pose2& pose) {
  return footprint_cost(grid, fp, pose, std::cos(pose.yaw), std::sin(pose.yaw));
}

/// The angle in [-pi, pi).
inline double wrap_angle(double a) {
  constexpr double kTwoPi = 2 * M_PI;
  a = std::fmod(a + M_PI, kTwoPi);
  if (a < 0) a += kTwoPi;
  return a - M_PI;
}

}  // namespace cpm::reference::planning::detail
