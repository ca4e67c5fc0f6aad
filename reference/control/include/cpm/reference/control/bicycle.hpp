// The CAV's motion: a kinematic bicycle about the rear axle (no slip: the speeds the reference
// scenarios drive, up to 18 km/h, stay far below where tyre forces matter).
#pragma once
#include <Eigen/Dense>

namespace cpm::reference::control {

struct VehicleParams {
  double length_m = 4.5, width_m = 1.8;
  double wheelbase_m = 2.7;
  double rear_overhang_m = 1.0;  ///< from the rear bumper to the rear axle
  double max_steer_rad = 0.5;    ///< 28.6 degrees: a turning radius of 4.96 m at the rear axle
  double max_steer_rate_rps = 0.6;
  double max_accel_mps2 = 1.5;
  double max_decel_mps2 = 5.0;  ///< the brakes' limit; the speed profile plans with less
  /// The rear axle's minimum turning radius, wheelbase / tan(max steer).
  double turning_radius_m() const;
  /// From the rear axle to the footprint's centre, forward.
  double centre_offset_m() const { return length_m / 2 - rear_overhang_m; }
};

struct VehicleState {
  double x = 0, y = 0, yaw = 0;  ///< the rear axle's midpoint; yaw counter-clockwise from x
  double speed_mps = 0;          ///< >= 0: the CAV drives forward only
  double steer_rad = 0;
};

/// `dt_s` later under the commands, each limited by `p` (steer angle and rate, acceleration, no
/// reversing: the speed stops at 0).
VehicleState step(const VehicleState& s, double steer_cmd_rad, double accel_cmd_mps2, double dt_s,
                  const VehicleParams& p);

/// The footprint's centre in the same frame as the state.
Eigen::Vector2d footprint_centre(const VehicleState& s, const VehicleParams& p);

}  // namespace cpm::reference::control
