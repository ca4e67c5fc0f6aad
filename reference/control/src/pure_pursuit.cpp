#include "cpm/reference/control/pure_pursuit.hpp"

#include <algorithm>
#include <cmath>

namespace cpm::reference::control {

double pure_pursuit(const VehicleState& s, const std::vector<planning::Pose2>& path, const VehicleParams& p,
                    const PurePursuitOptions& o) {
  if (path.size() < 2) return 0;
  auto dist = [&](const planning::Pose2& q) { return std::hypot(q.x - s.x, q.y - s.y); };
  std::size_t nearest = 0;
  for (std::size_t i = 1; i < path.size(); ++i)
    if (dist(path[i]) < dist(path[nearest])) nearest = i;
  const double lookahead = std::max(o.lookahead_min_m, s.speed_mps * o.lookahead_s);
  // The target: one look-ahead of arc length past the nearest pose, so that a CAV beside its
  // path still aims ahead along it rather than sideways at it.
  std::size_t k = nearest;
  for (double s = 0; k + 1 < path.size() && s < lookahead; ++k)
    s += std::hypot(path[k + 1].x - path[k].x, path[k + 1].y - path[k].y);
  const double dx = path[k].x - s.x, dy = path[k].y - s.y;
  // The target in the vehicle's frame; the arc through it has curvature 2 y / d^2.
  const double lx = std::cos(s.yaw) * dx + std::sin(s.yaw) * dy;
  const double ly = -std::sin(s.yaw) * dx + std::cos(s.yaw) * dy;
  const double d2 = lx * lx + ly * ly;
  if (d2 < 1e-9) return 0;
  return std::clamp(std::atan(p.wheelbase_m * 2 * ly / d2), -p.max_steer_rad, p.max_steer_rad);
}

}  // namespace cpm::reference::control
