// The closed loop on small cases; the bundled scenarios are checked end to end by
// tools/cpm-reference/test_scenario.sh.
#include "cpm/reference/scenario/runner.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace cpm::reference;
using namespace cpm::reference::scenario;

namespace {

map::Bound line(std::int64_t id, double y, map::LineKind k, double x0, double x1) {
  return {id, {{x0, y}, {x1, y}}, k};
}

/// Two lanes along x (the route eastbound below y = -6, limit 18 km/h), no road users.
Definition empty_road(double duration_s) {
  Definition d;
  d.name = "empty-road";
  d.scene.name = "empty-road";
  d.scene.duration_s = duration_s;
  map::Lanelet east;
  east.id = 1, east.left = line(11, -6, map::LineKind::dashed, -80, 80);
  east.right = line(12, -9.5, map::LineKind::road_border, -80, 80), east.speed_limit_mps = 5;
  map::Lanelet west;
  west.id = 2, west.left = line(13, -6, map::LineKind::dashed, 80, -80);
  west.right = line(14, -2.5, map::LineKind::road_border, 80, -80);
  d.map.lanelets = {east, west};
  d.cav.start_m = {-60, -7.75};
  d.cav.speed_mps = 0;
  d.cav.route = {1};
  d.cav.goal_m = scene::Vec2{40, -7.75};
  // A well-corrected localisation: the CAV drives where it believes it is, so its lateral error
  // is mostly the localisation's.
  d.cav.localisation = {0.05, 0.3, 0.02, 5, {}};
  return d;
}

}  // namespace

TEST(Runner, AnEmptyRoadIsDrivenInLaneAtTheLimitToRestAtTheGoal) {
  Runner r(empty_road(35));
  double top = 0, worst_lateral = 0;
  ActorState last;
  while (!r.done()) {
    const auto s = r.step();
    last = s.actors.front();
    top = std::max(top, last.speed_mps);
    worst_lateral = std::max(worst_lateral, std::abs(last.y + 7.75));
    EXPECT_TRUE(s.tracks.empty()) << s.t_s;  // nothing on the road; the IRSU's CPMs hold the CAV only
    EXPECT_EQ(s.reception_errors, 0);
  }
  EXPECT_NEAR(top, 5.0, 0.05);
  EXPECT_LT(worst_lateral, 0.25);  // 3 sigma of the localisation's 0.06 m, and the controller's
  EXPECT_NEAR(last.x, 40, 1.0);
  EXPECT_LT(last.speed_mps, 0.05);
  EXPECT_GT(r.link().on_air().size(), 0u);
}

TEST(Runner, WithoutV2xTheCavHearsNothing) {
  auto d = empty_road(10);
  d.cav.v2x.enabled = false;
  d.cav.speed_mps = 3;
  Runner r(d);
  std::size_t steps = 0;
  while (!r.done()) {
    const auto s = r.step();
    EXPECT_EQ(s.receptions, 0);
    ++steps;
  }
  EXPECT_EQ(steps, 101u);
  EXPECT_GT(r.link().on_air().size(), 0u);  // the IRSU still broadcasts (the run's cpm.pcap)
}
