#include "cpm/reference/irsu/detector.hpp"

#include <stdexcept>

#include "cpm/reference/irsu/projection.hpp"

namespace cpm::reference::irsu {

DetectorOutput detect(const std::vector<sensors::LidarPoint>& scan, const std::vector<std::vector<sensors::Box>>& boxes,
                      const sensors::Rig& rig, const DetectorModel& model, const Background& background) {
  if (boxes.size() > rig.cameras.size()) throw std::invalid_argument("detect: more box lists than cameras");
  DetectorOutput out;
  out.objects = remove_ground(scan, model.ground);
  if (!background.empty())
    std::erase_if(out.objects, [&](const sensors::LidarPoint& p) { return background.is_static(p); });
  out.clusters = cluster(out.objects, model.clustering);

  // Per cluster, the best detection over the cameras: the views overlap, and a road user in the
  // overlap is boxed in both images.
  std::vector<std::optional<Detection>> best(out.clusters.size());
  for (size_t cam = 0; cam < boxes.size(); ++cam) {
    if (boxes[cam].empty()) continue;  // no need to project
    const auto pixels = project(out.objects, rig.cameras[cam]);
    for (auto& d : fuse(boxes[cam], out.clusters, out.objects, pixels, static_cast<int>(cam),
                        rig.lidar.mount.position_m, model.fusion)) {
      auto& b = best[d.cluster];
      if (!b || d.score > b->score) b = std::move(d);
    }
  }
  for (auto& d : best)
    if (d) out.detections.push_back(std::move(*d));  // ordered by cluster
  return out;
}

}  // namespace cpm::reference::irsu
