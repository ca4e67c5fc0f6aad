// Road users standing still (at t = 0) for the sensors' tests.
#pragma once
#include <cmath>
#include <numbers>

#include "cpm/reference/scene.hpp"

namespace cpm::reference::sensors::test {

inline constexpr double kDeg = std::numbers::pi / 180;

/// A road user at (x, y) at t = 0, heading `heading_deg`, `l` x `w` x `h` m.
inline scene::RoadUser road_user(scene::Kind kind, double x, double y, double heading_deg, double l, double w,
                                 double h) {
  scene::RoadUser ru;
  ru.kind = kind;
  ru.length_m = l;
  ru.width_m = w;
  ru.height_m = h;
  const double a = heading_deg * kDeg;
  ru.trajectory = scene::Trajectory({{{x, y}, 1}, {{x + 100 * std::cos(a), y + 100 * std::sin(a)}, 1}}, false);
  return ru;
}

inline scene::RoadUser pedestrian(double x, double y, double heading_deg = 0) {
  return road_user(scene::Kind::pedestrian, x, y, heading_deg, 0.5, 0.6, 1.75);
}

}  // namespace cpm::reference::sensors::test
