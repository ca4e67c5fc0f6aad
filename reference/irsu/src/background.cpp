#include "cpm/reference/irsu/background.hpp"

#include <cmath>
#include <limits>

namespace cpm::reference::irsu {

namespace {

int step_of(double azimuth_deg, double step_deg, int steps) {
  const int k = static_cast<int>(std::lround(azimuth_deg / step_deg)) % steps;
  return k < 0 ? k + steps : k;
}

}  // namespace

Background::Background(const std::vector<sensors::LidarPoint>& empty_scan, const sensors::LidarConfig& config)
    : beams_(config.beams),
      steps_(std::max(1, static_cast<int>(std::lround(360.0 / config.azimuth_step_deg)))),
      step_deg_(config.azimuth_step_deg),
      range_(static_cast<std::size_t>(beams_) * steps_, std::numeric_limits<float>::infinity()) {
  for (const auto& p : empty_scan) {
    if (p.beam < 0 || p.beam >= beams_) continue;
    auto& r = range_[static_cast<std::size_t>(p.beam) * steps_ + step_of(p.azimuth_deg, step_deg_, steps_)];
    r = std::min(r, static_cast<float>(p.range_m));
  }
}

bool Background::is_static(const sensors::LidarPoint& p, double margin_m) const {
  if (range_.empty() || p.beam < 0 || p.beam >= beams_) return false;
  const float r = range_[static_cast<std::size_t>(p.beam) * steps_ + step_of(p.azimuth_deg, step_deg_, steps_)];
  return p.range_m >= r - margin_m;
}

}  // namespace cpm::reference::irsu
