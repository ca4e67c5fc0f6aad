#include "cpm/reference/irsu/detector.hpp"

#include <gtest/gtest.h>

#include "synthetic.hpp"

namespace cpm::reference::irsu {
namespace {

using test::append;
using test::near_side;

/// A scan of level ground around the IRSU (a 0.25 m grid, 40 m by 40 m) and the road users' returns.
std::vector<sensors::LidarPoint> scan_with(const std::vector<sensors::LidarPoint>& road_users) {
  auto scan = test::ground(-20, 20, -20, 20, 0.25);
  append(scan, road_users);
  return scan;
}

TEST(Detector, APedestrianBoxedInOneCameraIsOneDetection) {
  const auto rig = sensors::default_rig();
  ASSERT_EQ(rig.cameras.size(), 2u);
  const Eigen::Vector2d centre(10, 0.5);
  const auto pedestrian = near_side(centre, 0.5, 0.5, 0.2, 1.7, 4);
  const auto scan = scan_with(pedestrian);

  const auto box = test::box_around(pedestrian, rig.cameras[0], scene::Kind::pedestrian, 0.85);
  ASSERT_TRUE(box);
  const auto out = detect(scan, {{*box}, {}}, rig);
  EXPECT_EQ(out.objects.size(), pedestrian.size());  // the ground is gone
  ASSERT_EQ(out.clusters.size(), 1u);
  ASSERT_EQ(out.detections.size(), 1u);
  const auto& d = out.detections[0];
  EXPECT_EQ(d.kind, scene::Kind::pedestrian);
  EXPECT_EQ(d.camera, 0);
  EXPECT_EQ(d.cluster, 0);
  EXPECT_EQ(d.road_user, 4);
  EXPECT_EQ(d.points, static_cast<int>(pedestrian.size()));
  // The centre, not the near side the lidar sees.
  EXPECT_LT((d.position_m.head<2>() - centre).norm(), 0.2);
  const Eigen::Vector2d near = out.clusters[0].centroid.head<2>();
  EXPECT_GT((near - centre).norm(), (d.position_m.head<2>() - centre).norm());
}

TEST(Detector, ARoadUserInTheOverlapIsDetectedOnce) {
  const auto rig = sensors::default_rig();
  // Straight ahead: in both cameras' views (they overlap about +-4.5 deg around x).
  const Eigen::Vector2d centre(12, 0.2);
  const auto cyclist = near_side(centre, 0.6, 0.8, 0.2, 1.8, 0);
  const auto scan = scan_with(cyclist);
  const auto left = test::box_around(cyclist, rig.cameras[0], scene::Kind::cyclist, 0.7);
  const auto right = test::box_around(cyclist, rig.cameras[1], scene::Kind::cyclist, 0.8);
  ASSERT_TRUE(left && right);

  const auto out = detect(scan, {{*left}, {*right}}, rig);
  ASSERT_EQ(out.detections.size(), 1u);
  EXPECT_EQ(out.detections[0].camera, 1);  // the higher score
  EXPECT_DOUBLE_EQ(out.detections[0].score, 0.8);
  EXPECT_EQ(out.detections[0].kind, scene::Kind::cyclist);
  EXPECT_LT((out.detections[0].position_m.head<2>() - centre).norm(), 0.2);

  // Each camera alone still finds it.
  EXPECT_EQ(detect(scan, {{*left}, {}}, rig).detections.size(), 1u);
  EXPECT_EQ(detect(scan, {{}, {*right}}, rig).detections.size(), 1u);
}

TEST(Detector, TwoRoadUsersInDifferentCameras) {
  const auto rig = sensors::default_rig();
  const auto walker = near_side({9, 4}, 0.5, 0.5, 0.2, 1.7, 0);  // left of x: the left camera
  const auto car = near_side({14, -6}, 1.8, 4.5, 0.2, 1.5, 1);   // right of x: the right camera, head-on
  auto road_users = walker;
  append(road_users, car);
  const auto scan = scan_with(road_users);
  // The camera turned left (positive yaw) and the one turned right, whatever their order in the rig.
  const int l = rig.cameras[0].mount.yaw_deg > rig.cameras[1].mount.yaw_deg ? 0 : 1, r = 1 - l;
  const auto walker_box = test::box_around(walker, rig.cameras[l], scene::Kind::pedestrian, 0.9);
  const auto car_box = test::box_around(car, rig.cameras[r], scene::Kind::car, 0.95);
  ASSERT_TRUE(walker_box && car_box);
  ASSERT_FALSE(test::box_around(car, rig.cameras[l], scene::Kind::car, 0.95));  // out of the left view

  std::vector<std::vector<sensors::Box>> boxes(2);
  boxes[l] = {*walker_box};
  boxes[r] = {*car_box};
  const auto out = detect(scan, boxes, rig);
  ASSERT_EQ(out.clusters.size(), 2u);
  ASSERT_EQ(out.detections.size(), 2u);
  // Ordered by cluster; the car seen head-on: its centre is half a length behind its front.
  EXPECT_EQ(out.detections[0].road_user, 0);
  EXPECT_EQ(out.detections[0].camera, l);
  EXPECT_EQ(out.detections[1].road_user, 1);
  EXPECT_EQ(out.detections[1].camera, r);
  EXPECT_EQ(out.detections[1].kind, scene::Kind::car);
  EXPECT_LT((out.detections[1].position_m.head<2>() - Eigen::Vector2d(14, -6)).norm(), 0.3);

  // One camera's boxes: its road user only. No boxes: no detections (the clusters are still there).
  boxes[r].clear();
  const auto left_only = detect(scan, boxes, rig);
  ASSERT_EQ(left_only.detections.size(), 1u);
  EXPECT_EQ(left_only.detections[0].road_user, 0);
  const auto none = detect(scan, {}, rig);
  EXPECT_TRUE(none.detections.empty());
  EXPECT_EQ(none.clusters.size(), 2u);
}

}  // namespace
}  // namespace cpm::reference::irsu
