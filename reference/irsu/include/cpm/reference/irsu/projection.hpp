// Stage 3 of the IRSU detector: the lidar returns in each camera's image (extrinsics + intrinsics).
#pragma once
#include <optional>
#include <vector>

#include "cpm/reference/sensors.hpp"

namespace cpm::reference::irsu {

/// One pixel per point: CameraConfig::project of its IRSU-frame position (nullopt: not in view).
std::vector<std::optional<sensors::Pixel>> project(const std::vector<sensors::LidarPoint>& points,
                                                   const sensors::CameraConfig& camera);

}  // namespace cpm::reference::irsu
