#include "cpm/reference/irsu/projection.hpp"

#include <algorithm>
#include <cmath>

namespace cpm::reference::irsu {

std::vector<std::optional<sensors::Pixel>> project(const std::vector<sensors::LidarPoint>& points,
                                                   const sensors::CameraConfig& camera) {
  // A camera sees a fraction of the turn: a cheap test in its body frame drops the returns well
  // outside its view (behind it, or beyond the image's edges with a 10 % margin on the slopes),
  // so that CameraConfig::project, which stays the one definition of a pixel, runs on few.
  const Eigen::Matrix3d to_body = camera.mount.rotation().transpose();
  const sensors::Intrinsics k = camera.intrinsics();
  const double slope_u = 1.1 * std::max(k.cx, camera.width_px - k.cx) / k.fx;
  const double slope_v = 1.1 * std::max(k.cy, camera.height_px - k.cy) / k.fy;
  std::vector<std::optional<sensors::Pixel>> pixels(points.size());
  for (size_t i = 0; i < points.size(); ++i) {
    const sensors::Vec3 b = to_body * (points[i].position_m - camera.mount.position_m);
    if (b.x() <= 0 || std::abs(b.y()) > slope_u * b.x() || std::abs(b.z()) > slope_v * b.x()) continue;
    pixels[i] = camera.project(points[i].position_m);
  }
  return pixels;
}

}  // namespace cpm::reference::irsu
