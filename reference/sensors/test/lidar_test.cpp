#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "cpm/reference/sensors.hpp"
#include "road_users.hpp"

namespace {

using namespace cpm::reference;
using sensors::LidarPoint;
using sensors::Surface;

using sensors::test::kDeg;
using sensors::test::pedestrian;
using sensors::test::road_user;
scene::RoadUser car(double x, double y, double heading_deg) {
  return road_user(scene::Kind::car, x, y, heading_deg, 4.5, 1.8, 1.5);
}

std::vector<LidarPoint> scan(const scene::Scenario& s, std::uint64_t seed = 1,
                             const sensors::LidarConfig& config = sensors::LidarConfig{}) {
  sensors::Rng rng(seed);
  return sensors::scan(s, 0, config, rng);
}

int count_of(const std::vector<LidarPoint>& points, int road_user) {
  int n = 0;
  for (const auto& p : points) n += p.road_user == road_user;
  return n;
}

TEST(Lidar, EmptySceneHitsOnlyGroundAtHeightOverSine) {
  const sensors::LidarConfig config;
  const auto points = scan(scene::Scenario{});
  ASSERT_FALSE(points.empty());
  std::vector<int> per_beam(16, 0);
  for (const auto& p : points) {
    EXPECT_EQ(p.surface, Surface::ground);
    EXPECT_EQ(p.road_user, -1);
    const double elevation = -15 + 2.0 * p.beam;
    ASSERT_LT(elevation, 0) << "an upward beam hit something";
    EXPECT_NEAR(p.range_m, 2.0 / std::sin(-elevation * kDeg), 6 * config.range_sigma_m);
    EXPECT_NEAR(p.position_m.z(), 0, 6 * config.range_sigma_m);
    EXPECT_NEAR(std::hypot(p.position_m.x(), p.position_m.y()), p.range_m * std::cos(elevation * kDeg), 1e-9);
    ++per_beam[static_cast<std::size_t>(p.beam)];
  }
  // Beams -15 .. -3 deg hit the ground within 100 m, all round; -1 deg only at 115 m.
  for (int b = 0; b < 7; ++b) EXPECT_EQ(per_beam[static_cast<std::size_t>(b)], 1800) << "beam " << b;
  for (int b = 7; b < 16; ++b) EXPECT_EQ(per_beam[static_cast<std::size_t>(b)], 0) << "beam " << b;
}

TEST(Lidar, AzimuthFollowsTheMountsYaw) {
  sensors::LidarConfig config;
  config.mount.yaw_deg = 90;  // body x points North
  scene::Scenario s;
  s.road_users.push_back(car(0, 10, 90));
  const auto points = scan(s, 1, config);
  ASSERT_GT(count_of(points, 0), 0);
  for (const auto& p : points)
    if (p.road_user == 0) {
      const double a = p.azimuth_deg > 180 ? p.azimuth_deg - 360 : p.azimuth_deg;
      EXPECT_LT(std::abs(a), 10) << "the car ahead of the body x axis";
    }
}

TEST(Lidar, BoxInFrontGivesRoadUserPointsOnItsSurface) {
  scene::Scenario s;
  s.road_users.push_back(car(10, 0, 0));  // spans x 7.75 .. 12.25, y -0.9 .. 0.9, z 0 .. 1.5
  const auto points = scan(s);
  ASSERT_GT(count_of(points, 0), 20);
  double nearest_x = 1e9;
  for (const auto& p : points) {
    if (p.surface != Surface::road_user) continue;
    EXPECT_EQ(p.road_user, 0);
    const auto& x = p.position_m;
    EXPECT_GE(x.x(), 7.75 - 0.1);
    EXPECT_LE(x.x(), 12.25 + 0.1);
    EXPECT_LE(std::abs(x.y()), 0.9 + 0.1);
    EXPECT_GE(x.z(), -0.1);
    EXPECT_LE(x.z(), 1.5 + 0.1);
    nearest_x = std::min(nearest_x, x.x());
  }
  EXPECT_NEAR(nearest_x, 7.75, 0.1);
  // The ground behind the car is in its shadow: no ground point there on the beams that hit it.
  for (const auto& p : points) {
    if (p.surface == Surface::ground) {
      EXPECT_FALSE(p.position_m.x() > 12.5 && std::abs(p.position_m.y()) < 0.5);
    }
  }
}

TEST(Lidar, BuildingBetweenOccludesTheRoadUser) {
  scene::Scenario s;
  s.road_users.push_back(pedestrian(20, 0));
  ASSERT_GT(count_of(scan(s), 0), 0) << "seen without the building";
  s.buildings.push_back({{{10, -3}, {12, -3}, {12, 3}, {10, 3}}, 5});
  const auto points = scan(s);
  EXPECT_EQ(count_of(points, 0), 0);
  int building = 0;
  for (const auto& p : points)
    if (p.surface == Surface::building) {
      ++building;
      EXPECT_NEAR(p.position_m.x(), 10, 0.1) << "the lidar sees the near wall only (it is below the roof)";
    }
  EXPECT_GT(building, 0);
}

TEST(Lidar, RoofIsHitFromAbove) {
  sensors::LidarConfig config;
  config.mount.position_m.z() = 10;  // above a 4 m building
  scene::Scenario s;
  s.buildings.push_back({{{5, -20}, {60, -20}, {60, 20}, {5, 20}}, 4});
  const auto points = scan(s, 1, config);
  int roof = 0;
  for (const auto& p : points)
    if (p.surface == Surface::building && std::abs(p.position_m.z() - 4) < 0.1 && p.position_m.x() > 5.5) ++roof;
  EXPECT_GT(roof, 100);
}

TEST(Lidar, PitchTiltsTheBeamsDownAhead) {
  sensors::LidarConfig config;
  config.range_sigma_m = 0;
  config.mount.pitch_deg = 10;  // ahead the lowest beam looks 25 deg down, behind 5 deg down
  int found = 0;
  for (const auto& p : scan(scene::Scenario{}, 1, config)) {
    if (p.beam != 0) continue;
    if (p.azimuth_deg == 0) {
      EXPECT_NEAR(p.range_m, 2.0 / std::sin(25 * kDeg), 1e-9);
      EXPECT_GT(p.position_m.x(), 0);
      ++found;
    }
    if (std::abs(p.azimuth_deg - 180) < 1e-9) {
      EXPECT_NEAR(p.range_m, 2.0 / std::sin(5 * kDeg), 1e-9);
      EXPECT_LT(p.position_m.x(), 0);
      ++found;
    }
  }
  EXPECT_EQ(found, 2);
}

TEST(Lidar, SameSeedSameScanOtherSeedOther) {
  scene::Scenario s;
  s.road_users.push_back(pedestrian(8, 3));
  s.road_users.push_back(car(15, -5, 30));
  const auto a = scan(s, 7), b = scan(s, 7), c = scan(s, 8);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].range_m, b[i].range_m);
    EXPECT_EQ(a[i].position_m, b[i].position_m);
    EXPECT_EQ(a[i].road_user, b[i].road_user);
  }
  std::size_t differ = 0;
  for (std::size_t i = 0; i < std::min(a.size(), c.size()); ++i) differ += a[i].range_m != c[i].range_m;
  EXPECT_GT(differ, a.size() / 2);
}

TEST(Lidar, NoNoiseGivesExactRanges) {
  sensors::LidarConfig config;
  config.range_sigma_m = 0;
  for (const auto& p : scan(scene::Scenario{}, 1, config))
    EXPECT_NEAR(p.range_m, 2.0 / std::sin((15 - 2.0 * p.beam) * kDeg), 1e-9);
}

TEST(Lidar, FewerPointsOnAPedestrianFartherAway) {
  scene::Scenario near, far;
  near.road_users.push_back(pedestrian(10, 0));
  far.road_users.push_back(pedestrian(20, 0));
  const int n_near = count_of(scan(near), 0), n_far = count_of(scan(far), 0);
  EXPECT_GT(n_far, 0);
  EXPECT_GT(n_near, n_far);
  EXPECT_GT(n_near, 1.5 * n_far);  // about half the columns and fewer beams at twice the distance
}

TEST(Lidar, RangesOutsideTheLimitsGiveNoPoints) {
  sensors::LidarConfig config;
  config.max_range_m = 10;  // beams below -11.5 deg reach the ground within 10 m
  config.min_range_m = 8.5;
  for (const auto& p : scan(scene::Scenario{}, 1, config)) {
    EXPECT_GE(p.range_m, 8.5);
    EXPECT_LE(p.range_m, 10);
    EXPECT_EQ(p.beam, 1);  // -13 deg: 8.89 m; -15 deg: 7.73 m (too close); -11 deg: 10.5 m (too far)
  }
}

}  // namespace
