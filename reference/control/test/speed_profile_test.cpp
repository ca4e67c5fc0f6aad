#include "cpm/reference/control/speed_profile.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "cpm/reference/control/bicycle.hpp"

namespace {

using cpm::reference::control::speed_profile;
using cpm::reference::planning::Pose2;

std::vector<Pose2> straight(double from, double length) {
  std::vector<Pose2> p;
  for (int k = 0; k * 0.2 <= length + 1e-9; ++k) p.push_back({from + k * 0.2, 0, 0});
  return p;
}

TEST(SpeedProfile, AcceleratesToTheLimit) {
  const auto path = straight(0, 50);
  const std::vector<double> limit(path.size(), 5.0);
  auto r = speed_profile(path, limit, std::nullopt, 0, 0.1);
  EXPECT_NEAR(r.accel_mps2, 1.0, 1e-9);
  EXPECT_NEAR(r.s_m.back(), 50, 1e-6);
  for (std::size_t i = 1; i < r.v_mps.size(); ++i) EXPECT_GE(r.v_mps[i] + 1e-12, r.v_mps[i - 1]);
  EXPECT_NEAR(r.v_mps.back(), 5, 1e-9);
  r = speed_profile(path, limit, std::nullopt, 5, 0.1);
  EXPECT_NEAR(r.accel_mps2, 0, 1e-9);
}

TEST(SpeedProfile, StopsByTheStopPoint) {
  const auto path = straight(0, 50);
  const std::vector<double> limit(path.size(), 5.0);
  auto r = speed_profile(path, limit, 20.0, 5, 0.1);
  EXPECT_EQ(r.needed_decel_mps2, 0);
  for (std::size_t i = 0; i < r.v_mps.size(); ++i) {
    if (r.s_m[i] >= 20) {
      EXPECT_EQ(r.v_mps[i], 0) << r.s_m[i];
    } else {
      EXPECT_LE(r.v_mps[i], std::sqrt(2 * 2.0 * (20 - r.s_m[i])) + 1e-9);
    }
  }
  // 4 m ahead at 5 m/s needs 3.1 m/s^2, more than the comfortable 2.
  r = speed_profile(path, limit, 4.0, 5, 0.1);
  EXPECT_NEAR(r.needed_decel_mps2, 25.0 / 8, 1e-9);
  EXPECT_NEAR(r.accel_mps2, -25.0 / 8, 1e-9);
  // At rest on the point: stays.
  r = speed_profile(path, limit, 0.0, 0, 0.1);
  EXPECT_EQ(r.accel_mps2, 0);
}

TEST(SpeedProfile, SlowsInCurves) {
  std::vector<Pose2> arc;
  const double radius = 6;
  for (double a = 0; a < 1.5; a += 0.2 / radius)
    arc.push_back({radius * std::sin(a), radius - radius * std::cos(a), a});
  const std::vector<double> limit(arc.size(), 10.0);
  auto r = speed_profile(arc, limit, std::nullopt, 3, 0.1);
  EXPECT_NEAR(r.v_mps[arc.size() / 2], std::sqrt(1.5 * radius), 0.05);
  EXPECT_LT(r.accel_mps2, 0);  // 3 m/s is over the curve's 3.0 m/s only slightly: braking a little
}

TEST(SpeedProfile, ClosedLoopTheVehicleComesToRestBeforeThePoint) {
  cpm::reference::control::VehicleParams p;
  cpm::reference::control::VehicleState s{0, 0, 0, 4, 0};
  const auto path = straight(0, 60);
  const double stop_x = 25;
  for (int k = 0; k < 200; ++k) {
    // The profile along the rest of the path, as a planner would give it each step.
    std::vector<Pose2> rest;
    for (const auto& q : path)
      if (q.x >= s.x) rest.push_back(q);
    const std::vector<double> l(rest.size(), 4.0);
    const auto r = speed_profile(rest, l, stop_x - s.x, s.speed_mps, 0.1);
    s = cpm::reference::control::step(s, 0, r.accel_mps2, 0.1, p);
  }
  EXPECT_LT(s.speed_mps, 1e-6);
  EXPECT_LE(s.x, stop_x + 1e-6);
  EXPECT_GT(s.x, stop_x - 0.2);
}

}  // namespace
