// The IRSU detector of the paper's Fig. 3, composed of its stages: ground removal, clustering,
// projection into each camera, fusion of boxes with clusters. A cluster seen by both cameras (their
// views overlap by about 9 deg) gives one detection, the higher-scored.
#pragma once
#include <vector>

#include "cpm/reference/irsu/background.hpp"
#include "cpm/reference/irsu/clustering.hpp"
#include "cpm/reference/irsu/fusion.hpp"
#include "cpm/reference/irsu/ground_removal.hpp"
#include "cpm/reference/sensors.hpp"

namespace cpm::reference::irsu {

struct DetectorModel {
  GroundModel ground;
  ClusterModel clustering;
  FusionModel fusion;
};

/// What the detector made of one scan and its images, kept for the figures.
struct DetectorOutput {
  std::vector<sensors::LidarPoint> objects;  ///< the non-ground returns
  std::vector<Cluster> clusters;             ///< of `objects`
  std::vector<Detection> detections;
};

/// `boxes[i]` are the boxes of `rig.cameras[i]`.
/// `background`: returns of the static scene are dropped with the ground (background.hpp).
DetectorOutput detect(const std::vector<sensors::LidarPoint>& scan, const std::vector<std::vector<sensors::Box>>& boxes,
                      const sensors::Rig& rig, const DetectorModel& model = {}, const Background& background = {});

}  // namespace cpm::reference::irsu
