#include "cpm/reference/irsu/background.hpp"

#include <gtest/gtest.h>

#include "cpm/reference/irsu/detector.hpp"

namespace cpm::reference::irsu {
namespace {

/// A wall 12 m east of the IRSU and, unless `empty`, a pedestrian 8 m east in front of it.
scene::Scenario walled(bool empty) {
  scene::Scenario s;
  s.name = "walled";
  s.duration_s = 1;
  s.buildings.push_back({{{12, -10}, {14, -10}, {14, 10}, {12, 10}}, 5});
  if (!empty) {
    scene::RoadUser u;
    u.name = "walker", u.kind = scene::Kind::pedestrian;
    u.length_m = 0.5, u.width_m = 0.6, u.height_m = 1.75;
    u.trajectory = scene::Trajectory({{{8, -1}, 1}, {{8, 1}, 1}}, false);
    s.road_users.push_back(u);
  }
  return s;
}

TEST(Background, TheWallIsStaticTheRoadUserInFrontOfItIsNot) {
  const auto lidar = sensors::default_rig().lidar;
  sensors::Rng rng(1);
  const Background bg(sensors::scan(walled(true), 0, lidar, rng), lidar);
  ASSERT_FALSE(bg.empty());
  const auto scan = sensors::scan(walled(false), 0.5, lidar, rng);  // another noise draw
  int wall = 0, walker = 0;
  for (const auto& p : scan) {
    if (p.surface == sensors::Surface::building) {
      ++wall;
      EXPECT_TRUE(bg.is_static(p)) << p.range_m;
    }
    if (p.surface == sensors::Surface::road_user) {
      ++walker;
      EXPECT_FALSE(bg.is_static(p)) << p.range_m;
    }
  }
  EXPECT_GT(wall, 500);
  EXPECT_GT(walker, 20);
  EXPECT_FALSE(Background().is_static(scan.front()));  // no background: nothing is static
}

TEST(Background, TheDetectorClustersOnlyWhatIsNotBackground) {
  const auto rig = sensors::default_rig();
  sensors::Rng rng(2);
  const Background bg(sensors::scan(walled(true), 0, rig.lidar, rng), rig.lidar);
  const auto scan = sensors::scan(walled(false), 0.5, rig.lidar, rng);
  const auto without = detect(scan, {}, rig);
  const auto with = detect(scan, {}, rig, {}, bg);
  EXPECT_GT(without.objects.size(), 10 * with.objects.size());  // the wall's returns were most
  for (const auto& p : with.objects) EXPECT_EQ(p.surface, sensors::Surface::road_user);
  ASSERT_EQ(with.clusters.size(), 1u);
}

}  // namespace
}  // namespace cpm::reference::irsu
