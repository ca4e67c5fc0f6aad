#include "cpm/reference/irsu/projection.hpp"

namespace cpm::reference::irsu {

std::vector<std::optional<sensors::Pixel>> project(const std::vector<sensors::LidarPoint>& points,
                                                   const sensors::CameraConfig& camera) {
  std::vector<std::optional<sensors::Pixel>> pixels;
  pixels.reserve(points.size());
  for (const auto& p : points) pixels.push_back(camera.project(p.position_m));
  return pixels;
}

}  // namespace cpm::reference::irsu
