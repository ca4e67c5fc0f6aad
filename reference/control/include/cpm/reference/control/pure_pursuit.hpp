// Path following: pure pursuit (Coulter 1992) on the rear axle, with a look-ahead that grows
// with speed so that it neither oscillates at speed nor cuts corners when slow.
#pragma once
#include <vector>

#include "cpm/reference/control/bicycle.hpp"
#include "cpm/reference/planning/grid.hpp"

namespace cpm::reference::control {

struct PurePursuitOptions {
  double lookahead_min_m = 3.0;
  double lookahead_s = 0.8;  ///< look-ahead = max(min, speed * this)
};

/// The steering angle that puts the rear axle on the arc through the path's point one look-ahead
/// away (the path in the state's frame, poses of rear axles). 0 for a path of fewer than 2 poses.
double pure_pursuit(const VehicleState& s, const std::vector<planning::Pose2>& path, const VehicleParams& p,
                    const PurePursuitOptions& o = {});

}  // namespace cpm::reference::control
