#include "cpm/reference/control/speed_profile.hpp"

#include <algorithm>
#include <cmath>

namespace cpm::reference::control {

namespace {

double interpolate(const std::vector<double>& s, const std::vector<double>& v, double at) {
  if (at <= s.front()) return v.front();
  for (std::size_t i = 1; i < s.size(); ++i)
    if (at <= s[i]) {
      const double d = s[i] - s[i - 1];
      // v^2 is linear in s at constant acceleration: interpolating v would start too slowly.
      if (!(d > 0)) return v[i];
      const double a = v[i - 1] * v[i - 1], b = v[i] * v[i];
      return std::sqrt(std::max(0.0, a + (b - a) * (at - s[i - 1]) / d));
    }
  return v.back();
}

}  // namespace

SpeedProfile speed_profile(const std::vector<planning::Pose2>& path, const std::vector<double>& limits,
                           std::optional<double> stop_at, double v0, double dt, const SpeedOptions& o) {
  SpeedProfile r;
  const std::size_t n = path.size();
  if (n == 0 || limits.size() != n) {  // nowhere to go: brake
    r.accel_mps2 = v0 > 0 ? -o.comfort_decel_mps2 : 0;
    return r;
  }
  r.s_m.assign(n, 0);
  for (std::size_t i = 1; i < n; ++i)
    r.s_m[i] = r.s_m[i - 1] + std::hypot(path[i].x - path[i - 1].x, path[i].y - path[i - 1].y);
  std::vector<double> cap(n), limit(n);
  for (std::size_t i = 0; i < n; ++i) {
    cap[i] = std::max(0.0, limits[i]);
    if (i > 0 && i + 1 < n) {  // curvature from the heading change over the two neighbours
      const double ds = r.s_m[i + 1] - r.s_m[i - 1];
      const double k = ds > 1e-6 ? std::abs(std::remainder(path[i + 1].yaw - path[i - 1].yaw, 2 * M_PI)) / ds : 0;
      if (k > 1e-6) cap[i] = std::min(cap[i], std::sqrt(o.max_lateral_accel_mps2 / k));
    }
    limit[i] = cap[i];
    // Braked comfortably to rest at the stop point itself, not at the first pose past it.
    if (stop_at) cap[i] = std::min(cap[i], std::sqrt(2 * o.comfort_decel_mps2 * std::max(0.0, *stop_at - r.s_m[i])));
  }
  // Backward: every speed can be braked to the next within the comfortable deceleration.
  r.v_mps = cap;
  for (std::size_t i = n - 1; i-- > 0;)
    r.v_mps[i] = std::min(
        r.v_mps[i], std::sqrt(r.v_mps[i + 1] * r.v_mps[i + 1] + 2 * o.comfort_decel_mps2 * (r.s_m[i + 1] - r.s_m[i])));
  if (r.v_mps[0] + 1e-9 < v0) {
    // Too fast for the comfortable profile: brake as hard as the nearest binding point needs.
    // (Over the limit where it is now, it brakes comfortably.)
    double need = o.comfort_decel_mps2;
    for (std::size_t i = 1; i < n; ++i)
      if (limit[i] < v0) need = std::max(need, (v0 * v0 - limit[i] * limit[i]) / (2 * std::max(r.s_m[i], 0.05)));
    if (stop_at) need = std::max(need, v0 * v0 / (2 * std::max(*stop_at, 0.05)));
    r.needed_decel_mps2 = need;
    r.accel_mps2 = -need;
    r.v_mps[0] = v0;
    return r;
  }
  // Forward: reachable from the speed now.
  r.v_mps[0] = v0;
  for (std::size_t i = 1; i < n; ++i)
    r.v_mps[i] =
        std::min(r.v_mps[i], std::sqrt(r.v_mps[i - 1] * r.v_mps[i - 1] + 2 * o.accel_mps2 * (r.s_m[i] - r.s_m[i - 1])));
  // The speed one step ahead on the profile (a start from rest looks half an accelerated step on).
  const double ahead = std::max(v0 * dt, 0.5 * o.accel_mps2 * dt * dt);
  const double target = interpolate(r.s_m, r.v_mps, ahead);
  r.accel_mps2 = std::clamp((target - v0) / dt, -o.comfort_decel_mps2, o.accel_mps2);
  // Braking for the stop point: the constant deceleration that ends exactly on it (a step's
  // look-ahead alone overshoots by up to half a step's travel).
  if (stop_at && r.accel_mps2 < 0 && v0 > 0 && v0 * v0 >= 2 * o.comfort_decel_mps2 * *stop_at * 0.8)
    r.accel_mps2 = -v0 * v0 / (2 * std::max(*stop_at, 1e-3));
  return r;
}

}  // namespace cpm::reference::control
