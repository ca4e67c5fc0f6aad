// A small roadside scene for the generation service's tests: a car passing at 10 m/s, a parked
// car, a car turning, a pedestrian, and a cyclist that appears after 5 s and leaves after 15 s;
// and a vehicle sender driving a loop around it. East/North of the scene's origin, ground velocities.
#pragma once
#include <cmath>
#include <numbers>
#include <vector>

#include "cpm/reference/generation.hpp"

namespace cpm::reference::test {

inline std::vector<PerceivedObject> scene(double t, int version, int extra_static = 0) {
  std::vector<PerceivedObject> v;
  auto add = [&](std::int64_t id, double x, double y, double vx, double vy, const char* cls1, const char* cls2,
                 double first_seen) {
    PerceivedObject o;
    o.id = id, o.x_m = x, o.y_m = y, o.vx_mps = vx, o.vy_mps = vy;
    o.class_name = version == 1 ? cls1 : cls2;
    o.age_s = t - first_seen;
    v.push_back(o);
  };
  add(1, -80 + 10 * t, -3, 10, 0, "vehicle/passengerCar", "vehicle/passengerCar", 0);
  add(2, 20, 10, 0, 0, "vehicle/passengerCar", "vehicle/passengerCar", 0);
  {  // turning at 10 deg/s on a 30 m circle
    double w = 10 * std::numbers::pi / 180, r = 30;
    add(3, r * std::cos(w * t), r * std::sin(w * t), -r * w * std::sin(w * t), r * w * std::cos(w * t), "vehicle/bus",
        "vehicle/bus", 0);
  }
  add(4, 5, -20 + 1.4 * t, 0, 1.4, "person/pedestrian", "vru/pedestrian", 0);
  if (t >= 5 && t < 15) add(5, -30 + 5 * (t - 5), 6, 5, 0, "person/cyclist", "vru/bicyclistAndLightVruVehicle", 5);
  for (int i = 0; i < extra_static; ++i)
    add(100 + i, -40 + 2.0 * i, 30, 0, 0, "vehicle/passengerCar", "vehicle/passengerCar", 0);
  return v;
}

/// A sending vehicle at 12 m/s on a 60 m circle around the origin, counter-clockwise (heading
/// turning 11.5 deg/s): its own speed and turning show in any v1 relative-velocity mistake.
inline EgoState ego(double t) {
  constexpr double r = 60, speed = 12, w = speed / r;  // rad/s
  const double a = w * t - std::numbers::pi / 2;       // starts south of the origin heading East
  EgoState e;
  e.east_m = r * std::cos(a), e.north_m = r * std::sin(a);
  e.heading_deg = 90 - (a + std::numbers::pi / 2) * 180 / std::numbers::pi;  // velocity (-sin a, cos a)
  e.speed_mps = speed;
  return e;
}

}  // namespace cpm::reference::test
