// Stage 2 of the IRSU detector: Euclidean clustering of the non-ground returns, with radius
// searches in a KD-tree (nanoflann).
#pragma once
#include <vector>

#include "cpm/reference/sensors.hpp"

namespace cpm::reference::irsu {

struct ClusterModel {
  double radius_m = 0.6;  ///< two returns closer than this (in x, y, z) are in one cluster
  int min_points = 3;     ///< smaller clusters are dropped
  int max_points = 20000;
};

struct Cluster {
  std::vector<int> members;  ///< indices into the clustered points, ascending
  sensors::Vec3 centroid = sensors::Vec3::Zero();
  sensors::Vec3 min = sensors::Vec3::Zero(), max = sensors::Vec3::Zero();  ///< axis-aligned bounds
};

/// A cluster of `members` (indices into `points`; sorted here), with its centroid and bounds.
/// `members` must not be empty.
Cluster make_cluster(std::vector<int> members, const std::vector<sensors::LidarPoint>& points);

/// The clusters of `points`, each of min_points .. max_points members, ordered by their smallest
/// member index (so the result does not depend on the KD-tree's internals).
std::vector<Cluster> cluster(const std::vector<sensors::LidarPoint>& points, const ClusterModel& model = {});

}  // namespace cpm::reference::irsu
