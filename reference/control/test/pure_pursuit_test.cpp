#include "cpm/reference/control/pure_pursuit.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using cpm::reference::control::pure_pursuit;
using cpm::reference::control::VehicleParams;
using cpm::reference::control::VehicleState;
using cpm::reference::planning::Pose2;

std::vector<Pose2> line(double y, double x0 = 0, double x1 = 100) {
  std::vector<Pose2> p;
  for (double x = x0; x <= x1; x += 0.2) p.push_back({x, y, 0});
  return p;
}

TEST(PurePursuit, OnTheLineSteersStraight) {
  EXPECT_NEAR(pure_pursuit({10, 0, 0, 3, 0}, line(0), VehicleParams{}), 0, 1e-12);
  EXPECT_EQ(pure_pursuit({10, 0, 0, 3, 0}, {}, VehicleParams{}), 0);
}

TEST(PurePursuit, ConvergesOntoAnOffsetLine) {
  VehicleParams p;
  VehicleState s{0, 0, 0, 4, 0};
  const auto path = line(1.0);  // a metre to the left: a path replanned from a pose off it
  EXPECT_GT(pure_pursuit(s, path, p), 0);
  double worst_overshoot = 0;
  for (int k = 0; k < 150; ++k) {
    s = cpm::reference::control::step(s, pure_pursuit(s, path, p), 0, 0.1, p);
    worst_overshoot = std::max(worst_overshoot, s.y - 1.0);
  }
  EXPECT_NEAR(s.y, 1.0, 0.05);
  EXPECT_NEAR(s.yaw, 0, 0.02);
  EXPECT_LT(worst_overshoot, 0.1);
}

TEST(PurePursuit, HoldsACircle) {
  VehicleParams p;
  const double r = 12;
  std::vector<Pose2> path;
  for (double a = -M_PI / 2; a < M_PI; a += 0.01) path.push_back({r * std::cos(a), r + r * std::sin(a), a + M_PI / 2});
  VehicleState s{0, 0, 0, 3, 0};
  double worst = 0;
  for (int k = 0; k < 80; ++k) {
    s = cpm::reference::control::step(s, pure_pursuit(s, path, p), 0, 0.1, p);
    if (k > 20) worst = std::max(worst, std::abs(std::hypot(s.x, s.y - r) - r));
  }
  EXPECT_LT(worst, 0.15);
  EXPECT_NEAR(s.steer_rad, std::atan(p.wheelbase_m / r), 0.03);
}

}  // namespace
