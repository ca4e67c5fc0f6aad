#include "cpm/reference/planning/grid.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace {

using cpm::reference::planning::Footprint;
using cpm::reference::planning::Grid;
using cpm::reference::planning::Pose2;

TEST(Grid, RejectsSizesItCannotHold) {
  EXPECT_THROW(Grid(0, 10, 0.2), std::invalid_argument);
  EXPECT_THROW(Grid(10, -1, 0.2), std::invalid_argument);
  EXPECT_THROW(Grid(10, 10, 0), std::invalid_argument);
  EXPECT_THROW(Grid(10, 10, -0.2), std::invalid_argument);
  EXPECT_THROW(Grid(10, 10, std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
  EXPECT_THROW(Grid(10, 10, std::numeric_limits<double>::infinity()), std::invalid_argument);
  const Grid g(3, 2, 0.5, 7);
  EXPECT_EQ(g.cells().size(), 6u);
  for (auto c : g.cells()) EXPECT_EQ(c, 7);
}

TEST(Grid, BoundsAndLethalOutside) {
  Grid g(10, 5, 0.2);
  EXPECT_TRUE(g.inside(0, 0));
  EXPECT_TRUE(g.inside(9, 4));
  EXPECT_FALSE(g.inside(10, 0));
  EXPECT_FALSE(g.inside(0, 5));
  EXPECT_FALSE(g.inside(-1, 2));
  EXPECT_EQ(g.at(9, 4), 0);
  EXPECT_EQ(g.at(10, 4), Grid::kLethal);
  EXPECT_EQ(g.at(-1, 0), Grid::kLethal);
  g.set(10, 0, 5);  // outside: ignored, nothing else changes
  g.set(-1, -1, 5);
  for (auto c : g.cells()) EXPECT_EQ(c, 0);
  g.set(9, 4, 42);
  EXPECT_EQ(g.at(9, 4), 42);
  EXPECT_EQ(g.cells().back(), 42);  // row-major: j * width + i
}

TEST(Grid, CostAtMapsAPointToItsCell) {
  Grid g(10, 5, 0.2);  // 2 m x 1 m
  g.set(3, 2, 100);    // [0.6, 0.8) x [0.4, 0.6)
  EXPECT_EQ(g.cost_at(0.7, 0.5), 100);
  EXPECT_EQ(g.cost_at(0.61, 0.41), 100);
  EXPECT_EQ(g.cost_at(0.79, 0.59), 100);
  EXPECT_EQ(g.cost_at(0.59, 0.5), 0);  // cell (2, 2)
  EXPECT_EQ(g.cost_at(0.81, 0.5), 0);  // cell (4, 2)
  EXPECT_EQ(g.cost_at(0.7, 0.39), 0);  // cell (3, 1)
  EXPECT_EQ(g.cost_at(0.7, 0.61), 0);  // cell (3, 3)
  EXPECT_EQ(g.cost_at(0.01, 0.01), 0);
  EXPECT_EQ(g.cost_at(1.99, 0.99), 0);
  EXPECT_EQ(g.cost_at(-0.01, 0.5), Grid::kLethal);
  EXPECT_EQ(g.cost_at(0.5, -0.01), Grid::kLethal);
  EXPECT_EQ(g.cost_at(2.01, 0.5), Grid::kLethal);
  EXPECT_EQ(g.cost_at(0.5, 1.01), Grid::kLethal);
  EXPECT_EQ(g.cost_at(1e300, 0.5), Grid::kLethal);  // would overflow an int
  EXPECT_EQ(g.cost_at(std::nan(""), 0.5), Grid::kLethal);
}

TEST(Footprint, FitsUnlessACircleCentreIsOnALethalCell) {
  Grid g(100, 50, 0.2);  // 20 m x 10 m
  const Footprint fp;
  ASSERT_EQ(fp.circle_offsets_m.size(), 3u);
  const Pose2 east{5.1, 5.1, 0}, north{5.1, 5.1, M_PI / 2};
  EXPECT_TRUE(fp.fits(g, east));
  EXPECT_TRUE(fp.fits(g, north));
  // Between the circles' centres: not checked (the cost map bloated the obstacles by the radius).
  g.set(static_cast<int>((5.1 + 0.5) / 0.2), 25, Grid::kLethal);
  EXPECT_TRUE(fp.fits(g, east));
  // Under the front circle of the east-facing pose, x = 5.1 + 2.75.
  g.set(static_cast<int>((5.1 + 2.75) / 0.2), 25, Grid::kLethal);
  EXPECT_FALSE(fp.fits(g, east));
  EXPECT_TRUE(fp.fits(g, north));
  // Under the rear circle of the north-facing one, y = 5.1 - 0.25.
  g.set(25, static_cast<int>((5.1 - 0.25) / 0.2), Grid::kLethal);
  EXPECT_FALSE(fp.fits(g, north));
  // A costly cell is not lethal.
  Grid costly(100, 50, 0.2, 253);
  EXPECT_TRUE(fp.fits(costly, east));
  // Near the edge: the front circle leaves the grid.
  EXPECT_FALSE(fp.fits(Grid(100, 50, 0.2), Pose2{18.0, 5.0, 0}));
  EXPECT_TRUE(fp.fits(Grid(100, 50, 0.2), Pose2{17.0, 5.0, 0}));
}

}  // namespace
