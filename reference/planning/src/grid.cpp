#include "cpm/reference/planning/grid.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace cpm::reference::planning {

Grid::Grid(int width, int height, double resolution_m, std::uint8_t fill)
    : width_(width), height_(height), resolution_(resolution_m) {
  if (width <= 0 || height <= 0)
    throw std::invalid_argument("grid: width and height must be > 0, not " + std::to_string(width) + " x " +
                                std::to_string(height));
  // Also rejects NaN and infinity: the cell of a point would be undefined.
  if (!(resolution_m > 0) || !std::isfinite(resolution_m))
    throw std::invalid_argument("grid: resolution must be a finite number > 0 m");
  cells_.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), fill);
}

std::uint8_t Grid::cost_at(double x, double y) const {
  // Compared as doubles before the cast: a far or non-finite point would overflow int.
  const double fi = std::floor(x / resolution_), fj = std::floor(y / resolution_);
  if (!(fi >= 0 && fj >= 0 && fi < width_ && fj < height_)) return kLethal;
  return cells_[index(static_cast<int>(fi), static_cast<int>(fj))];
}

bool Footprint::fits(const Grid& grid, const Pose2& pose) const {
  const double c = std::cos(pose.yaw), s = std::sin(pose.yaw);
  for (double d : circle_offsets_m)
    if (grid.cost_at(pose.x + d * c, pose.y + d * s) >= Grid::kLethal) return false;
  return true;
}

}  // namespace cpm::reference::planning
