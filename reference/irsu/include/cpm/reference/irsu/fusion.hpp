// Stage 4 of the IRSU detector: camera boxes fused with lidar clusters into detections with class,
// 3-D position, covariance and dimensions.
#pragma once
#include <Eigen/Dense>
#include <optional>
#include <vector>

#include "cpm/reference/irsu/clustering.hpp"
#include "cpm/reference/sensors.hpp"

namespace cpm::reference::irsu {

struct Detection {
  scene::Kind kind = scene::Kind::pedestrian;
  double score = 0;
  /// The road user's centre on the ground plane, IRSU frame (z: the cluster's middle height).
  sensors::Vec3 position_m = sensors::Vec3::Zero();
  Eigen::Matrix2d covariance_m2 = Eigen::Matrix2d::Identity();  ///< of (x, y)
  sensors::Vec3 size_m = sensors::Vec3::Zero();                 ///< length, width, height seen
  int points = 0;                                               ///< lidar returns in the cluster
  int camera = -1;                                              ///< index of the camera whose box it is
  int cluster = -1;                                             ///< index of its cluster
  /// The road user most of the cluster's returns belong to (-1: none). Truth: metrics only.
  int road_user = -1;
};

struct FusionModel {
  /// A box takes the cluster with the most of its projected returns inside the box, if at least
  /// this fraction of the cluster's in-view returns fall inside (else no detection).
  double min_inside = 0.5;
  /// The lidar sees the near side of a road user: the centre is half its depth behind the
  /// cluster's centroid along the ray. A pedestrian's and a cyclist's is taken as fixed.
  double pedestrian_depth_m = 0.25, cyclist_depth_m = 0.4;
  /// A car's depth along the ray depends on which face the lidar sees, which the returns' extent
  /// across the ray tells: about the width for a car seen head-on (its depth is then the
  /// length), about the length seen from the side. The half-depth goes linearly from length / 2
  /// to width / 2 between the two extents; its error (`car_depth_sigma_m`) is added radially.
  double car_length_m = 4.5, car_width_m = 1.8, car_depth_sigma_m = 0.3;
  /// Range-dependent noise: sigma = sigma0 + sigma_per_m * range, radially and tangentially,
  /// added to the cluster's spread divided by the number of returns.
  double sigma0_m = 0.03, sigma_per_m = 0.004;
  /// Boxes that overlap less than this (intersection over the smaller box) are different road
  /// users: a cluster both take is split between them (two pedestrians side by side closer than
  /// the clustering radius). Each part needs min_split_points returns.
  double max_split_overlap = 0.5;
  int min_split_points = 5;
};

/// The detections of one camera image, ordered by cluster: each box with the cluster it matches;
/// a cluster matched by boxes that overlap (one road user boxed twice) goes to the higher score,
/// one matched by separate boxes is split between them. `pixels` are project(points, camera).
std::vector<Detection> fuse(const std::vector<sensors::Box>& boxes, const std::vector<Cluster>& clusters,
                            const std::vector<sensors::LidarPoint>& points,
                            const std::vector<std::optional<sensors::Pixel>>& pixels, int camera_index,
                            const sensors::Vec3& lidar_position_m, const FusionModel& model = {});

}  // namespace cpm::reference::irsu
