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
  // Centred sums, so that a ground far from the origin does not cost precision.
  int n = 0;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : points)
    if (take(p.position_m)) {
      mean += p.position_m;
      ++n;
    }
  if (n < 3) return std::nullopt;
  mean /= n;
  Eigen::Matrix2d a = Eigen::Matrix2d::Zero();
  Eigen::Vector2d r = Eigen::Vector2d::Zero();
  for (const auto& p : points)
    if (take(p.position_m)) {
      const Eigen::Vector3d d = p.position_m - mean;
      a(0, 0) += d.x() * d.x();
      a(0, 1) += d.x() * d.y();
      a(1, 1) += d.y() * d.y();
      r += Eigen::Vector2d(d.x(), d.y()) * d.z();
    }
  a(1, 0) = a(0, 1);
  Plane plane;
  // Collinear (or coincident) returns do not fix a tilt: take the level plane through their mean.
  const double det = a.determinant(), scale = a.trace();
  if (scale > 0 && det > 1e-9 * scale * scale) {
    const Eigen::Vector2d ab = a.ldlt().solve(r);
    plane.a = ab.x();
    plane.b = ab.y();
  }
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
  for (const auto& p : points)
    if (plane.height_above(p.position_m) > model.threshold_m) kept.push_back(p);
  return kept;
}

}  // namespace cpm::reference::irsu
