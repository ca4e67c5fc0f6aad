// The shortest Dubins curve (forward only, at a minimum turning radius) between two poses.
// Not OMPL's DubinsStateSpace: Debian's OMPL 1.5.2 is built with its assertions on, and its RSL
// word asserts on poses nearly in line with the goal (about one query in 60 000 there, which is
// where a road planner spends its time), aborting the process. Here the six words are built from
// the turning circles' geometry; Reeds-Shepp stays OMPL's.
#pragma once
#include "cpm/reference/planning/grid.hpp"

namespace cpm::reference::planning::detail {

struct CurveSegment {
  double curvature = 0;  ///< 1/m, > 0 left, 0 straight
  double length = 0;     ///< m, < 0 driven backwards
};

struct Curve {
  CurveSegment segments[5];
  int count = 0;
  double length = 0;  ///< m, the sum of the segments' |length|
};

/// The shortest of the six Dubins words (LSL, RSR, LSR, RSL, LRL, RLR) from `a` to `b`.
Curve dubins(const Pose2& a, const Pose2& b, double radius);

/// The pose after a signed arc length on a circle of this curvature (0: a straight line).
Pose2 advance(const Pose2& p, double curvature, double s);

}  // namespace cpm::reference::planning::detail
