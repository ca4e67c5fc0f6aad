// Stage 1 of the IRSU detector (the paper's Fig. 3): drop the lidar returns of the ground.
#pragma once
#include <vector>

#include "cpm/reference/sensors.hpp"

namespace cpm::reference::irsu {

struct GroundModel {
  /// Returns less than this above the ground plane are ground. The plane is fitted (least
  /// squares) to the returns below `fit_below_m`, so a small tilt of the lidar's mount or of the
  /// car park does not leave rings of ground points; with fewer than 3 such returns it is z = 0.
  double threshold_m = 0.15;
  double fit_below_m = 0.3;
};

/// The returns that are not ground, in their order.
std::vector<sensors::LidarPoint> remove_ground(const std::vector<sensors::LidarPoint>& points,
                                               const GroundModel& model = {});

}  // namespace cpm::reference::irsu
