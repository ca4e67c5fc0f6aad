#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "cpm/reference/planning/hybrid_astar.hpp"

namespace {

using cpm::reference::planning::Footprint;
using cpm::reference::planning::Grid;
using cpm::reference::planning::Pose2;
using cpm::reference::planning::smooth;
using cpm::reference::planning::SmoothingOptions;

/// The summed turn between consecutive segments, rad.
double summed_turn(const std::vector<Pose2>& path) {
  double sum = 0;
  for (std::size_t k = 1; k + 1 < path.size(); ++k) {
    const double a = std::atan2(path[k].y - path[k - 1].y, path[k].x - path[k - 1].x);
    const double b = std::atan2(path[k + 1].y - path[k].y, path[k + 1].x - path[k].x);
    sum += std::abs(std::remainder(b - a, 2 * M_PI));
  }
  return sum;
}

/// Headings along the points, as the planner's path has them.
std::vector<Pose2> with_headings(std::vector<Pose2> path) {
  for (std::size_t k = 0; k < path.size(); ++k) {
    const Pose2& a = path[k == 0 ? 0 : k - 1];
    const Pose2& b = path[k + 1 == path.size() ? k : k + 1];
    path[k].yaw = std::atan2(b.y - a.y, b.x - a.x);
  }
  return path;
}

std::vector<Pose2> zig_zag() {
  std::vector<Pose2> path;
  for (int k = 0; k <= 60; ++k) path.push_back({5 + 0.2 * k, 10 + (k % 2 == 0 ? 0.08 : -0.08), 0});
  return with_headings(path);
}

void expect_same(const Pose2& a, const Pose2& b) {
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.y, b.y);
  EXPECT_EQ(a.yaw, b.yaw);
}

TEST(Smoother, ZigZagGetsSmootherWithItsEndsKept) {
  const Grid g(300, 100, 0.2);
  const Footprint fp;
  const auto path = zig_zag();
  const auto out = smooth(path, g, fp);
  ASSERT_EQ(out.size(), path.size());
  EXPECT_LT(summed_turn(out), 0.25 * summed_turn(path));
  expect_same(out.front(), path.front());
  expect_same(out.back(), path.back());
  for (std::size_t k = 1; k + 1 < out.size(); ++k) {
    // Headings follow the smoothed points; the points stay near the original (the data term).
    EXPECT_NEAR(out[k].yaw, std::atan2(out[k + 1].y - out[k - 1].y, out[k + 1].x - out[k - 1].x), 1e-12);
    EXPECT_LT(std::hypot(out[k].x - path[k].x, out[k].y - path[k].y), 0.1);
  }
}

TEST(Smoother, MoreIterationsSmoothMoreAndNoneChangesNothing) {
  const Grid g(300, 100, 0.2);
  const auto path = zig_zag();
  SmoothingOptions few;
  few.iterations = 2;
  const double t0 = summed_turn(path), t2 = summed_turn(smooth(path, g, Footprint{}, few)),
               t200 = summed_turn(smooth(path, g, Footprint{}));
  EXPECT_LT(t2, t0);
  EXPECT_LT(t200, t2);
  SmoothingOptions none;
  none.iterations = 0;
  const auto same = smooth(path, g, Footprint{}, none);
  for (std::size_t k = 0; k < path.size(); ++k) {
    EXPECT_EQ(same[k].x, path[k].x);
    EXPECT_EQ(same[k].y, path[k].y);
  }
}

// A detour round a (bloated) obstacle with a sharp apex: smoothing rounds it off, toward the
// obstacle.
TEST(Smoother, StaysCollisionFreeNextToAnObstacle) {
  const auto tent = [](double x) { return std::max(0.0, 4.0 - std::abs(x - 20)); };
  std::vector<Pose2> raw;
  for (int k = 0; k <= 160; ++k) raw.push_back({4 + 0.2 * k, 6 + tent(4 + 0.2 * k), 0});
  const auto path = with_headings(raw);
  const Footprint fp;
  const Grid free(300, 100, 0.2);
  Grid blocked = free;
  // Lethal under the apex up to a margin: a point that moves inward by more hits it.
  for (int j = 0; j < blocked.height(); ++j)
    for (int i = 0; i < blocked.width(); ++i) {
      const double x = (i + 0.5) * 0.2, y = (j + 0.5) * 0.2;
      if (x > 17 && x < 23 && y > 8 && y < 6 + tent(x) - 0.3) blocked.set(i, j, Grid::kLethal);
    }
  for (const Pose2& p : path) ASSERT_TRUE(fp.fits(blocked, p));
  SmoothingOptions strong;
  strong.smoothness_weight = 0.5;
  strong.data_weight = 0.02;
  strong.cost_weight = 0;
  // Without the obstacle the smoothed path would cut into it: the test can fail.
  const auto unguarded = smooth(path, free, fp, strong);
  int would_hit = 0;
  for (const Pose2& p : unguarded) would_hit += !fp.fits(blocked, p);
  ASSERT_GT(would_hit, 0);
  const auto out = smooth(path, blocked, fp, strong);
  for (std::size_t k = 0; k < out.size(); ++k) EXPECT_TRUE(fp.fits(blocked, out[k])) << "pose " << k;
  expect_same(out.front(), path.front());
  expect_same(out.back(), path.back());
  EXPECT_LT(summed_turn(out), summed_turn(path));
}

TEST(Smoother, MovesAwayFromCostlyCells) {
  Grid g(300, 100, 0.2);
  for (int j = 0; j < 50; ++j)
    for (int i = 0; i < g.width(); ++i) g.set(i, j, 200);  // y < 10: costly
  std::vector<Pose2> raw;
  for (int k = 0; k <= 100; ++k) raw.push_back({5 + 0.2 * k, 10.05, 0});
  const auto path = with_headings(raw);
  SmoothingOptions o;
  o.cost_weight = 1.0;
  const auto out = smooth(path, g, Footprint{}, o);
  double mean = 0;
  for (std::size_t k = 1; k + 1 < out.size(); ++k) {
    EXPECT_GE(out[k].y, 10.05);
    mean += out[k].y;
  }
  mean /= static_cast<double>(out.size() - 2);
  EXPECT_GT(mean, 10.1);
  o.cost_weight = 0;
  const auto plain = smooth(path, g, Footprint{}, o);
  for (std::size_t k = 0; k < plain.size(); ++k) EXPECT_NEAR(plain[k].y, 10.05, 1e-9);
}

TEST(Smoother, KeepsTheHeadingOfAReversedPathAndItsCusp) {
  const Grid g(300, 100, 0.2);
  // Backwards along +x (heading pi), then forwards back: a cusp at the turning point.
  std::vector<Pose2> path;
  for (int k = 0; k <= 30; ++k) path.push_back({10 + 0.2 * k, 10 + 0.02 * (k % 2), M_PI});
  const Pose2 cusp = path.back();
  for (int k = 1; k <= 30; ++k) path.push_back({cusp.x - 0.2 * k, 10 + 0.02 * (k % 2), M_PI});
  const auto out = smooth(path, g, Footprint{});
  for (std::size_t k = 1; k < 30; ++k) EXPECT_LT(std::abs(std::remainder(out[k].yaw - M_PI, 2 * M_PI)), 0.3) << k;
  for (std::size_t k = 31; k + 1 < out.size(); ++k)
    EXPECT_LT(std::abs(std::remainder(out[k].yaw - M_PI, 2 * M_PI)), 0.3) << k;
  expect_same(out[30], path[30]);
}

TEST(Smoother, ShortPathsAndBadOptions) {
  const Grid g(300, 100, 0.2);
  const std::vector<Pose2> two{{5, 5, 0}, {5.2, 5, 0}};
  const auto out = smooth(two, g, Footprint{});
  ASSERT_EQ(out.size(), 2u);
  expect_same(out[0], two[0]);
  expect_same(out[1], two[1]);
  EXPECT_TRUE(smooth({}, g, Footprint{}).empty());
  SmoothingOptions bad;
  bad.iterations = -1;
  EXPECT_THROW(smooth(two, g, Footprint{}, bad), std::invalid_argument);
  bad = {};
  bad.smoothness_weight = -0.1;
  EXPECT_THROW(smooth(two, g, Footprint{}, bad), std::invalid_argument);
}

}  // namespace
