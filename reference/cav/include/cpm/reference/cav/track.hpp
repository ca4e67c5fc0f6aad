// What the CAV's perception reports of a road user: the planner's and the prediction's input.
#pragma once
#include <Eigen/Dense>
#include <cstdint>

#include "cpm/reference/multi_class.hpp"

namespace cpm::reference::cav {

struct Track {
  std::uint64_t label = 0;  ///< unique over the run and all classes (the per-class filters' are not)
  RoadUserClass cls = RoadUserClass::other;
  /// x, y, vx, vy in the CAV's believed global frame (the local frame; m, m/s).
  Eigen::Vector4d state = Eigen::Vector4d::Zero();
  /// Includes the CAV's own pose uncertainty: the object relative to where the CAV believes
  /// itself, which is what a planner placing its footprint at the estimate needs.
  Eigen::Matrix4d cov = Eigen::Matrix4d::Zero();
  double weight = 0;     ///< the GM-PHD component's; 0 while coasting
  bool coasted = false;  ///< not in this step's CPMs: its last estimate predicted
};

}  // namespace cpm::reference::cav
