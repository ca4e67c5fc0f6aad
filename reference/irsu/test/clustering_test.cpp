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

}  // namespace
}  // namespace cpm::reference::irsu
