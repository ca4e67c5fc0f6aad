// The in-house Dubins curves (src/dubins.hpp): they reach the goal, are no shorter than the
// straight line nor than a Reeds-Shepp curve could be, and match the closed forms of simple cases.
#include "dubins.hpp"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>

namespace {

using cpm::reference::planning::Pose2;
using cpm::reference::planning::detail::advance;
using cpm::reference::planning::detail::Curve;
using cpm::reference::planning::detail::dubins;

Pose2 walk(const Pose2& a, const Curve& c) {
  Pose2 p = a;
  for (int q = 0; q < c.count; ++q) p = advance(p, c.segments[q].curvature, c.segments[q].length);
  return p;
}

void expect_reaches(const Pose2& a, const Pose2& b, const Curve& c) {
  const Pose2 end = walk(a, c);
  EXPECT_NEAR(end.x, b.x, 1e-9);
  EXPECT_NEAR(end.y, b.y, 1e-9);
  EXPECT_NEAR(std::remainder(end.yaw - b.yaw, 2 * M_PI), 0, 1e-9);
  double sum = 0;
  for (int q = 0; q < c.count; ++q) {
    EXPECT_GE(c.segments[q].length, 0);  // forward only
    sum += c.segments[q].length;
  }
  EXPECT_NEAR(sum, c.length, 1e-9);
}

TEST(Dubins, ClosedFormCases) {
  const double r = 5;
  // Straight ahead, and nearly so: the pose of OMPL 1.5.2's abort (its RSL assertion).
  const Pose2 a{0, 0, 0}, ahead{40, 0, 0};
  EXPECT_NEAR(dubins(a, ahead, r).length, 40, 1e-9);
  expect_reaches(a, ahead, dubins(a, ahead, r));
  const Pose2 near{23.2580468, 8.3725, -0.00336}, goal{55, 8.25, 0};
  const Curve c = dubins(near, goal, r);
  expect_reaches(near, goal, c);
  EXPECT_LT(c.length, std::hypot(goal.x - near.x, goal.y - near.y) + 0.01);
  // A U-turn onto the parallel lane 2r to the left: half a circle.
  const Pose2 back{0, 2 * r, M_PI};
  EXPECT_NEAR(dubins(a, back, r).length, M_PI * r, 1e-9);
  expect_reaches(a, back, dubins(a, back, r));
  // A quarter circle to the right.
  const Pose2 quarter{r, -r, -M_PI / 2};
  EXPECT_NEAR(dubins(a, quarter, r).length, M_PI * r / 2, 1e-9);
  // The same pose: nothing to drive.
  EXPECT_NEAR(dubins(a, a, r).length, 0, 1e-9);
  // Straight behind: out of the lane, round and back (a loop of at least 2 pi r).
  const Pose2 behind{-8, 0, 0};
  const Curve loop = dubins(a, behind, r);
  expect_reaches(a, behind, loop);
  EXPECT_GT(loop.length, 2 * M_PI * r);
  // Close and turned: a three-arc word (the circles are nearer than 4r).
  const Pose2 turned{1, 1, M_PI};
  const Curve ccc = dubins(a, turned, r);
  expect_reaches(a, turned, ccc);
  EXPECT_NE(ccc.segments[1].curvature, 0);
}

RC_GTEST_PROP(DubinsProperties, ReachesTheGoalAndIsNoShorterThanTheLine, ()) {
  const auto coordinate = [] { return *rc::gen::inRange(-30000, 30000) / 1000.0; };
  const Pose2 a{coordinate(), coordinate(), *rc::gen::inRange(-3141, 3141) / 1000.0};
  // Half the goals nearly in line with the start, where OMPL 1.5.2 asserts.
  const bool in_line = *rc::gen::arbitrary<bool>();
  const double along = *rc::gen::inRange(0, 60000) / 1000.0, off = *rc::gen::inRange(-300, 300) / 1000.0;
  const Pose2 b = in_line ? Pose2{a.x + along * std::cos(a.yaw) - off * std::sin(a.yaw),
                                  a.y + along * std::sin(a.yaw) + off * std::cos(a.yaw),
                                  a.yaw + *rc::gen::inRange(-10, 10) / 1000.0}
                          : Pose2{coordinate(), coordinate(), *rc::gen::inRange(-3141, 3141) / 1000.0};
  const double r = *rc::gen::inRange(1000, 10000) / 1000.0;
  const Curve c = dubins(a, b, r);
  RC_ASSERT(c.count == 3);
  const Pose2 end = walk(a, c);
  RC_ASSERT(std::hypot(end.x - b.x, end.y - b.y) < 1e-7);
  RC_ASSERT(std::abs(std::remainder(end.yaw - b.yaw, 2 * M_PI)) < 1e-7);
  RC_ASSERT(c.length >= std::hypot(b.x - a.x, b.y - a.y) - 1e-9);
  // No arc turns a full circle; an LSL or RSR curve (two arcs, a line at most 2r longer than the
  // distance) bounds the shortest.
  for (int q = 0; q < 3; ++q) RC_ASSERT(c.segments[q].length <= 2 * M_PI * r + 1e-9 || c.segments[q].curvature == 0);
  RC_ASSERT(c.length <= std::hypot(b.x - a.x, b.y - a.y) + (4 * M_PI + 2) * r + 1e-9);
}

}  // namespace
