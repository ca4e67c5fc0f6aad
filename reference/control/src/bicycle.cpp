#include "cpm/reference/control/bicycle.hpp"

#include <algorithm>
#include <cmath>

namespace cpm::reference::control {

double VehicleParams::turning_radius_m() const { return wheelbase_m / std::tan(max_steer_rad); }

VehicleState step(const VehicleState& s, double steer_cmd, double accel_cmd, double dt, const VehicleParams& p) {
  VehicleState n = s;
  const double max_change = p.max_steer_rate_rps * dt;
  n.steer_rad = std::clamp(std::clamp(steer_cmd, -p.max_steer_rad, p.max_steer_rad), s.steer_rad - max_change,
                           s.steer_rad + max_change);
  const double a = std::clamp(accel_cmd, -p.max_decel_mps2, p.max_accel_mps2);
  n.speed_mps = std::max(0.0, s.speed_mps + a * dt);
  // The distance covered, with the speed stopping at 0 inside the step when braking.
  const double t_move = a < 0 && s.speed_mps + a * dt < 0 ? s.speed_mps / -a : dt;
  const double d = s.speed_mps * t_move + 0.5 * a * t_move * t_move;
  const double dyaw = d * std::tan(n.steer_rad) / p.wheelbase_m;
  const double mid = s.yaw + dyaw / 2;  // exact for an arc's chord direction
  const double chord = std::abs(dyaw) > 1e-9 ? d * std::sin(dyaw / 2) / (dyaw / 2) : d;
  n.x = s.x + chord * std::cos(mid);
  n.y = s.y + chord * std::sin(mid);
  n.yaw = std::remainder(s.yaw + dyaw, 2 * M_PI);
  return n;
}

Eigen::Vector2d footprint_centre(const VehicleState& s, const VehicleParams& p) {
  return {s.x + p.centre_offset_m() * std::cos(s.yaw), s.y + p.centre_offset_m() * std::sin(s.yaw)};
}

}  // namespace cpm::reference::control
