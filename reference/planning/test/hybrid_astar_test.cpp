#include "cpm/reference/planning/hybrid_astar.hpp"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <new>
#include <stdexcept>

// Counts operator new (the planner allocates through std::vector only) while g_counting is set,
// for the replanning-allocates-nothing test; the whole test binary uses it.
namespace {
long g_allocations = 0;
bool g_counting = false;
// Out of line: inlined, GCC would see new paired with free and warn (-Wmismatched-new-delete).
[[gnu::noinline]] void counted_free(void* p) noexcept { std::free(p); }
}  // namespace
void* operator new(std::size_t n) {
  if (g_counting) ++g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void operator delete(void* p) noexcept { counted_free(p); }
void operator delete(void* p, std::size_t) noexcept { counted_free(p); }
void operator delete[](void* p) noexcept { counted_free(p); }
void operator delete[](void* p, std::size_t) noexcept { counted_free(p); }

namespace {

using cpm::reference::planning::Footprint;
using cpm::reference::planning::Grid;
using cpm::reference::planning::HybridAStar;
using cpm::reference::planning::HybridAStarOptions;
using cpm::reference::planning::Plan;
using cpm::reference::planning::Pose2;

constexpr double kRes = 0.2;

/// The benchmark's road: 60 m x 20 m at 0.2 m.
Grid road(std::uint8_t fill = 0) { return Grid(300, 100, kRes, fill); }

/// Sets every cell whose centre is in [x0, x1] x [y0, y1] (already bloated, as the cost map does).
void fill(Grid& g, double x0, double y0, double x1, double y1, std::uint8_t cost) {
  for (int j = 0; j < g.height(); ++j)
    for (int i = 0; i < g.width(); ++i) {
      const double x = (i + 0.5) * g.resolution(), y = (j + 0.5) * g.resolution();
      if (x >= x0 && x <= x1 && y >= y0 && y <= y1) g.set(i, j, cost);
    }
}

/// The costliest cell under the footprint's circle centres.
int footprint_cost(const Grid& g, const Footprint& fp, const Pose2& p) {
  int worst = 0;
  for (double d : fp.circle_offsets_m)
    worst = std::max<int>(worst, g.cost_at(p.x + d * std::cos(p.yaw), p.y + d * std::sin(p.yaw)));
  return worst;
}

double angle_diff(double a, double b) { return std::remainder(a - b, 2 * M_PI); }

/// What every found plan must be: from the start, every pose fitting, poses at most about a cell
/// apart, the end within the goal's tolerance, one reversing flag per pose.
void expect_valid(const Plan& plan, const Grid& g, const Pose2& start, const Pose2& goal, const HybridAStarOptions& o) {
  ASSERT_TRUE(plan.found) << plan.failure;
  ASSERT_GE(plan.path.size(), 1u);
  ASSERT_EQ(plan.reversing.size(), plan.path.size());
  EXPECT_TRUE(plan.failure.empty());
  EXPECT_DOUBLE_EQ(plan.path.front().x, start.x);
  EXPECT_DOUBLE_EQ(plan.path.front().y, start.y);
  double length = 0;
  for (std::size_t k = 0; k < plan.path.size(); ++k) {
    const Pose2& p = plan.path[k];
    EXPECT_TRUE(o.footprint.fits(g, p)) << "pose " << k << " (" << p.x << ", " << p.y << ", " << p.yaw << ")";
    if (k > 0) {
      const double d = std::hypot(p.x - plan.path[k - 1].x, p.y - plan.path[k - 1].y);
      EXPECT_LE(d, g.resolution() + 1e-9) << "between poses " << k - 1 << " and " << k;
      length += d;
    }
  }
  EXPECT_NEAR(plan.length_m, length, 1e-6);
  const Pose2& end = plan.path.back();
  EXPECT_LE(std::hypot(end.x - goal.x, end.y - goal.y), o.goal_tolerance_m + 1e-9);
  EXPECT_LE(std::abs(angle_diff(end.yaw, goal.yaw)), 2 * M_PI / o.headings + 1e-9);
}

TEST(HybridAStar, StraightGoalGivesAStraightPath) {
  const Grid g = road();
  HybridAStar planner;
  const Pose2 start{5, 10, 0}, goal{45, 10, 0};
  const Plan plan = planner.plan(g, start, goal);
  expect_valid(plan, g, start, goal, planner.options());
  EXPECT_NEAR(plan.length_m, 40.0, 0.02 * 40.0);
  for (std::size_t k = 0; k < plan.path.size(); ++k) {
    EXPECT_NEAR(plan.path[k].y, 10.0, 0.05);
    EXPECT_FALSE(plan.reversing[k]);
  }
  EXPECT_GE(plan.expansions, 1);
}

TEST(HybridAStar, LaneChangeKeepsToTheTurningRadius) {
  const Grid g = road();
  HybridAStar planner;
  const Pose2 start{5, 10, 0}, goal{35, 13.5, 0};
  const Plan plan = planner.plan(g, start, goal);
  expect_valid(plan, g, start, goal, planner.options());
  EXPECT_GT(plan.length_m, 30.0);
  EXPECT_LT(plan.length_m, 31.0);
  // The curvature of the circle through three consecutive points; slack for the points' rounding.
  const double limit = 1 / planner.options().turning_radius_m;
  double most = 0;
  for (std::size_t k = 1; k + 1 < plan.path.size(); ++k) {
    const Pose2 &a = plan.path[k - 1], &b = plan.path[k], &c = plan.path[k + 1];
    const double ab = std::hypot(b.x - a.x, b.y - a.y), bc = std::hypot(c.x - b.x, c.y - b.y),
                 ca = std::hypot(a.x - c.x, a.y - c.y);
    const double cross = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
    const double curvature = 2 * std::abs(cross) / (ab * bc * ca);
    EXPECT_LE(curvature, limit * 1.05) << "at pose " << k;
    most = std::max(most, curvature);
  }
  EXPECT_GT(most, 0.5 * limit);  // it does turn: the check looked at real arcs
}

TEST(HybridAStar, DetoursAroundAnObstacleInTheLane) {
  Grid g = road();
  fill(g, 20, 7, 24, 13, Grid::kLethal);
  HybridAStar planner;
  const Pose2 start{5, 10, 0}, goal{45, 10, 0};
  const Plan plan = planner.plan(g, start, goal);
  expect_valid(plan, g, start, goal, planner.options());
  for (const Pose2& p : plan.path) EXPECT_FALSE(p.x >= 20 && p.x <= 24 && p.y >= 7 && p.y <= 13);
  EXPECT_GT(plan.length_m, 40.5);
  EXPECT_GT(plan.expansions, 1);  // the first analytic curve, straight through it, was refused
}

TEST(HybridAStar, StartOnTheGoalIsAOnePosePath) {
  const Grid g = road();
  HybridAStar planner;
  const Plan plan = planner.plan(g, {20, 10, 0.3}, {20.1, 10, 0.3});
  expect_valid(plan, g, {20, 10, 0.3}, {20.1, 10, 0.3}, planner.options());
  EXPECT_EQ(plan.path.size(), 1u);
  EXPECT_EQ(plan.expansions, 1);
  EXPECT_EQ(plan.length_m, 0);
}

TEST(HybridAStar, AWallAcrossTheGridHasNoPath) {
  Grid g = road();
  fill(g, 25, 0, 26, 20, Grid::kLethal);
  HybridAStar planner;
  const Plan plan = planner.plan(g, {5, 10, 0}, {45, 10, 0});
  EXPECT_FALSE(plan.found);
  EXPECT_TRUE(plan.path.empty());
  EXPECT_TRUE(plan.reversing.empty());
  EXPECT_EQ(plan.failure, "the goal cannot be reached");
}

TEST(HybridAStar, ExpansionLimitEndsTheSearch) {
  Grid g = road();
  fill(g, 20, 7, 24, 13, Grid::kLethal);
  HybridAStarOptions o;
  o.max_expansions = 5;
  HybridAStar planner(o);
  const Plan plan = planner.plan(g, {5, 10, 0}, {45, 10, 0});
  EXPECT_FALSE(plan.found);
  EXPECT_EQ(plan.expansions, 5);
  EXPECT_EQ(plan.failure, "no path within 5 expansions");
}

TEST(HybridAStar, StartOrGoalInCollisionOrOutside) {
  Grid g = road();
  fill(g, 30, 8, 32, 12, Grid::kLethal);
  HybridAStar planner;
  EXPECT_EQ(planner.plan(g, {30.5, 10, 0}, {45, 10, 0}).failure, "start is in collision");
  // The front circle, 2.75 m ahead, on the obstacle.
  EXPECT_EQ(planner.plan(g, {28, 10, 0}, {45, 10, 0}).failure, "start is in collision");
  EXPECT_EQ(planner.plan(g, {5, 10, 0}, {31, 10, M_PI}).failure, "goal is in collision");
  EXPECT_EQ(planner.plan(g, {-1, 10, 0}, {45, 10, 0}).failure, "start is outside the grid");
  EXPECT_EQ(planner.plan(g, {5, 21, 0}, {45, 10, 0}).failure, "start is outside the grid");
  EXPECT_EQ(planner.plan(g, {std::nan(""), 10, 0}, {45, 10, 0}).failure, "start is outside the grid");
  EXPECT_EQ(planner.plan(g, {5, 10, 0}, {61, 10, 0}).failure, "goal is outside the grid");
  const Plan p = planner.plan(g, {30.5, 10, 0}, {45, 10, 0});
  EXPECT_FALSE(p.found);
  EXPECT_TRUE(p.path.empty());
  EXPECT_EQ(p.expansions, 0);
}

// The lower half of the road is the opposite lane (cost 100); an obstacle in the own lane.
TEST(HybridAStar, AvoidsACostBandWhenAFreeRouteExists) {
  Grid g = road();
  fill(g, 0, 0, 60, 10, 100);
  fill(g, 20, 10, 24, 14.5, Grid::kLethal);  // leaves the upper part of the own lane free
  HybridAStar planner;
  const Pose2 start{5, 12, 0}, goal{45, 12, 0};
  const Plan plan = planner.plan(g, start, goal);
  expect_valid(plan, g, start, goal, planner.options());
  for (std::size_t k = 0; k < plan.path.size(); ++k)
    EXPECT_EQ(footprint_cost(g, planner.options().footprint, plan.path[k]), 0) << "pose " << k;
  EXPECT_TRUE(std::any_of(plan.path.begin(), plan.path.end(), [](const Pose2& p) { return p.y > 14.5; }));
}

TEST(HybridAStar, UsesTheCostBandWhenTheFreeHalfIsBlocked) {
  Grid g = road();
  fill(g, 0, 0, 60, 10, 100);
  fill(g, 20, 10, 24, 20, Grid::kLethal);
  HybridAStar planner;
  const Pose2 start{5, 15, 0}, goal{45, 15, 0};
  const Plan plan = planner.plan(g, start, goal);
  expect_valid(plan, g, start, goal, planner.options());
  EXPECT_TRUE(std::any_of(plan.path.begin(), plan.path.end(),
                          [&](const Pose2& p) { return footprint_cost(g, planner.options().footprint, p) == 100; }));
  EXPECT_TRUE(std::any_of(plan.path.begin(), plan.path.end(), [](const Pose2& p) { return p.y < 10; }));
}

TEST(HybridAStar, ReplanningGivesTheSamePath) {
  Grid g = road();
  fill(g, 20, 7, 24, 13, Grid::kLethal);
  fill(g, 0, 0, 60, 5, 50);
  HybridAStar planner;
  const Pose2 start{5, 10, 0.1}, goal{45, 11, -0.2};
  const Plan a = planner.plan(g, start, goal);
  const Plan b = planner.plan(g, start, goal);
  HybridAStar fresh;
  const Plan c = fresh.plan(g, start, goal);
  ASSERT_TRUE(a.found) << a.failure;
  for (const Plan* other : {&b, &c}) {
    ASSERT_EQ(other->path.size(), a.path.size());
    EXPECT_EQ(other->expansions, a.expansions);
    EXPECT_EQ(other->reversing, a.reversing);
    for (std::size_t k = 0; k < a.path.size(); ++k) {
      EXPECT_EQ(other->path[k].x, a.path[k].x);
      EXPECT_EQ(other->path[k].y, a.path[k].y);
      EXPECT_EQ(other->path[k].yaw, a.path[k].yaw);
    }
  }
}

TEST(HybridAStar, WarmReplanningAllocatesOnlyThePath) {
  Grid g = road();
  fill(g, 20, 7, 24, 13, Grid::kLethal);
  HybridAStar planner;
  const Pose2 start{5, 10, 0}, goal{45, 10, 0};
  const Plan cold = planner.plan(g, start, goal);
  g_allocations = 0;
  g_counting = true;
  const Plan warm = planner.plan(g, start, goal);
  g_counting = false;
  ASSERT_TRUE(warm.found);
  EXPECT_GT(warm.expansions, 100);
  EXPECT_EQ(warm.path.size(), cold.path.size());
  EXPECT_EQ(g_allocations, 2);  // the path and its reversing flags
}

TEST(HybridAStar, BuffersFollowTheGridBetweenCalls) {
  HybridAStar planner;
  Grid big = road();
  fill(big, 20, 7, 24, 13, Grid::kLethal);
  const Grid small(100, 60, 0.25);
  for (int round = 0; round < 2; ++round) {
    const Plan a = planner.plan(big, {5, 10, 0}, {45, 10, 0});
    expect_valid(a, big, {5, 10, 0}, {45, 10, 0}, planner.options());
    const Plan b = planner.plan(small, {3, 3, 0}, {20, 12, M_PI / 2});
    expect_valid(b, small, {3, 3, 0}, {20, 12, M_PI / 2}, planner.options());
  }
}

TEST(HybridAStar, ReversesWhenAllowed) {
  Grid g = road();
  HybridAStarOptions o;
  o.reverse = true;
  HybridAStar planner(o);
  const Pose2 start{30, 10, 0}, goal{22, 10, 0};  // straight behind
  const Plan plan = planner.plan(g, start, goal);
  expect_valid(plan, g, start, goal, planner.options());
  EXPECT_NEAR(plan.length_m, 8.0, 0.1);
  for (std::size_t k = 1; k < plan.path.size(); ++k) EXPECT_TRUE(plan.reversing[k]) << k;
  // Forward only, the same goal needs a loop.
  HybridAStar forward;
  const Plan loop = forward.plan(g, start, goal);
  expect_valid(loop, g, start, goal, forward.options());
  EXPECT_GT(loop.length_m, 20.0);
  for (bool r : loop.reversing) EXPECT_FALSE(r);
}

TEST(HybridAStar, ReachesTheGoalThroughASlalom) {
  Grid g = road();
  fill(g, 15, 0, 18, 12, Grid::kLethal);
  fill(g, 36, 8, 39, 20, Grid::kLethal);
  HybridAStar planner;
  const Pose2 start{5, 16, 0}, goal{52, 4, 0};
  const Plan plan = planner.plan(g, start, goal);
  expect_valid(plan, g, start, goal, planner.options());
}

TEST(HybridAStar, RejectsOptionsThatCannotRun) {
  const auto with = [](auto change) {
    HybridAStarOptions o;
    change(o);
    return o;
  };
  EXPECT_NO_THROW(HybridAStar{HybridAStarOptions{}});
  EXPECT_THROW(HybridAStar(with([](auto& o) { o.headings = 3; })), std::invalid_argument);
  EXPECT_THROW(HybridAStar(with([](auto& o) { o.turning_radius_m = 0; })), std::invalid_argument);
  EXPECT_THROW(HybridAStar(with([](auto& o) { o.turning_radius_m = std::nan(""); })), std::invalid_argument);
  EXPECT_THROW(HybridAStar(with([](auto& o) { o.step_m = -0.1; })), std::invalid_argument);
  EXPECT_THROW(HybridAStar(with([](auto& o) { o.reverse_penalty = 0.5; })), std::invalid_argument);
  EXPECT_THROW(HybridAStar(with([](auto& o) { o.turn_penalty = 0.9; })), std::invalid_argument);
  EXPECT_THROW(HybridAStar(with([](auto& o) { o.turn_change_penalty = -1; })), std::invalid_argument);
  EXPECT_THROW(HybridAStar(with([](auto& o) { o.cost_weight = -1; })), std::invalid_argument);
  EXPECT_THROW(HybridAStar(with([](auto& o) { o.analytic_every = 0; })), std::invalid_argument);
  EXPECT_THROW(HybridAStar(with([](auto& o) { o.max_expansions = 0; })), std::invalid_argument);
  EXPECT_THROW(HybridAStar(with([](auto& o) { o.goal_tolerance_m = -0.1; })), std::invalid_argument);
  EXPECT_THROW(HybridAStar(with([](auto& o) { o.footprint.circle_offsets_m.clear(); })), std::invalid_argument);
  HybridAStarOptions o;
  o.headings = 16;
  EXPECT_EQ(HybridAStar(o).options().headings, 16);
}

// Random fields of (bloated) obstacle blobs: whenever a plan is found it is a valid one, and a
// failure says why.
RC_GTEST_PROP(HybridAStarProperties, EveryFoundPathIsValid, ()) {
  Grid g = road();
  const int blobs = *rc::gen::inRange(0, 12);
  for (int b = 0; b < blobs; ++b) {
    const double cx = *rc::gen::inRange(100, 550) / 10.0, cy = *rc::gen::inRange(0, 200) / 10.0;
    const double radius = *rc::gen::inRange(5, 30) / 10.0;
    for (int j = 0; j < g.height(); ++j)
      for (int i = 0; i < g.width(); ++i)
        if (std::hypot((i + 0.5) * kRes - cx, (j + 0.5) * kRes - cy) <= radius) g.set(i, j, Grid::kLethal);
  }
  const bool band = *rc::gen::arbitrary<bool>();
  if (band)
    for (int j = 0; j < 50; ++j)
      for (int i = 0; i < g.width(); ++i)
        if (g.at(i, j) == 0) g.set(i, j, 100);
  HybridAStarOptions o;
  o.reverse = *rc::gen::arbitrary<bool>();
  o.max_expansions = 20000;
  HybridAStar planner(o);
  const Pose2 start{3, *rc::gen::inRange(20, 180) / 10.0, 0};
  const Pose2 goal{*rc::gen::inRange(400, 560) / 10.0, *rc::gen::inRange(20, 180) / 10.0,
                   *rc::gen::inRange(-314, 314) / 100.0};
  const Plan plan = planner.plan(g, start, goal);
  RC_CLASSIFY(plan.found);
  if (!plan.found) {
    RC_ASSERT(plan.path.empty());
    RC_ASSERT(!plan.failure.empty());
    if (o.footprint.fits(g, start) && o.footprint.fits(g, goal))
      RC_ASSERT(plan.failure == "the goal cannot be reached" || plan.failure == "no path within 20000 expansions");
    return;
  }
  RC_ASSERT(plan.path.size() == plan.reversing.size());
  RC_ASSERT(plan.path.front().x == start.x && plan.path.front().y == start.y);
  for (std::size_t k = 0; k < plan.path.size(); ++k) {
    RC_ASSERT(o.footprint.fits(g, plan.path[k]));
    if (k > 0)
      RC_ASSERT(std::hypot(plan.path[k].x - plan.path[k - 1].x, plan.path[k].y - plan.path[k - 1].y) <= kRes + 1e-9);
  }
  RC_ASSERT(std::hypot(plan.path.back().x - goal.x, plan.path.back().y - goal.y) <= o.goal_tolerance_m + 1e-9);
}

}  // namespace
