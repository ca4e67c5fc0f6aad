// Hybrid A* (Dolgov et al. 2008; the shape of nav2's Smac hybrid planner): a search over
// (cell, heading bin) with motion primitives of a kinematic bicycle at its minimum turning
// radius, an analytic expansion by a Dubins (forward only) or Reeds-Shepp curve (OMPL's) that
// ends the search when the curve is collision free, and the larger of two heuristics: the curve's
// length without obstacles and a 2-D Dijkstra distance from the goal over the grid's free cells.
// Then a smoother. Free of any simulation: a grid in, a path out.
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "cpm/reference/planning/grid.hpp"

namespace cpm::reference::planning {

struct HybridAStarOptions {
  int headings = 72;              ///< heading bins (5 degrees)
  double turning_radius_m = 5.0;  ///< the CAV's minimum, at its rear axle
  /// Arc length of one primitive, at least (0: just over a cell's diagonal, so that a primitive
  /// leaves its cell). Rounded up so that an arc turns a whole number of heading bins: a shorter
  /// turn could end in the straight primitive's state and lose to it (5 m, 72 bins: 0.436 m).
  double step_m = 0;
  bool reverse = false;               ///< false: forward only, Dubins curves; true: Reeds-Shepp, reversing costs more
  double reverse_penalty = 2.0;       ///< length factor of a reversed primitive
  double turn_penalty = 1.05;         ///< length factor of a curved primitive
  double turn_change_penalty = 0.05;  ///< added per metre when the curvature changes
  /// Metres added per metre travelled over a cell of cost c: cost_weight * c / 252; c is the
  /// costliest cell under the footprint's circle centres.
  double cost_weight = 2.0;
  /// An analytic expansion every this many expansions (and at every one within 10 m of the goal).
  /// A curve is taken when every sample fits and none is costlier than the curve's two ends.
  int analytic_every = 10;
  int max_expansions = 100000;
  /// How far the path's end may be from the goal (its heading: within one bin); analytic curves end on it.
  double goal_tolerance_m = 0.5;
  Footprint footprint;
};

struct Plan {
  bool found = false;
  std::vector<Pose2> path;      ///< start .. goal, about one cell apart; empty when not found
  std::vector<bool> reversing;  ///< per pose: driven backwards to reach it
  int expansions = 0;
  double length_m = 0;
  /// When not found: "start is outside the grid", "goal is outside the grid", "start is in collision",
  /// "goal is in collision", "no path within 100000 expansions", "the goal cannot be reached".
  std::string failure;
};

class HybridAStar {
 public:
  /// Throws std::invalid_argument for options that cannot run (headings < 4, radius <= 0, ...).
  explicit HybridAStar(HybridAStarOptions options = {});
  ~HybridAStar();
  HybridAStar(HybridAStar&&) noexcept;
  HybridAStar& operator=(HybridAStar&&) noexcept;

  /// A path from `start` to `goal` in the grid's frame. Buffers are kept between calls of the same
  /// grid size: replanning at 10 Hz allocates nothing once warm.
  Plan plan(const Grid& grid, const Pose2& start, const Pose2& goal);
  const HybridAStarOptions& options() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

struct SmoothingOptions {
  double smoothness_weight = 0.3;
  double data_weight = 0.2;  ///< pull toward the original path
  double cost_weight = 0.1;  ///< push away from costly cells
  int iterations = 200;
};

/// The path smoothed (gradient descent on smoothness, closeness to the original and cell cost),
/// headings recomputed from the points (turned round where the path is driven backwards); ends
/// and cusps unchanged. A point whose move would put the footprint on a lethal cell keeps its
/// place, so a collision free path stays collision free. Stops early once the points settle.
/// Throws std::invalid_argument for negative or non-finite weights or iterations < 0.
std::vector<Pose2> smooth(const std::vector<Pose2>& path, const Grid& grid, const Footprint& footprint,
                          const SmoothingOptions& options = {});

}  // namespace cpm::reference::planning
