#include "cpm/reference/irsu/fusion.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <unordered_map>

namespace cpm::reference::irsu {

namespace {

/// How far the centre lies behind the centroid of the returns, along the ray; `across_m` is the
/// returns' extent across the ray (FusionModel says why a car's depends on it).
double half_depth(scene::Kind kind, double across_m, const FusionModel& m) {
  switch (kind) {
    case scene::Kind::pedestrian: return m.pedestrian_depth_m;
    case scene::Kind::cyclist: return m.cyclist_depth_m;
    case scene::Kind::car: {
      const double side = std::clamp((across_m - m.car_width_m) / (m.car_length_m - m.car_width_m), 0.0, 1.0);
      return 0.5 * ((1 - side) * m.car_length_m + side * m.car_width_m);
    }
  }
  return 0;
}

/// The road user most returns belong to (ties: the smaller index), -1 when none.
int majority_road_user(const Cluster& c, const std::vector<sensors::LidarPoint>& points) {
  std::unordered_map<int, int> votes;
  for (int i : c.members)
    if (points[i].road_user >= 0) ++votes[points[i].road_user];
  int best = -1, best_votes = 0;
  for (const auto& [user, n] : votes)
    if (n > best_votes || (n == best_votes && user < best)) best = user, best_votes = n;
  return best;
}

Detection make_detection(const sensors::Box& box, const Cluster& c, int cluster_index,
                         const std::vector<sensors::LidarPoint>& points, int camera_index, const sensors::Vec3& lidar,
                         const FusionModel& model) {
  Detection d;
  d.kind = box.kind;
  d.score = box.score;
  d.camera = camera_index;
  d.cluster = cluster_index;
  d.points = static_cast<int>(c.members.size());
  d.road_user = majority_road_user(c, points);
  d.size_m = c.max - c.min;

  // The horizontal ray from the lidar through the centroid: radial and tangential directions.
  const Eigen::Vector2d centroid = c.centroid.head<2>();
  const Eigen::Vector2d ray = centroid - lidar.head<2>();
  const double range = ray.norm();
  const Eigen::Vector2d radial = range > 1e-9 ? Eigen::Vector2d(ray / range) : Eigen::Vector2d::UnitX();
  const Eigen::Vector2d tangential(-radial.y(), radial.x());
  // The lidar sees the near side: the centre lies half a depth further along the ray.
  double across_min = 0, across_max = 0;
  for (int i : c.members) {
    const double t = (points[i].position_m.head<2>() - centroid).dot(tangential);
    across_min = std::min(across_min, t);
    across_max = std::max(across_max, t);
  }
  const Eigen::Vector2d centre = centroid + half_depth(box.kind, across_max - across_min, model) * radial;
  d.position_m = sensors::Vec3(centre.x(), centre.y(), 0.5 * (c.min.z() + c.max.z()));

  // Uncertainty of the centroid: the members' spread over their number...
  const int n = d.points;
  Eigen::Matrix2d spread = Eigen::Matrix2d::Zero();
  if (n >= 2) {
    for (int i : c.members) {
      const Eigen::Vector2d e = points[i].position_m.head<2>() - centroid;
      spread += e * e.transpose();
    }
    spread /= (n - 1);
  }
  // ...plus the range-dependent error, in the ray's frame (the two sigmas are equal today; the
  // rotation keeps the model right if they ever differ). The floor keeps it positive definite.
  const double sigma = std::max(model.sigma0_m + model.sigma_per_m * range, 1e-3);
  Eigen::Matrix2d r;
  r.col(0) = radial;
  r.col(1) = tangential;
  const double depth_var = box.kind == scene::Kind::car ? model.car_depth_sigma_m * model.car_depth_sigma_m : 0.0;
  const Eigen::Matrix2d noise =
      r * Eigen::Vector2d(sigma * sigma + depth_var, sigma * sigma).asDiagonal() * r.transpose();
  const Eigen::Matrix2d cov = spread / std::max(n, 1) + noise;
  d.covariance_m2 = 0.5 * (cov + cov.transpose());
  return d;
}

/// Intersection over the smaller box's area: 1 when one box holds the other.
double overlap(const sensors::Box& a, const sensors::Box& b) {
  const double w = std::min(a.u_max, b.u_max) - std::max(a.u_min, b.u_min);
  const double h = std::min(a.v_max, b.v_max) - std::max(a.v_min, b.v_min);
  if (w <= 0 || h <= 0) return 0;
  const double area_a = (a.u_max - a.u_min) * (a.v_max - a.v_min), area_b = (b.u_max - b.u_min) * (b.v_max - b.v_min);
  const double smaller = std::min(area_a, area_b);
  return smaller > 0 ? w * h / smaller : 1;
}

}  // namespace

std::vector<Detection> fuse(const std::vector<sensors::Box>& boxes, const std::vector<Cluster>& clusters,
                            const std::vector<sensors::LidarPoint>& points,
                            const std::vector<std::optional<sensors::Pixel>>& pixels, int camera_index,
                            const sensors::Vec3& lidar_position_m, const FusionModel& model) {
  if (pixels.size() != points.size()) throw std::invalid_argument("fuse: one pixel per point expected");
  std::vector<Detection> detections;
  if (boxes.empty() || clusters.empty()) return detections;

  // Each cluster's in-view pixels, gathered once for all the boxes.
  std::vector<std::vector<sensors::Pixel>> seen(clusters.size());
  for (size_t c = 0; c < clusters.size(); ++c)
    for (int i : clusters[c].members)
      if (pixels[i]) seen[c].push_back(*pixels[i]);

  // Each box's cluster: the one with the most returns inside.
  std::vector<int> pick(boxes.size(), -1), inside_of(boxes.size(), 0);
  for (size_t b = 0; b < boxes.size(); ++b) {
    int best = -1, best_inside = 0;
    for (size_t c = 0; c < clusters.size(); ++c) {
      int inside = 0;
      for (const auto& px : seen[c]) inside += boxes[b].contains(px);
      if (inside > best_inside) best = static_cast<int>(c), best_inside = inside;
    }
    pick[b] = best;
    inside_of[b] = best_inside;
  }
  for (size_t c = 0; c < clusters.size(); ++c) {
    std::vector<int> takers;
    for (size_t b = 0; b < boxes.size(); ++b)
      if (pick[b] == static_cast<int>(c)) takers.push_back(static_cast<int>(b));
    if (takers.empty()) continue;
    // Boxes of different road users on one cluster (two pedestrians side by side closer than
    // the clustering radius): the cluster is split between them by where its returns fall in
    // the image. Boxes that overlap much are one road user boxed twice: the highest score wins.
    std::vector<int> apart;
    for (int b : takers) {
      bool distinct = true;
      for (int a : apart) distinct = distinct && overlap(boxes[a], boxes[b]) < model.max_split_overlap;
      if (distinct) {
        apart.push_back(b);
      } else {
        for (int& a : apart)
          if (overlap(boxes[a], boxes[b]) >= model.max_split_overlap && boxes[b].score > boxes[a].score) a = b;
      }
    }
    const auto& cl = clusters[c];
    if (apart.size() == 1) {
      const int b = apart[0];
      if (inside_of[b] >= model.min_inside * static_cast<double>(seen[c].size()))
        detections.push_back(
            make_detection(boxes[b], cl, static_cast<int>(c), points, camera_index, lidar_position_m, model));
      continue;
    }
    // Each return to the box it falls in, nearest box centre (in u) when in none or several.
    std::vector<std::vector<int>> parts(apart.size());
    for (int i : cl.members) {
      if (!pixels[i]) continue;
      int only = -1, count = 0;
      for (size_t k = 0; k < apart.size(); ++k)
        if (boxes[apart[k]].contains(*pixels[i])) only = static_cast<int>(k), ++count;
      if (count != 1) {
        double best = 1e300;
        for (size_t k = 0; k < apart.size(); ++k) {
          const double du = std::abs(pixels[i]->x() - 0.5 * (boxes[apart[k]].u_min + boxes[apart[k]].u_max));
          if (du < best) best = du, only = static_cast<int>(k);
        }
      }
      parts[only].push_back(i);
    }
    for (size_t k = 0; k < apart.size(); ++k) {
      if (static_cast<int>(parts[k].size()) < model.min_split_points) continue;
      detections.push_back(make_detection(boxes[apart[k]], make_cluster(std::move(parts[k]), points),
                                          static_cast<int>(c), points, camera_index, lidar_position_m, model));
    }
  }
  // Ordered by cluster (a split cluster's parts in the order of their boxes).
  std::stable_sort(detections.begin(), detections.end(),
                   [](const Detection& a, const Detection& b) { return a.cluster < b.cluster; });
  return detections;
}

}  // namespace cpm::reference::irsu
