// Synthetic lidar returns and camera boxes for the detector's tests (no ray-caster involved).
#pragma once
#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "cpm/reference/sensors.hpp"

namespace cpm::reference::irsu::test {

inline sensors::LidarPoint point(const sensors::Vec3& p, int road_user = -1,
                                 sensors::Surface surface = sensors::Surface::road_user) {
  sensors::LidarPoint r;
  r.position_m = p;
  r.range_m = (p - sensors::Vec3(0, 0, 2)).norm();
  r.surface = surface;
  r.road_user = road_user;
  return r;
}

/// A regular grid of ground returns on z = a x + b y + c.
inline std::vector<sensors::LidarPoint> ground(double x0, double x1, double y0, double y1, double step, double a = 0,
                                               double b = 0, double c = 0) {
  std::vector<sensors::LidarPoint> out;
  for (double x = x0; x <= x1 + 1e-9; x += step)
    for (double y = y0; y <= y1 + 1e-9; y += step)
      out.push_back(point({x, y, a * x + b * y + c}, -1, sensors::Surface::ground));
  return out;
}

/// A cube of returns, `n` per side, `spacing` apart, centred on `c`.
inline std::vector<sensors::LidarPoint> blob(const sensors::Vec3& c, int n = 4, double spacing = 0.1,
                                             int road_user = -1) {
  std::vector<sensors::LidarPoint> out;
  const double h = 0.5 * (n - 1) * spacing;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k)
        out.push_back(point(c + sensors::Vec3(i * spacing - h, j * spacing - h, k * spacing - h), road_user));
  return out;
}

/// The near side of an upright road user centred (on the ground) at `centre`, as a lidar at the
/// origin sees it: a vertical patch `width` wide across the ray, `depth`/2 in front of the centre.
inline std::vector<sensors::LidarPoint> near_side(const Eigen::Vector2d& centre, double width, double depth, double z0,
                                                  double z1, int road_user = -1, double step = 0.1) {
  const Eigen::Vector2d radial = centre.normalized(), tangential(-radial.y(), radial.x());
  const Eigen::Vector2d face = centre - 0.5 * depth * radial;
  std::vector<sensors::LidarPoint> out;
  for (double t = -0.5 * width; t <= 0.5 * width + 1e-9; t += step)
    for (double z = z0; z <= z1 + 1e-9; z += step) {
      const Eigen::Vector2d xy = face + t * tangential;
      out.push_back(point({xy.x(), xy.y(), z}, road_user));
    }
  return out;
}

/// The box around the pixels of `points` in `camera`, `margin` px wider on each side.
inline std::optional<sensors::Box> box_around(const std::vector<sensors::LidarPoint>& points,
                                              const sensors::CameraConfig& camera, scene::Kind kind, double score,
                                              double margin = 5) {
  std::optional<sensors::Box> box;
  for (const auto& p : points) {
    const auto px = camera.project(p.position_m);
    if (!px) continue;
    if (!box) {
      box = sensors::Box{px->x(), px->y(), px->x(), px->y(), kind, score, -1};
      continue;
    }
    box->u_min = std::min(box->u_min, px->x());
    box->v_min = std::min(box->v_min, px->y());
    box->u_max = std::max(box->u_max, px->x());
    box->v_max = std::max(box->v_max, px->y());
  }
  if (box) {
    box->u_min -= margin;
    box->v_min -= margin;
    box->u_max += margin;
    box->v_max += margin;
  }
  return box;
}

inline void append(std::vector<sensors::LidarPoint>& to, const std::vector<sensors::LidarPoint>& from) {
  to.insert(to.end(), from.begin(), from.end());
}

}  // namespace cpm::reference::irsu::test
