// The static scene as the lidar sees it, learnt once at set-up as a roadside unit does: per beam
// and azimuth step, the range of the return from the empty scene (ground and buildings). A return
// at that range is the background, not a road user: the detector drops it before clustering, so a
// wall a metre from the IRSU costs no clustering of thousands of points.
#pragma once
#include <vector>

#include "cpm/reference/sensors.hpp"

namespace cpm::reference::irsu {

class Background {
 public:
  /// No background: nothing is static.
  Background() = default;
  /// From a scan of the empty scene by a lidar of `config`.
  Background(const std::vector<sensors::LidarPoint>& empty_scan, const sensors::LidarConfig& config);
  /// Whether the return is within `margin_m` of (or beyond) its ray's background range.
  bool is_static(const sensors::LidarPoint& p, double margin_m = 0.3) const;
  bool empty() const { return range_.empty(); }

 private:
  int beams_ = 0, steps_ = 0;
  double step_deg_ = 0;
  std::vector<float> range_;  ///< beams x steps; +inf where the ray hits nothing
};

}  // namespace cpm::reference::irsu
