#include "cpm/reference/irsu/clustering.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <random>
#include <set>

#include "synthetic.hpp"

namespace cpm::reference::irsu {
namespace {

using test::append;
using test::blob;
using test::point;

TEST(Clustering, BlobsTwoMetresApartAreTwoClusters) {
  auto points = blob({10, 0, 1});
  append(points, blob({12, 0, 1}));
  const auto clusters = cluster(points);
  ASSERT_EQ(clusters.size(), 2u);
  EXPECT_EQ(clusters[0].members.size(), 64u);
  EXPECT_EQ(clusters[1].members.size(), 64u);
  EXPECT_NEAR(clusters[0].centroid.x(), 10, 1e-9);
  EXPECT_NEAR(clusters[1].centroid.x(), 12, 1e-9);
  EXPECT_NEAR(clusters[0].centroid.z(), 1, 1e-9);
  // Bounds: the blob's cube, 0.3 m on a side.
  EXPECT_NEAR(clusters[1].min.x(), 11.85, 1e-9);
  EXPECT_NEAR(clusters[1].max.x(), 12.15, 1e-9);
  EXPECT_NEAR(clusters[1].min.z(), 0.85, 1e-9);
  EXPECT_NEAR(clusters[1].max.z(), 1.15, 1e-9);
}

TEST(Clustering, BlobsCloserThanTheRadiusAreOne) {
  auto points = blob({10, 0, 1});
  append(points, blob({10, 0.3, 1}));
  const auto clusters = cluster(points);
  ASSERT_EQ(clusters.size(), 1u);
  EXPECT_EQ(clusters[0].members.size(), 128u);
}

TEST(Clustering, ChainsOfNeighboursJoin) {
  // A wall: each return 0.5 m from the next, 10 m end to end. Not one pair of ends is in radius,
  // yet the wall is one cluster.
  std::vector<sensors::LidarPoint> points;
  for (int i = 0; i <= 20; ++i) points.push_back(point({5, -5 + 0.5 * i, 1}));
  const auto clusters = cluster(points);
  ASSERT_EQ(clusters.size(), 1u);
  EXPECT_EQ(clusters[0].members.size(), 21u);
  // With a smaller radius, every return is alone, hence dropped.
  ClusterModel tight;
  tight.radius_m = 0.4;
  EXPECT_TRUE(cluster(points, tight).empty());
}

TEST(Clustering, MinAndMaxPointsDropClusters) {
  auto points = blob({10, 0, 1});                            // 64
  append(points, {point({20, 0, 1}), point({20, 0.1, 1})});  // 2: below min_points
  append(points, blob({30, 0, 1}, 2));                       // 8
  const auto clusters = cluster(points);
  ASSERT_EQ(clusters.size(), 2u);
  EXPECT_EQ(clusters[0].members.size(), 64u);
  EXPECT_EQ(clusters[1].members.size(), 8u);
  ClusterModel model;
  model.min_points = 9;
  model.max_points = 63;
  EXPECT_TRUE(cluster(points, model).empty());
  model.min_points = 2;
  EXPECT_EQ(cluster(points, model).size(), 2u);  // the pair and the 8
  EXPECT_TRUE(cluster({}).empty());
  // Radius 0: every return alone.
  model.radius_m = 0;
  model.min_points = 1;
  model.max_points = 1;
  EXPECT_EQ(cluster(points, model).size(), points.size());
}

TEST(Clustering, OrderIsBySmallestMemberWhateverTheInputOrder) {
  std::vector<sensors::LidarPoint> points;
  for (int b = 0; b < 6; ++b) append(points, blob({5.0 + 3 * b, b % 2 ? 2.0 : -2.0, 1}, 3, 0.1, b));
  std::mt19937_64 rng(42);
  for (int trial = 0; trial < 5; ++trial) {
    std::shuffle(points.begin(), points.end(), rng);
    const auto clusters = cluster(points);
    ASSERT_EQ(clusters.size(), 6u);
    std::set<int> users;
    for (size_t c = 0; c < clusters.size(); ++c) {
      const auto& m = clusters[c].members;
      ASSERT_EQ(m.size(), 27u);
      EXPECT_TRUE(std::is_sorted(m.begin(), m.end()));
      if (c > 0) {
        EXPECT_LT(clusters[c - 1].members.front(), m.front());
      }
      // Each cluster is exactly one blob.
      for (int i : m) EXPECT_EQ(points[i].road_user, points[m.front()].road_user);
      users.insert(points[m.front()].road_user);
    }
    EXPECT_EQ(users.size(), 6u);
    // Same input, same output.
    const auto again = cluster(points);
    ASSERT_EQ(again.size(), clusters.size());
    for (size_t c = 0; c < clusters.size(); ++c) EXPECT_EQ(again[c].members, clusters[c].members);
  }
}

/// The connected components of "closer than r", by brute force over all pairs.
std::vector<std::vector<int>> components(const std::vector<sensors::LidarPoint>& points, double r) {
  const int n = static_cast<int>(points.size());
  std::vector<int> label(n, -1);
  std::vector<std::vector<int>> out;
  for (int s = 0; s < n; ++s) {
    if (label[s] >= 0) continue;
    std::vector<int> queue{s};
    label[s] = static_cast<int>(out.size());
    for (size_t h = 0; h < queue.size(); ++h)
      for (int j = 0; j < n; ++j)
        if (label[j] < 0 && (points[queue[h]].position_m - points[j].position_m).squaredNorm() < r * r) {
          label[j] = label[s];
          queue.push_back(j);
        }
    std::sort(queue.begin(), queue.end());
    out.push_back(queue);
  }
  return out;
}

TEST(Clustering, SameComponentsAsAllPairs) {
  // Random clouds from sparse to dense, with dense surfaces (a lidar's near side) among them.
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 12; ++trial) {
    const double extent = 2.0 + trial;  // the same number of returns in a growing box
    std::uniform_real_distribution<double> u(-extent, extent);
    std::vector<sensors::LidarPoint> points;
    for (int i = 0; i < 600; ++i) points.push_back(point({u(rng), u(rng), 0.5 * u(rng)}));
    for (int i = 0; i < 400; ++i) points.push_back(point({extent * 0.3, 0.005 * i, 0.5 + (i % 7) * 0.2}));
    std::shuffle(points.begin(), points.end(), rng);
    ClusterModel model;
    model.min_points = 1;
    const auto clusters = cluster(points, model);
    const auto expected = components(points, model.radius_m);
    ASSERT_EQ(clusters.size(), expected.size()) << "trial " << trial;
    for (size_t c = 0; c < clusters.size(); ++c) EXPECT_EQ(clusters[c].members, expected[c]);
  }
}

}  // namespace
}  // namespace cpm::reference::irsu
