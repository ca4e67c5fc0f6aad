#include "cpm/reference/irsu/ground_removal.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <optional>

namespace cpm::reference::irsu {

namespace {

struct Plane {
  double a = 0, b = 0, c = 0;  // z = a x + b y + c
  double height_above(const sensors::Vec3& p) const { return p.z() - (a * p.x() + b * p.y() + c); }
};

/// Least-squares plane through the points `take` accepts; nullopt with fewer than 3 of them.
template <typename Take>
std::optional<Plane> fit(const std::vector<sensors::LidarPoint>& points, Take take) {
  // One pass over the scan; sums relative to the first taken return, so that a ground far from
  // the origin does not cost precision.
  int n = 0;
  Eigen::Vector3d ref = Eigen::Vector3d::Zero(), sum = Eigen::Vector3d::Zero();
  double sxx = 0, sxy = 0, syy = 0, sxz = 0, syz = 0;
  for (const auto& p : points) {
    if (!take(p.position_m)) continue;
    if (n++ == 0) ref = p.position_m;
    const Eigen::Vector3d d = p.position_m - ref;
    sum += d;
    sxx += d.x() * d.x(), sxy += d.x() * d.y(), syy += d.y() * d.y();
    sxz += d.x() * d.z(), syz += d.y() * d.z();
  }
  if (n < 3) return std::nullopt;
  const Eigen::Vector3d m = sum / n;
  // Centred second moments, and the normal equations of z - mz = a (x - mx) + b (y - my).
  Eigen::Matrix2d a;
  a << sxx / n - m.x() * m.x(), sxy / n - m.x() * m.y(), sxy / n - m.x() * m.y(), syy / n - m.y() * m.y();
  const Eigen::Vector2d r(sxz / n - m.x() * m.z(), syz / n - m.y() * m.z());
  Plane plane;
  // Collinear (or coincident) returns do not fix a tilt: take the level plane through their mean.
  const double det = a.determinant(), scale = a.trace();
  if (scale > 0 && det > 1e-9 * scale * scale) {
    const Eigen::Vector2d ab = a.ldlt().solve(r);
    plane.a = ab.x();
    plane.b = ab.y();
  }
  const Eigen::Vector3d mean = ref + m;
  plane.c = mean.z() - plane.a * mean.x() - plane.b * mean.y();
  return plane;
}

}  // namespace

std::vector<sensors::LidarPoint> remove_ground(const std::vector<sensors::LidarPoint>& points,
                                               const GroundModel& model) {
  Plane plane;  // z = 0 unless enough low returns fix it
  if (auto first = fit(points, [&](const sensors::Vec3& p) { return p.z() < model.fit_below_m; })) {
    plane = *first;
    // Refit to the returns the first plane calls ground: with a tilt, the far ground rises above
    // fit_below_m (absent from the first fit), and the low returns of road users (in it) are not.
    if (auto second =
            fit(points, [&](const sensors::Vec3& p) { return std::abs(plane.height_above(p)) <= model.threshold_m; }))
      plane = *second;
  }
  std::vector<sensors::LidarPoint> kept;
  kept.reserve(points.size() / 4);
  for (const auto& p : points)
    if (plane.height_above(p.position_m) > model.threshold_m) kept.push_back(p);
  return kept;
}

}  // namespace cpm::reference::irsu
