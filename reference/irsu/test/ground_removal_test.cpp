#include "cpm/reference/irsu/ground_removal.hpp"

#include <gtest/gtest.h>

#include "synthetic.hpp"

namespace cpm::reference::irsu {
namespace {

using test::append;
using test::point;

TEST(GroundRemoval, TiltedGroundGoesAndAnObjectStays) {
  // About 1.7 deg of tilt: 20 m away the ground is 0.7 m up, far above fit_below_m and threshold_m.
  const double a = 0.03, b = -0.02, c = 0.1;
  auto scan = test::ground(-20, 20, -20, 20, 0.5, a, b, c);
  const size_t ground_points = scan.size();
  // A 1 m tall column standing on the ground at (15, -10), from 0.2 m to 1.0 m above it.
  const double base = a * 15 + b * -10 + c;
  for (double h = 0.2; h <= 1.0 + 1e-9; h += 0.1) scan.push_back(point({15, -10, base + h}, 7));
  const auto kept = remove_ground(scan);
  ASSERT_EQ(kept.size(), scan.size() - ground_points);
  for (const auto& p : kept) EXPECT_EQ(p.road_user, 7);
  // In their order.
  for (size_t i = 0; i < kept.size(); ++i)
    EXPECT_DOUBLE_EQ(kept[i].position_m.z(), scan[ground_points + i].position_m.z());
}

TEST(GroundRemoval, LowPartsOfRoadUsersDoNotTiltThePlane) {
  // Level ground, and a car's body low at one side: its returns below fit_below_m enter the first
  // fit; the refit to what the first plane calls ground leaves them out.
  auto scan = test::ground(-10, 10, -10, 10, 0.5);
  for (double x = 4; x <= 8; x += 0.1)
    for (double z = 0.25; z <= 1.4; z += 0.1) scan.push_back(point({x, 3, z}, 1));
  const auto kept = remove_ground(scan);
  for (const auto& p : kept) EXPECT_EQ(p.road_user, 1);
  // Every return of the car above threshold_m stays, the lowest row (0.25 m) included.
  int above = 0;
  for (const auto& p : scan) above += p.road_user == 1 && p.position_m.z() > 0.15;
  EXPECT_EQ(static_cast<int>(kept.size()), above);
  EXPECT_GT(above, 0);
}

TEST(GroundRemoval, FewerThanThreeLowReturnsMeanLevelGround) {
  const std::vector<sensors::LidarPoint> scan{point({5, 0, 0.1}), point({6, 0, 0.12}), point({7, 0, 0.5}),
                                              point({8, 0, 1.0})};
  const auto kept = remove_ground(scan);
  ASSERT_EQ(kept.size(), 2u);
  EXPECT_DOUBLE_EQ(kept[0].position_m.z(), 0.5);
  EXPECT_DOUBLE_EQ(kept[1].position_m.z(), 1.0);
  EXPECT_TRUE(remove_ground({}).empty());
}

TEST(GroundRemoval, ThresholdIsAboveThePlane) {
  // Ground raised to z = 0.2 (a car park above the IRSU's ground point): the plane follows it.
  auto scan = test::ground(-5, 5, -5, 5, 0.5, 0, 0, 0.2);
  scan.push_back(point({2, 2, 0.3}));   // 0.10 above the ground: ground
  scan.push_back(point({2, 3, 0.45}));  // 0.25 above: kept
  GroundModel model;
  model.fit_below_m = 0.3;
  const auto kept = remove_ground(scan, model);
  ASSERT_EQ(kept.size(), 1u);
  EXPECT_DOUBLE_EQ(kept[0].position_m.z(), 0.45);
}

}  // namespace
}  // namespace cpm::reference::irsu
