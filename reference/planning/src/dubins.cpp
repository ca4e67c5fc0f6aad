#include "dubins.hpp"

#include <cmath>

#include "footprint_cost.hpp"

namespace cpm::reference::planning::detail {
namespace {

constexpr double kTwoPi = 2 * M_PI;

/// The turn in [0, 2 pi); a turn within rounding of a full circle is none, so that a pose in line
/// with the goal does not come out as a loop.
double turn(double a) {
  a = std::fmod(a, kTwoPi);
  if (a < 0) a += kTwoPi;
  return a > kTwoPi - 1e-9 ? 0 : a;
}

struct Circle {
  double x, y;
};
// The centres of the left and right turning circles of a pose.
Circle left_of(const Pose2& p, double r) { return {p.x - r * std::sin(p.yaw), p.y + r * std::cos(p.yaw)}; }
Circle right_of(const Pose2& p, double r) { return {p.x + r * std::sin(p.yaw), p.y - r * std::cos(p.yaw)}; }

// The heading of a car on a circle at the point of angle `at` round its centre.
double heading_on_left(double at) { return at + M_PI / 2; }
double heading_on_right(double at) { return at - M_PI / 2; }

void keep_shorter(Curve& best, double k0, double l0, double k1, double l1, double k2, double l2) {
  const double length = l0 + l1 + l2;
  if (best.count != 0 && length >= best.length) return;
  best.segments[0] = {k0, l0};
  best.segments[1] = {k1, l1};
  best.segments[2] = {k2, l2};
  best.count = 3;
  best.length = length;
}

}  // namespace

Curve dubins(const Pose2& a, const Pose2& b, double r) {
  const double k = 1 / r;
  Curve best;
  const Circle la = left_of(a, r), ra = right_of(a, r), lb = left_of(b, r), rb = right_of(b, r);
  // Two circles of the same direction: the outer tangent, parallel to the line of the centres.
  // Circles that coincide: one arc; the line's direction is then the start's heading.
  {
    const double dx = lb.x - la.x, dy = lb.y - la.y, d = std::hypot(dx, dy);
    const double phi = d < 1e-9 ? a.yaw : std::atan2(dy, dx);
    keep_shorter(best, k, r * turn(phi - a.yaw), 0, d, k, r * turn(b.yaw - phi));
  }
  {
    const double dx = rb.x - ra.x, dy = rb.y - ra.y, d = std::hypot(dx, dy);
    const double phi = d < 1e-9 ? a.yaw : std::atan2(dy, dx);
    keep_shorter(best, -k, r * turn(a.yaw - phi), 0, d, -k, r * turn(phi - b.yaw));
  }
  // Opposite directions: the inner tangent of length L crosses the line of the centres; the centres
  // are L along it and 2r across it, to its right (left then right) or left (right then left).
  {
    const double dx = rb.x - la.x, dy = rb.y - la.y, d2 = dx * dx + dy * dy;
    if (d2 >= 4 * r * r) {
      const double l = std::sqrt(d2 - 4 * r * r), phi = std::atan2(dy, dx) + std::atan2(2 * r, l);
      keep_shorter(best, k, r * turn(phi - a.yaw), 0, l, -k, r * turn(phi - b.yaw));
    }
  }
  {
    const double dx = lb.x - ra.x, dy = lb.y - ra.y, d2 = dx * dx + dy * dy;
    if (d2 >= 4 * r * r) {
      const double l = std::sqrt(d2 - 4 * r * r), phi = std::atan2(dy, dx) - std::atan2(2 * r, l);
      keep_shorter(best, -k, r * turn(a.yaw - phi), 0, l, k, r * turn(b.yaw - phi));
    }
  }
  // Three arcs: a middle circle of the other direction touching both, 2r from each centre, on
  // either side of the line of the centres. The arcs meet where the circles touch.
  for (int left = 0; left < 2; ++left) {
    const Circle c0 = left ? la : ra, c1 = left ? lb : rb;
    const double dx = c1.x - c0.x, dy = c1.y - c0.y, d = std::hypot(dx, dy);
    if (d > 4 * r || d < 1e-12) continue;
    const double base = std::atan2(dy, dx), spread = std::acos(d / (4 * r));
    for (double side : {-1.0, 1.0}) {
      const double at = base + side * spread;
      const Circle m{c0.x + 2 * r * std::cos(at), c0.y + 2 * r * std::sin(at)};
      // Where the first circle meets the middle one, and the middle one the last.
      const double at0 = at, at1 = std::atan2(c1.y - m.y, c1.x - m.x);
      if (left) {
        const double h1 = heading_on_left(at0), h2 = heading_on_right(at1);
        keep_shorter(best, k, r * turn(h1 - a.yaw), -k, r * turn(h1 - h2), k, r * turn(b.yaw - h2));
      } else {
        const double h1 = heading_on_right(at0), h2 = heading_on_left(at1);
        keep_shorter(best, -k, r * turn(a.yaw - h1), k, r * turn(h2 - h1), -k, r * turn(h2 - b.yaw));
      }
    }
  }
  return best;
}

Pose2 advance(const Pose2& p, double curvature, double s) {
  if (curvature == 0) return {p.x + s * std::cos(p.yaw), p.y + s * std::sin(p.yaw), p.yaw};
  const double yaw = p.yaw + curvature * s;
  return {p.x + (std::sin(yaw) - std::sin(p.yaw)) / curvature, p.y - (std::cos(yaw) - std::cos(p.yaw)) / curvature,
          wrap_angle(yaw)};
}

}  // namespace cpm::reference::planning::detail
