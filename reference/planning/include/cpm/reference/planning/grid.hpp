// The planner's world: a cost grid in its own frame (metres from the grid's corner, x along
// the width, y along the height, yaw counter-clockwise from x). The cost map (reference/costmap)
// places it in the world and fills it; the planning core knows nothing else, so it is tested
// alone, as nav2's Smac planner is.
#pragma once
#include <cstdint>
#include <vector>

namespace cpm::reference::planning {

/// A pose in the grid frame; for the CAV, the midpoint of its rear axle.
struct Pose2 {
  double x = 0, y = 0, yaw = 0;  ///< m, m, rad
};

/// Cell (i, j) covers [i r, (i + 1) r) x [j r, (j + 1) r). Costs: 0 free, up to 252 ever more
/// costly (e.g. the opposite lane), kLethal (and 255, unknown): the CAV's footprint circles may
/// not have their centre there (the cost map has bloated every obstacle by the circles' radius).
class Grid {
 public:
  static constexpr std::uint8_t kLethal = 254;

  /// Throws std::invalid_argument unless width, height > 0 and resolution > 0.
  Grid(int width, int height, double resolution_m, std::uint8_t fill = 0);

  int width() const { return width_; }
  int height() const { return height_; }
  double resolution() const { return resolution_; }
  bool inside(int i, int j) const { return i >= 0 && j >= 0 && i < width_ && j < height_; }
  /// kLethal outside the grid: the planner never leaves it.
  std::uint8_t at(int i, int j) const { return inside(i, j) ? cells_[index(i, j)] : kLethal; }
  void set(int i, int j, std::uint8_t cost) {
    if (inside(i, j)) cells_[index(i, j)] = cost;
  }
  /// Every cell to `cost` (a cost map refilled at 10 Hz keeps its storage).
  void fill(std::uint8_t cost) { cells_.assign(cells_.size(), cost); }
  /// The cost of the cell holding the point (x, y) of the grid frame.
  std::uint8_t cost_at(double x, double y) const;
  const std::vector<std::uint8_t>& cells() const { return cells_; }

 private:
  std::size_t index(int i, int j) const { return static_cast<std::size_t>(j) * width_ + i; }
  int width_, height_;
  double resolution_;
  std::vector<std::uint8_t> cells_;
};

/// The CAV's footprint as circles along its axis, the grid's obstacles bloated by their radius.
struct Footprint {
  std::vector<double> circle_offsets_m{-0.25, 1.25, 2.75};  ///< from the rear axle, forward: a 4.5 m car
  double circle_radius_m = 1.17;  ///< covers a 1.5 m x 1.8 m third of it; the cost map bloats by it
  /// Whether every circle centre of a pose is on a non-lethal cell (cost < kLethal).
  bool fits(const Grid& grid, const Pose2& pose) const;
};

}  // namespace cpm::reference::planning
