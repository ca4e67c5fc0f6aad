#include "cpm/reference/irsu/fusion.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include "cpm/reference/irsu/projection.hpp"
#include "synthetic.hpp"

namespace cpm::reference::irsu {
namespace {

using test::append;
using test::near_side;
using test::point;

const sensors::Vec3 lidar(0, 0, 2.0);

/// A camera facing +x, 2.2 m up, pitched 5 deg down.
sensors::CameraConfig camera() { return sensors::CameraConfig{}; }

struct Scene {
  std::vector<sensors::LidarPoint> points;
  std::vector<Cluster> clusters;
  std::vector<std::optional<sensors::Pixel>> pixels;
  /// The cluster holding point `i`.
  int cluster_of(int i) const {
    for (size_t c = 0; c < clusters.size(); ++c)
      for (int m : clusters[c].members)
        if (m == i) return static_cast<int>(c);
    return -1;
  }
};

Scene make(std::vector<sensors::LidarPoint> points, const ClusterModel& model = {}) {
  Scene s;
  s.points = std::move(points);
  s.clusters = cluster(s.points, model);
  s.pixels = project(s.points, camera());
  return s;
}

std::vector<sensors::Box> boxes_of(std::initializer_list<std::optional<sensors::Box>> boxes) {
  std::vector<sensors::Box> out;
  for (const auto& b : boxes) {
    EXPECT_TRUE(b.has_value());
    if (b) out.push_back(*b);
  }
  return out;
}

TEST(Fusion, TheBoxTakesTheClusterInsideIt) {
  // A pedestrian at 10 m (road user 5, a few returns of road user 6 mixed in), a car further
  // right, and a small far cluster that projects inside the pedestrian's box.
  auto pedestrian = near_side({10, 0}, 0.5, 0.5, 0.3, 1.7, 5);
  for (int i = 0; i < 10; ++i) pedestrian[i].road_user = 6;
  auto points = pedestrian;
  append(points, near_side({15, -4}, 1.8, 4.0, 0.3, 1.4, 2));
  append(points, test::blob({30, 0, 0.4}, 2, 0.1));  // no road user
  const Scene s = make(points);
  ASSERT_EQ(s.clusters.size(), 3u);

  const auto boxes = boxes_of({test::box_around(pedestrian, camera(), scene::Kind::pedestrian, 0.8)});
  // The far blob's returns are in the box too, but the pedestrian has more.
  int far_inside = 0;
  for (int i : s.clusters[2].members) far_inside += s.pixels[i] && boxes[0].contains(*s.pixels[i]);
  ASSERT_GT(far_inside, 0);

  const auto d = fuse(boxes, s.clusters, s.points, s.pixels, 3, lidar);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].cluster, s.cluster_of(0));
  EXPECT_EQ(d[0].kind, scene::Kind::pedestrian);
  EXPECT_DOUBLE_EQ(d[0].score, 0.8);
  EXPECT_EQ(d[0].camera, 3);
  EXPECT_EQ(d[0].points, static_cast<int>(pedestrian.size()));
  EXPECT_EQ(d[0].road_user, 5);
  EXPECT_NEAR(d[0].size_m.z(), 1.4, 1e-9);
  EXPECT_NEAR(d[0].size_m.y(), 0.5, 1e-9);

  // The far blob alone, boxed: no road user in its returns.
  const auto far =
      fuse(boxes_of({test::box_around(test::blob({30, 0, 0.4}, 2, 0.1), camera(), scene::Kind::car, 0.5, 1)}),
           s.clusters, s.points, s.pixels, 0, lidar);
  ASSERT_EQ(far.size(), 1u);
  EXPECT_EQ(far[0].cluster, 2);
  EXPECT_EQ(far[0].road_user, -1);
}

TEST(Fusion, ABoxWithoutItsClusterGivesNothing) {
  const auto pedestrian = near_side({10, 0}, 0.5, 0.5, 0.3, 1.7, 5);
  const Scene s = make(pedestrian);
  ASSERT_EQ(s.clusters.size(), 1u);
  // Sky: the image's top-left corner.
  const sensors::Box sky{0, 0, 100, 50, scene::Kind::pedestrian, 0.9, -1};
  EXPECT_TRUE(fuse({sky}, s.clusters, s.points, s.pixels, 0, lidar).empty());
  // A box around the head only: less than min_inside of the cluster's returns in it.
  std::vector<sensors::LidarPoint> head;
  for (const auto& p : pedestrian)
    if (p.position_m.z() > 1.35) head.push_back(p);
  const auto boxes = boxes_of({test::box_around(head, camera(), scene::Kind::pedestrian, 0.9, 1)});
  EXPECT_TRUE(fuse(boxes, s.clusters, s.points, s.pixels, 0, lidar).empty());
  FusionModel lenient;
  lenient.min_inside = 0.2;
  EXPECT_EQ(fuse(boxes, s.clusters, s.points, s.pixels, 0, lidar, lenient).size(), 1u);
  EXPECT_TRUE(fuse({}, s.clusters, s.points, s.pixels, 0, lidar).empty());
}

TEST(Fusion, TheCentreIsHalfADepthBehindTheNearSide) {
  // A pedestrian at (8, 3): the lidar sees its front 0.25 m nearer; so does a car's, 1 m nearer.
  const Eigen::Vector2d centre(8, 3);
  const auto pedestrian = near_side(centre, 0.5, 0.5, 0.3, 1.7);
  const Scene s = make(pedestrian);
  ASSERT_EQ(s.clusters.size(), 1u);
  const auto box = test::box_around(pedestrian, camera(), scene::Kind::pedestrian, 0.9);
  ASSERT_TRUE(box);
  const auto d = fuse({*box}, s.clusters, s.points, s.pixels, 0, lidar);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_NEAR(d[0].position_m.x(), centre.x(), 1e-9);
  EXPECT_NEAR(d[0].position_m.y(), centre.y(), 1e-9);
  EXPECT_NEAR(d[0].position_m.z(), 1.0, 1e-9);  // the cluster's middle height

  // The same returns boxed as a car: 0.5 m across the ray, narrower than a car's front, so a car
  // seen head-on: its centre is half a length behind.
  auto car_box = *box;
  car_box.kind = scene::Kind::car;
  const auto c = fuse({car_box}, s.clusters, s.points, s.pixels, 0, lidar);
  ASSERT_EQ(c.size(), 1u);
  const Eigen::Vector2d centroid = s.clusters[0].centroid.head<2>();
  const Eigen::Vector2d shift = c[0].position_m.head<2>() - centroid;
  EXPECT_NEAR(shift.norm(), FusionModel{}.car_length_m / 2, 1e-9);
  EXPECT_NEAR(shift.normalized().dot(centroid.normalized()), 1, 1e-12);  // away from the lidar
}

TEST(Fusion, ACarsDepthFollowsTheFaceTheLidarSees) {
  const FusionModel model;
  const Eigen::Vector2d centre(20, 0);
  // Head-on: the front, 1.8 m across, 2.25 m before the centre; from the side: 4.5 m across, 0.9 m.
  for (const auto& [across, depth] : {std::pair{1.8, 4.5}, std::pair{4.5, 1.8}}) {
    const auto car = near_side(centre, across, depth, 0.3, 1.4);
    const Scene s = make(car);
    ASSERT_EQ(s.clusters.size(), 1u);
    const auto box = test::box_around(car, camera(), scene::Kind::car, 0.9);
    ASSERT_TRUE(box);
    const auto d = fuse({*box}, s.clusters, s.points, s.pixels, 0, lidar, model);
    ASSERT_EQ(d.size(), 1u);
    EXPECT_LT((d[0].position_m.head<2>() - centre).norm(), 0.06) << across << " across";
    // The depth's own uncertainty is radial: along x here.
    EXPECT_GT(d[0].covariance_m2(0, 0),
              d[0].covariance_m2(1, 1) + 0.8 * model.car_depth_sigma_m * model.car_depth_sigma_m);
  }
}

TEST(Fusion, CovarianceIsSpreadOverCountPlusRangeNoise) {
  const FusionModel model;
  double previous_trace = 0;
  for (double range : {5.0, 15.0, 40.0}) {
    const Eigen::Vector2d centre = range * Eigen::Vector2d(std::cos(0.2), std::sin(0.2));
    const auto pedestrian = near_side(centre, 0.5, 0.5, 0.3, 1.7);
    const Scene s = make(pedestrian);
    ASSERT_EQ(s.clusters.size(), 1u);
    const auto box = test::box_around(pedestrian, camera(), scene::Kind::pedestrian, 0.9);
    ASSERT_TRUE(box);
    const auto d = fuse({*box}, s.clusters, s.points, s.pixels, 0, lidar, model);
    ASSERT_EQ(d.size(), 1u);
    const Eigen::Matrix2d& cov = d[0].covariance_m2;

    // Expected: the sample covariance of the returns' (x, y) over their number, plus sigma^2
    // radially and tangentially (the same sigma both ways: isotropic).
    const Eigen::Vector2d mean = s.clusters[0].centroid.head<2>();
    Eigen::Matrix2d spread = Eigen::Matrix2d::Zero();
    for (const auto& p : pedestrian) {
      const Eigen::Vector2d e = p.position_m.head<2>() - mean;
      spread += e * e.transpose();
    }
    const double n = static_cast<double>(pedestrian.size());
    spread /= n - 1;
    const double sigma = model.sigma0_m + model.sigma_per_m * mean.norm();
    const Eigen::Matrix2d expected = spread / n + sigma * sigma * Eigen::Matrix2d::Identity();
    EXPECT_TRUE(cov.isApprox(expected, 1e-9)) << cov << "\nvs\n" << expected;

    EXPECT_EQ(cov(0, 1), cov(1, 0));
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov);
    EXPECT_GT(eig.eigenvalues().minCoeff(), 0);
    EXPECT_GT(cov.trace(), previous_trace);
    previous_trace = cov.trace();
  }
}

TEST(Fusion, OneReturnStillGivesAPositiveDefiniteCovariance) {
  ClusterModel single;
  single.min_points = 1;
  const Scene s = make({point({10, 0, 1})}, single);
  ASSERT_EQ(s.clusters.size(), 1u);
  const auto box = test::box_around(s.points, camera(), scene::Kind::pedestrian, 0.9);
  FusionModel no_noise;
  no_noise.sigma0_m = 0;
  no_noise.sigma_per_m = 0;
  const auto d = fuse({*box}, s.clusters, s.points, s.pixels, 0, {10, 0, 2}, no_noise);  // lidar on top of it
  ASSERT_EQ(d.size(), 1u);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(d[0].covariance_m2);
  EXPECT_GT(eig.eigenvalues().minCoeff(), 0);
  EXPECT_TRUE(d[0].position_m.allFinite());
}

TEST(Fusion, TwoBoxesOnOneClusterGoToTheHigherScore) {
  const auto pedestrian = near_side({10, 0}, 0.5, 0.5, 0.3, 1.7, 1);
  const auto car = near_side({15, -4}, 1.8, 4.0, 0.3, 1.4, 2);
  auto points = pedestrian;
  append(points, car);
  const Scene s = make(points);
  ASSERT_EQ(s.clusters.size(), 2u);
  const auto low = test::box_around(pedestrian, camera(), scene::Kind::cyclist, 0.6);
  const auto high = test::box_around(pedestrian, camera(), scene::Kind::pedestrian, 0.9, 10);
  const auto car_box = test::box_around(car, camera(), scene::Kind::car, 0.7);
  for (const auto& boxes : {boxes_of({low, high, car_box}), boxes_of({high, car_box, low})}) {
    const auto d = fuse(boxes, s.clusters, s.points, s.pixels, 1, lidar);
    ASSERT_EQ(d.size(), 2u);
    int pedestrians = 0;
    for (const auto& x : d) {
      if (x.road_user == 1) {
        ++pedestrians;
        EXPECT_EQ(x.kind, scene::Kind::pedestrian);
        EXPECT_DOUBLE_EQ(x.score, 0.9);
      } else {
        EXPECT_EQ(x.kind, scene::Kind::car);
      }
    }
    EXPECT_EQ(pedestrians, 1);
  }
}

TEST(Fusion, ClusterOfTwoPedestriansSideBySideIsSplitBetweenTheirBoxes) {
  // Two pedestrians 0.8 m apart across the ray: their near sides are 0.3 m apart, one cluster.
  const auto left = near_side({12, 0.4}, 0.5, 0.5, 0.3, 1.7, 1);
  const auto right = near_side({12, -0.4}, 0.5, 0.5, 0.3, 1.7, 2);
  auto points = left;
  append(points, right);
  const Scene s = make(points);
  ASSERT_EQ(s.clusters.size(), 1u);
  const auto box_left = test::box_around(left, camera(), scene::Kind::pedestrian, 0.8, 2);
  const auto box_right = test::box_around(right, camera(), scene::Kind::pedestrian, 0.7, 2);
  const auto d = fuse(boxes_of({box_left, box_right}), s.clusters, s.points, s.pixels, 0, lidar);
  ASSERT_EQ(d.size(), 2u);
  for (const auto& x : d) {
    const Eigen::Vector2d truth = x.road_user == 1 ? Eigen::Vector2d(12, 0.4) : Eigen::Vector2d(12, -0.4);
    EXPECT_LT((x.position_m.head<2>() - truth).norm(), 0.1) << x.road_user << " " << x.position_m.transpose();
    EXPECT_EQ(x.cluster, 0);
    EXPECT_LT(x.points, static_cast<int>(points.size()));
  }
  EXPECT_NE(d[0].road_user, d[1].road_user);
  // One pedestrian boxed twice (the boxes overlap): one detection, the higher score's.
  const auto again = test::box_around(left, camera(), scene::Kind::cyclist, 0.9, 4);
  const auto one = fuse(boxes_of({box_left, again}), s.clusters, s.points, s.pixels, 0, lidar);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0].kind, scene::Kind::cyclist);
}

}  // namespace
}  // namespace cpm::reference::irsu
