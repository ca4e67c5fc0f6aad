// The reference CAV's local cost map: a grid that moves with the CAV (60 m x 20 m at 0.2 m by
// default, from 10 m behind it), turned with its heading, holding what the planner must not touch
// or should avoid: off-road and the bounds that may not be crossed (solid lines, curbs, road
// borders) from the Lanelet2 map, lanes off the CAV's route at a cost (a dashed line may be crossed
// to pass), and the road users' current and predicted positions as their 95 % ellipses. Every
// lethal cell is bloated by the radius of the footprint's circles (planning::Footprint), so the
// planner checks circle centres only.
#pragma once
#include <Eigen/Dense>
#include <cstdint>
#include <vector>

#include "cpm/reference/map.hpp"
#include "cpm/reference/planning/grid.hpp"

namespace cpm::reference::costmap {

using planning::Pose2;

struct CostmapOptions {
  double length_m = 60, width_m = 20, resolution_m = 0.2;
  double behind_m = 10;  ///< of the window behind the CAV's reference point
  /// Bloating of every lethal cell: the footprint circles' radius.
  double inflation_radius_m = 1.17;
  /// Lanes of the map off the CAV's route (the opposite lane): passable, at this cost.
  std::uint8_t off_route_cost = 120;
  /// In the route's lanes, a cost rising toward the bounds: free within 30 % of the half width of
  /// the centreline, `lane_edge_cost / 2` to 60 %, `lane_edge_cost` beyond. It draws a CAV that
  /// passed something back onto the centreline instead of leaving it wherever the lane is free.
  std::uint8_t lane_edge_cost = 50;
  /// Road users: their ellipse at this probability (2-D chi-square), then `clearance_m` more
  /// (lethal), then a cost falling from `near_cost` to 0 over `soft_m`.
  double confidence = 0.95;
  double clearance_m = 0.9;
  double soft_m = 1.5;
  std::uint8_t near_cost = 200;
};

/// A road user's position (current or predicted) in the world frame.
struct Obstacle {
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  Eigen::Matrix2d cov = Eigen::Matrix2d::Identity() * 1e-4;
};

/// Whether a bound may be crossed at all by a vehicle (dashed in either direction). Solid,
/// double solid, curbs and road borders may not; a virtual line is no line.
bool blocks(map::LineKind k);

class LocalCostmap {
 public:
  /// Keeps a copy of the map. `route`: the lanelets (OSM relation ids) the CAV drives along; every other driving lanelet
  /// costs `off_route_cost`, crosswalk lanelets cost what the road under them does. Throws
  /// std::invalid_argument for a window or resolution that is not > 0.
  LocalCostmap(const map::Map& map, std::vector<std::int64_t> route, CostmapOptions options = {});

  /// Moves the window onto the CAV's pose (world frame, rear axle) and fills it from the map and
  /// the obstacles.
  void update(const Pose2& cav_world, const std::vector<Obstacle>& obstacles);

  const planning::Grid& grid() const { return grid_; }
  /// The grid frame's origin (its corner) in the world.
  const Pose2& origin() const { return origin_; }
  Pose2 to_grid(const Pose2& world) const;
  Pose2 to_world(const Pose2& grid) const;
  Eigen::Vector2d to_grid(const Eigen::Vector2d& world) const;
  Eigen::Vector2d to_world(const Eigen::Vector2d& grid) const;
  const CostmapOptions& options() const { return options_; }

 private:
  void fill_polygon(const map::Polyline& world, std::uint8_t cost);
  void draw_line(const map::Polyline& world, std::uint8_t cost);
  void inflate();
  void stamp_obstacle(const Obstacle& o);

  map::Map map_;
  std::vector<std::int64_t> route_;
  CostmapOptions options_;
  planning::Grid grid_;
  Pose2 origin_;
  std::vector<std::pair<int, int>> disc_;  ///< cell offsets within the inflation radius
  std::vector<int> frontier_;
};

}  // namespace cpm::reference::costmap
