#include "cpm/reference/control/bicycle.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using cpm::reference::control::step;
using cpm::reference::control::VehicleParams;
using cpm::reference::control::VehicleState;

TEST(Bicycle, StraightAtConstantSpeed) {
  VehicleParams p;
  VehicleState s{0, 0, 0, 2, 0};
  for (int k = 0; k < 10; ++k) s = step(s, 0, 0, 0.1, p);
  EXPECT_NEAR(s.x, 2, 1e-12);
  EXPECT_NEAR(s.y, 0, 1e-12);
  EXPECT_NEAR(s.speed_mps, 2, 1e-12);
}

TEST(Bicycle, FullLockDrivesTheTurningCircle) {
  VehicleParams p;
  EXPECT_NEAR(p.turning_radius_m(), 2.7 / std::tan(0.5), 1e-12);
  VehicleState s{0, 0, 0, 2, p.max_steer_rad};  // already at full lock
  const double r = p.turning_radius_m();
  for (int k = 0; k < 200; ++k) {
    s = step(s, p.max_steer_rad, 0, 0.1, p);
    EXPECT_NEAR(std::hypot(s.x, s.y - r), r, 1e-9) << k;  // the centre is r to the left
  }
}

TEST(Bicycle, BrakesToRestAndNeverReverses) {
  VehicleParams p;
  VehicleState s{0, 0, 0, 1, 0};
  s = step(s, 0, -5, 0.1, p);
  EXPECT_NEAR(s.speed_mps, 0.5, 1e-12);
  for (int k = 0; k < 5; ++k) s = step(s, 0, -5, 0.1, p);
  EXPECT_EQ(s.speed_mps, 0);
  EXPECT_NEAR(s.x, 1.0 / (2 * 5), 1e-12);  // v^2 / 2a: the stop inside a step is exact
  s = step(s, 0, -20, 0.1, p);             // beyond the brakes' limit, and at rest: stays
  EXPECT_NEAR(s.x, 0.1, 1e-12);
}

TEST(Bicycle, SteeringAndAccelerationAreLimited) {
  VehicleParams p;
  VehicleState s;
  s = step(s, 0.5, 10, 0.1, p);
  EXPECT_NEAR(s.steer_rad, 0.06, 1e-12);  // 0.6 rad/s for 0.1 s
  EXPECT_NEAR(s.speed_mps, 0.15, 1e-12);  // 1.5 m/s^2
  s.steer_rad = 0.45;
  s = step(s, 3, 0, 0.1, p);
  EXPECT_NEAR(s.steer_rad, p.max_steer_rad, 1e-12);
  EXPECT_NEAR(cpm::reference::control::footprint_centre({0, 0, M_PI / 2, 0, 0}, p).y(), 1.25, 1e-12);
}

}  // namespace
