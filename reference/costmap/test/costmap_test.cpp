#include "cpm/reference/costmap.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using cpm::reference::costmap::CostmapOptions;
using cpm::reference::costmap::LocalCostmap;
using cpm::reference::costmap::Obstacle;
using cpm::reference::costmap::Pose2;
using cpm::reference::map::Bound;
using cpm::reference::map::Lanelet;
using cpm::reference::map::LineKind;
using cpm::reference::map::Map;
using cpm::reference::planning::Grid;

Bound line(std::int64_t id, double y, LineKind k, double x0 = -50, double x1 = 150) {
  return {id, {{x0, y}, {x1, y}}, k};
}

/// Two 3.5 m lanes along x: lanelet 1 (the route, eastbound) below y = 0, lanelet 2 above.
Map two_lanes(LineKind centre) {
  Map m;
  Lanelet east;
  east.id = 1, east.left = line(11, 0, centre), east.right = line(12, -3.5, LineKind::road_border);
  Lanelet west;
  west.id = 2, west.left = line(13, 3.5, LineKind::road_border), west.right = line(11, 0, centre);
  m.lanelets = {east, west};
  return m;
}

std::uint8_t at(const LocalCostmap& c, double x, double y) {
  const Eigen::Vector2d g = c.to_grid(Eigen::Vector2d(x, y));
  return c.grid().cost_at(g.x(), g.y());
}

TEST(LocalCostmap, RoadLanesAndBordersFromTheMap) {
  LocalCostmap c(two_lanes(LineKind::dashed), {1});
  c.update({20, -1.75, 0}, {});
  EXPECT_EQ(c.grid().width(), 300);
  EXPECT_EQ(c.grid().height(), 100);
  EXPECT_EQ(at(c, 20, -1.75), 0);  // the route's lane, on its centreline
  EXPECT_EQ(at(c, 60, -1.75), 0);
  EXPECT_EQ(at(c, 20, 1.75), 120);            // the opposite lane: passable at a cost
  EXPECT_EQ(at(c, 20, 0.1), 120);             // a dashed line is no wall
  EXPECT_EQ(at(c, 20, 6), Grid::kLethal);     // off the road
  EXPECT_EQ(at(c, 20, -2.5), Grid::kLethal);  // within 1.17 m of the road border
  EXPECT_EQ(at(c, 20, -2.1), 0);              // 1.4 m from it, 20 % of the half width off the centre
  EXPECT_EQ(at(c, 20, -1.75 + 0.45), 0);      // within 30 % of the centreline
  EXPECT_EQ(at(c, 20, -1.75 + 0.7), 25);      // 40 %
  EXPECT_EQ(at(c, 20, -0.5), 50);             // 70 % of the way to the dashed line
  EXPECT_EQ(at(c, 12, -1.75), 0);             // behind the CAV, inside the window
}

TEST(LocalCostmap, ASolidLineIsAWallBloatedByTheFootprint) {
  LocalCostmap c(two_lanes(LineKind::solid), {1});
  c.update({20, -1.75, 0}, {});
  EXPECT_EQ(at(c, 30, -0.5), Grid::kLethal);
  EXPECT_EQ(at(c, 30, 0.9), Grid::kLethal);
  EXPECT_EQ(at(c, 30, -1.75), 0);
  EXPECT_EQ(at(c, 30, 1.75), 120);
  EXPECT_TRUE(cpm::reference::costmap::blocks(LineKind::curbstone));
  EXPECT_FALSE(cpm::reference::costmap::blocks(LineKind::dashed_solid));
}

TEST(LocalCostmap, ARoadUsersEllipseIsLethalWithClearanceThenSoft) {
  LocalCostmap c(two_lanes(LineKind::dashed), {1});
  Obstacle o;
  o.mean = {35, -1.75};
  o.cov << 0.04, 0, 0, 0.04;  // sigma 0.2 m: the 95 % circle is 0.49 m
  c.update({20, -1.75, 0}, {o});
  const double lethal = 0.49 + 1.17 + 0.9;
  EXPECT_EQ(at(c, 35, -1.75), Grid::kLethal);
  EXPECT_EQ(at(c, 35 - lethal + 0.15, -1.75), Grid::kLethal);
  const auto soft = at(c, 35 - lethal - 0.5, -1.75);
  EXPECT_GT(soft, 0);
  EXPECT_LT(soft, Grid::kLethal);
  EXPECT_EQ(at(c, 35 - lethal - 1.7, -1.75), 0);
  // A long ellipse along y reaches farther across the road than along it.
  Obstacle l = o;
  l.cov << 0.01, 0, 0, 1.0;  // sigma 0.1 m along x, 1 m along y: 0.24 m and 2.45 m
  c.update({20, -1.75, 0}, {l});
  EXPECT_EQ(at(c, 35, -1.75 + 2.45 + 1.17 + 0.9 - 0.2), Grid::kLethal);
  EXPECT_NE(at(c, 35 + 0.24 + 1.17 + 0.9 + 0.3, -1.75), Grid::kLethal);
}

TEST(LocalCostmap, TheWindowTurnsAndMovesWithTheCav) {
  // The same road running north: the CAV heading north sees the same costs about itself.
  Map m = two_lanes(LineKind::dashed);
  for (auto& l : m.lanelets)
    for (auto* b : {&l.left, &l.right})
      for (auto& p : b->points) p = Eigen::Vector2d(-p.y(), p.x());
  LocalCostmap c(m, {1});
  const Pose2 cav{1.75, 20, M_PI / 2};
  c.update(cav, {});
  EXPECT_NEAR(c.origin().yaw, M_PI / 2, 1e-12);
  EXPECT_EQ(at(c, 1.75, 40), 0);
  EXPECT_EQ(at(c, -1.75, 40), 120);
  EXPECT_EQ(at(c, 6, 40), Grid::kLethal);
  const Pose2 g = c.to_grid(cav);
  EXPECT_NEAR(g.x, 10, 1e-9);  // behind_m
  EXPECT_NEAR(g.y, 10, 1e-9);  // half the width
  EXPECT_NEAR(g.yaw, 0, 1e-12);
  const Pose2 back = c.to_world(g);
  EXPECT_NEAR(back.x, cav.x, 1e-9);
  EXPECT_NEAR(back.y, cav.y, 1e-9);
  // Moved 30 m on, the window's far end now holds what was beyond it.
  c.update({1.75, 50, M_PI / 2}, {});
  EXPECT_EQ(at(c, 1.75, 95), 0);
  EXPECT_EQ(at(c, 1.75, 30), Grid::kLethal);  // 20 m behind: outside the window
}

TEST(LocalCostmap, BadOptionsThrow) {
  CostmapOptions o;
  o.resolution_m = 0;
  EXPECT_THROW(LocalCostmap(Map{}, {}, o), std::invalid_argument);
  o = {};
  o.confidence = 1;
  EXPECT_THROW(LocalCostmap(Map{}, {}, o), std::invalid_argument);
}

}  // namespace
