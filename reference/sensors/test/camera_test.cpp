#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <tuple>

#include "cpm/reference/sensors.hpp"
#include "road_users.hpp"

namespace {

using namespace cpm::reference;
using sensors::CameraConfig;
using sensors::Vec3;

using sensors::test::kDeg;
using sensors::test::road_user;
scene::RoadUser pedestrian(double x, double y) { return sensors::test::pedestrian(x, y, 90); }
scene::RoadUser car(double x, double y) { return road_user(scene::Kind::car, x, y, 90, 4.5, 1.8, 1.5); }

// A camera facing +x, 5 deg down, as the rig's but not turned.
CameraConfig forward() { return CameraConfig{}; }

TEST(Camera, IntrinsicsFromTheFieldsOfView) {
  const auto k = forward().intrinsics();
  EXPECT_NEAR(k.fx, 640 / std::tan(27 * kDeg), 1e-9);
  EXPECT_NEAR(k.fy, 480 / std::tan(21 * kDeg), 1e-9);
  EXPECT_EQ(k.cx, 640);
  EXPECT_EQ(k.cy, 480);
}

TEST(Camera, OpticalAxisProjectsToTheImageCentre) {
  CameraConfig c;
  c.mount = {Vec3(1, -2, 2.2), 30, 5};
  const auto p = c.project(c.mount.to_irsu(Vec3(12, 0, 0)));
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->x(), 640, 1e-9);
  EXPECT_NEAR(p->y(), 480, 1e-9);
}

TEST(Camera, PointsBehindOrOutsideGiveNothing) {
  CameraConfig c;
  c.mount = {Vec3(0, 0, 2.2), -40, 5};
  EXPECT_FALSE(c.project(c.mount.to_irsu(Vec3(-5, 0, 0))));
  EXPECT_FALSE(c.project(c.mount.to_irsu(Vec3(-5, 0.1, -0.2))));
  EXPECT_FALSE(c.project(c.mount.to_irsu(Vec3(0, 3, 0))));  // beside it
  EXPECT_FALSE(c.project(c.mount.to_irsu(Vec3(5, 5, 0))));  // 45 deg left: outside 27 deg
  EXPECT_FALSE(c.project(c.mount.to_irsu(Vec3(5, 0, 3))));  // 31 deg up: outside 21 deg
  EXPECT_TRUE(c.project(c.mount.to_irsu(Vec3(5, 2, -1))));
}

TEST(Camera, FieldOfViewEdgesMapToTheImageEdges) {
  CameraConfig c;
  c.mount = {Vec3(3, 4, 2.2), 10, 5};
  const double x = 10, side = x * std::tan(27 * kDeg), up = x * std::tan(21 * kDeg);
  const auto right = c.project(c.mount.to_irsu(Vec3(x, -side, 0)));  // body y left: -y is right
  ASSERT_TRUE(right);
  EXPECT_NEAR(right->x(), 1280, 1e-6);
  EXPECT_NEAR(right->y(), 480, 1e-6);
  const auto left = c.project(c.mount.to_irsu(Vec3(x, side, 0)));
  ASSERT_TRUE(left);
  EXPECT_NEAR(left->x(), 0, 1e-6);
  const auto bottom = c.project(c.mount.to_irsu(Vec3(x, 0, -up)));
  ASSERT_TRUE(bottom);
  EXPECT_NEAR(bottom->y(), 960, 1e-6);
  const auto top = c.project(c.mount.to_irsu(Vec3(x, 0, up)));
  ASSERT_TRUE(top);
  EXPECT_NEAR(top->y(), 0, 1e-6);
  EXPECT_FALSE(c.project(c.mount.to_irsu(Vec3(x, -side * 1.001, 0))));
  EXPECT_FALSE(c.project(c.mount.to_irsu(Vec3(x, 0, -up * 1.001))));
}

TEST(Camera, PitchTiltsTheAxisDown) {
  sensors::Mount m{Vec3(0, 0, 2.2), 90, 5};
  const Vec3 axis = m.rotation() * Vec3::UnitX();
  EXPECT_NEAR(axis.x(), 0, 1e-12);
  EXPECT_NEAR(axis.y(), std::cos(5 * kDeg), 1e-12);  // yaw 90: North
  EXPECT_NEAR(axis.z(), -std::sin(5 * kDeg), 1e-12);
}

TEST(Camera, ExtrinsicsRoundTrip) {
  for (const sensors::Mount& m : {sensors::Mount{Vec3(0, 0, 2.2), 22.5, 5}, sensors::Mount{Vec3(1, -3, 4), -130, -12},
                                  sensors::Mount{Vec3(-7, 2, 0.5), 359, 80}})
    for (const Vec3& p : {Vec3(0, 0, 0), Vec3(10, -4, 1.5), Vec3(-3, 25, -2)}) {
      EXPECT_LT((m.to_body(m.to_irsu(p)) - p).norm(), 1e-12);
      EXPECT_LT((m.to_irsu(m.to_body(p)) - p).norm(), 1e-12);
    }
}

TEST(Camera, LonePedestrianInViewIsFullyVisible) {
  scene::Scenario s;
  s.road_users.push_back(pedestrian(12, 1));
  EXPECT_NEAR(sensors::visible_fraction(s, 0, forward(), 0), 1, 1e-12);
}

TEST(Camera, PedestrianBehindABuildingIsHidden) {
  scene::Scenario s;
  s.road_users.push_back(pedestrian(20, 0));
  s.buildings.push_back({{{10, -3}, {12, -3}, {12, 3}, {10, 3}}, 4});
  EXPECT_LT(sensors::visible_fraction(s, 0, forward(), 0), 0.02);
}

TEST(Camera, PedestrianHalfBehindACarIsPartlyVisible) {
  scene::Scenario s;
  s.road_users.push_back(pedestrian(20, 0));
  s.road_users.push_back(car(12, 0));  // hides the legs, not the head
  const double f = sensors::visible_fraction(s, 0, forward(), 0);
  EXPECT_GT(f, 0.1);
  EXPECT_LT(f, 0.9);
}

TEST(Camera, OutsideTheFieldOfViewIsInvisible) {
  scene::Scenario s;
  s.road_users.push_back(pedestrian(0, 12));   // to the left
  s.road_users.push_back(pedestrian(-12, 0));  // behind
  EXPECT_EQ(sensors::visible_fraction(s, 0, forward(), 0), 0);
  EXPECT_EQ(sensors::visible_fraction(s, 0, forward(), 1), 0);
}

TEST(Camera, AbsentRoadUserIsInvisible) {
  scene::Scenario s;
  s.road_users.push_back(pedestrian(12, 0));
  s.road_users[0].start_s = 5;
  EXPECT_EQ(sensors::visible_fraction(s, 0, forward(), 0), 0);
}

// The fraction of `draws` images in which road user 0 is detected.
double detection_rate(const scene::Scenario& s, const CameraConfig& camera, const sensors::ClassifierModel& model,
                      int draws = 1000) {
  sensors::Rng rng(42);
  int hits = 0;
  for (int i = 0; i < draws; ++i)
    for (const auto& b : sensors::detect(s, 0, camera, model, rng)) hits += b.road_user == 0;
  return static_cast<double>(hits) / draws;
}

TEST(Camera, DetectionRateIsNearPMaxCloseByAndHalfAtRange50) {
  sensors::ClassifierModel model;
  model.false_positives_per_frame = 0;
  for (auto kind : {scene::Kind::pedestrian, scene::Kind::car}) {
    const auto& m = model.of(kind);
    for (auto [d, expected] : {std::pair{8.0, m.p_max}, std::pair{m.range50_m, m.p_max / 2}}) {
      scene::Scenario s;
      s.road_users.push_back(kind == scene::Kind::pedestrian ? pedestrian(d, 0) : car(d, 0));
      ASSERT_NEAR(sensors::visible_fraction(s, 0, forward(), 0), 1, 1e-9);
      EXPECT_NEAR(detection_rate(s, forward(), model), expected, 0.06) << scene::to_string(kind) << " at " << d << " m";
    }
  }
}

// The tuning: the paper's detection ranges, about 20 m for pedestrians and 40 m for cars, are
// where the default classifier's probability has fallen to half.
TEST(Camera, DefaultClassifierHalvesAtThePapersRanges) {
  sensors::ClassifierModel model;
  model.false_positives_per_frame = 0;
  for (auto [kind, before, after] :
       {std::tuple{scene::Kind::pedestrian, 20.0, 22.0}, std::tuple{scene::Kind::car, 40.0, 44.0}}) {
    const double half = model.of(kind).p_max / 2;
    for (double d : {before, after}) {
      scene::Scenario s;
      s.road_users.push_back(kind == scene::Kind::pedestrian ? pedestrian(d, 0) : car(d, 0));
      const double r = detection_rate(s, forward(), model);
      if (d == before)
        EXPECT_GT(r, half) << scene::to_string(kind) << " at " << d << " m";
      else
        EXPECT_LT(r, half) << scene::to_string(kind) << " at " << d << " m";
    }
  }
}

TEST(Camera, DetectionRateFallsWithDistanceAndVanishesFarAway) {
  sensors::ClassifierModel model;
  model.false_positives_per_frame = 0;
  double last = 1;
  for (double d : {10.0, 18.0, 22.0, 26.0, 40.0}) {
    scene::Scenario s;
    s.road_users.push_back(pedestrian(d, 0));
    const double r = detection_rate(s, forward(), model, 400);
    EXPECT_LE(r, last + 0.05) << d;
    last = r;
  }
  EXPECT_LT(last, 0.01);
}

TEST(Camera, HiddenRoadUserIsNeverDetected) {
  sensors::ClassifierModel model;
  scene::Scenario s;
  s.road_users.push_back(pedestrian(20, 0));
  s.buildings.push_back({{{10, -3}, {12, -3}, {12, 3}, {10, 3}}, 4});
  EXPECT_EQ(detection_rate(s, forward(), model, 200), 0);
}

TEST(Camera, BoxSurroundsTheRoadUsersImage) {
  sensors::ClassifierModel model;
  model.false_positives_per_frame = 0;
  model.p_misclassified = 0;
  scene::Scenario s;
  s.road_users.push_back(pedestrian(10, -1));
  const auto camera = forward();
  const auto centre = camera.project(Vec3(10, -1, 0.9));
  const auto head = camera.project(Vec3(10, -1, 1.75));
  const auto feet = camera.project(Vec3(10, -1, 0));
  ASSERT_TRUE(centre && head && feet);
  sensors::Rng rng(3);
  int n = 0;
  for (int i = 0; i < 100; ++i)
    for (const auto& b : sensors::detect(s, 0, camera, model, rng)) {
      ++n;
      EXPECT_EQ(b.road_user, 0);
      EXPECT_EQ(b.kind, scene::Kind::pedestrian);
      EXPECT_TRUE(b.contains(*centre));
      EXPECT_NEAR(b.v_min, head->y(), 6 * model.pixel_sigma + 5);  // + the box's depth
      EXPECT_NEAR(b.v_max, feet->y(), 6 * model.pixel_sigma + 5);
      EXPECT_GT(b.score, 0);
      EXPECT_LE(b.score, 1);
    }
  EXPECT_GT(n, 80);
}

TEST(Camera, MisclassificationReportsAnotherClass) {
  sensors::ClassifierModel model;
  model.false_positives_per_frame = 0;
  model.p_misclassified = 0.5;
  scene::Scenario s;
  s.road_users.push_back(pedestrian(10, 0));
  sensors::Rng rng(5);
  int other = 0, all = 0;
  for (int i = 0; i < 400; ++i)
    for (const auto& b : sensors::detect(s, 0, forward(), model, rng)) {
      ++all;
      other += b.kind != scene::Kind::pedestrian;
    }
  EXPECT_NEAR(static_cast<double>(other) / all, 0.5, 0.1);
}

TEST(Camera, FalsePositivesHaveNoRoadUser) {
  sensors::ClassifierModel model;
  model.false_positives_per_frame = 2;
  const auto camera = forward();
  sensors::Rng rng(9);
  int n = 0;
  for (int i = 0; i < 200; ++i)
    for (const auto& b : sensors::detect(scene::Scenario{}, 0, camera, model, rng)) {
      ++n;
      EXPECT_EQ(b.road_user, -1);
      EXPECT_GT(b.score, 0);
      EXPECT_LE(b.score, 1);
      EXPECT_GE(b.u_min, 0);
      EXPECT_LE(b.u_max, camera.width_px);
      EXPECT_LT(b.u_min, b.u_max);
      EXPECT_LT(b.v_min, b.v_max);
    }
  EXPECT_NEAR(n / 200.0, 2, 0.4);
}

TEST(Camera, SameSeedSameDetections) {
  sensors::ClassifierModel model;
  model.false_positives_per_frame = 0.5;
  scene::Scenario s;
  s.road_users.push_back(pedestrian(18, 2));
  s.road_users.push_back(car(35, -4));
  sensors::Rng a(11), b(11);
  for (int i = 0; i < 50; ++i) {
    const auto x = sensors::detect(s, 0, forward(), model, a), y = sensors::detect(s, 0, forward(), model, b);
    ASSERT_EQ(x.size(), y.size());
    for (std::size_t j = 0; j < x.size(); ++j) {
      EXPECT_EQ(x[j].u_min, y[j].u_min);
      EXPECT_EQ(x[j].score, y[j].score);
      EXPECT_EQ(x[j].road_user, y[j].road_user);
    }
  }
}

TEST(Rig, TwoCamerasFortyFiveDegreesApartAndTheLidar) {
  const auto rig = sensors::default_rig();
  ASSERT_EQ(rig.cameras.size(), 2u);
  EXPECT_EQ(rig.cameras[0].name, "camera-left");
  EXPECT_EQ(rig.cameras[1].name, "camera-right");
  EXPECT_DOUBLE_EQ(rig.cameras[0].mount.yaw_deg - rig.cameras[1].mount.yaw_deg, 45);
  EXPECT_EQ(rig.lidar.mount.position_m, Vec3(0, 0, 2.0));
  // Straight ahead both see a pedestrian (the fields overlap by 9 deg); 40 deg left only the left.
  scene::Scenario s;
  s.road_users.push_back(pedestrian(15, 0));
  s.road_users.push_back(pedestrian(15 * std::cos(40 * kDeg), 15 * std::sin(40 * kDeg)));
  s.road_users.push_back(pedestrian(15 * std::cos(40 * kDeg), -15 * std::sin(40 * kDeg)));
  const auto& left = rig.cameras[0];
  const auto& right = rig.cameras[1];
  EXPECT_GT(sensors::visible_fraction(s, 0, left, 0), 0.99);
  EXPECT_GT(sensors::visible_fraction(s, 0, right, 0), 0.99);
  EXPECT_GT(sensors::visible_fraction(s, 0, left, 1), 0.99);
  EXPECT_EQ(sensors::visible_fraction(s, 0, right, 1), 0);
  EXPECT_EQ(sensors::visible_fraction(s, 0, left, 2), 0);
  EXPECT_GT(sensors::visible_fraction(s, 0, right, 2), 0.99);
}

}  // namespace
