#include "cpm/reference/map.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

using namespace cpm::reference;
using namespace cpm::reference::map;

namespace {

const LocalFrame kFrame(48.0, 11.0);

// A node `x` m East and `y` m North of the frame's origin (the frame's own inverse places it).
std::string node(int id, double x, double y) {
  const auto g = kFrame.to_wgs84(x, y);
  char buf[160];
  std::snprintf(buf, sizeof buf, "<node id='%d' lat='%.10f' lon='%.10f'/>\n", id, g.latitude_deg, g.longitude_deg);
  return buf;
}

std::string way(int id, std::initializer_list<int> nds, const std::string& type, const std::string& subtype) {
  std::string s = "<way id='" + std::to_string(id) + "'>";
  for (int n : nds) s += "<nd ref='" + std::to_string(n) + "'/>";
  s += "<tag k='type' v='" + type + "'/>";
  if (!subtype.empty()) s += "<tag k='subtype' v='" + subtype + "'/>";
  return s + "</way>\n";
}

std::string lanelet(int id, int left, int right, const std::string& extra) {
  return "<relation id='" + std::to_string(id) + "'><member type='way' ref='" + std::to_string(left) +
         "' role='left'/><member type='way' ref='" + std::to_string(right) +
         "' role='right'/><tag k='type' v='lanelet'/>" + extra + "</relation>\n";
}

/// A 50 m straight road along x: two lanes of 3.5 m split by a dashed line, curbs outside, and a
/// crosswalk across both at x = 30 with a stop line at x = 27 in the right lane.
std::string road() {
  std::string s = "<?xml version='1.0'?>\n<osm version='0.6'>\n";
  s += node(1, 0, -3.5) + node(2, 50, -3.5) + node(3, 0, 0) + node(4, 50, 0) + node(5, 0, 3.5) + node(6, 50, 3.5);
  s += node(7, 28, -3.5) + node(8, 28, 3.5) + node(9, 32, -3.5) + node(10, 32, 3.5);
  s += node(11, 27, -3.5) + node(12, 27, 0);
  s += way(101, {1, 2}, "curbstone", "high") + way(102, {3, 4}, "line_thin", "dashed") +
       way(103, {5, 6}, "curbstone", "high");
  s += way(104, {7, 8}, "line_thin", "solid") + way(105, {9, 10}, "line_thin", "solid");
  s += way(106, {11, 12}, "stop_line", "");
  // Right lane (driving +x): left bound the dashed centre line, right bound the curb.
  s += lanelet(201, 102, 101, "<tag k='subtype' v='road'/><tag k='speed_limit' v='11 km/h'/>");
  // Left lane driving -x: its bounds reversed would be the usual; here the same ways, other roles.
  s += lanelet(202, 103, 102, "<tag k='subtype' v='road'/><tag k='speed_limit' v='30'/>");
  // The crosswalk: left and right bounds across the road.
  s += lanelet(203, 104, 105, "<tag k='subtype' v='crosswalk'/><tag k='one_way' v='no'/>");
  return s + "</osm>\n";
}

}  // namespace

TEST(Map, ReadsLaneletsBoundsLineTypesCrosswalksSpeedsAndStopLines) {
  const auto m = parse_osm(road(), kFrame);
  ASSERT_TRUE(m) << m.error->to_string();
  ASSERT_EQ(m.map->lanelets.size(), 3u);
  const auto& right = m.map->lanelets[0];
  EXPECT_EQ(right.id, 201);
  EXPECT_EQ(right.left.kind, LineKind::dashed);
  EXPECT_EQ(right.right.kind, LineKind::curbstone);
  EXPECT_FALSE(right.crosswalk);
  ASSERT_TRUE(right.speed_limit_mps);
  EXPECT_NEAR(*right.speed_limit_mps, 11 / 3.6, 1e-12);
  EXPECT_NEAR(*m.map->lanelets[1].speed_limit_mps, 30 / 3.6, 1e-12);  // km/h when no unit
  EXPECT_TRUE(m.map->lanelets[2].crosswalk);
  EXPECT_FALSE(m.map->lanelets[2].one_way);
  // Projected into the frame: the dashed line's start is at the origin, its end 50 m East.
  EXPECT_LT(right.left.points.front().norm(), 0.01);
  EXPECT_NEAR(right.left.points.back().x(), 50, 0.001);
  EXPECT_NEAR(right.right.points.back().y(), -3.5, 0.001);
  ASSERT_EQ(m.map->stop_lines.size(), 1u);
  EXPECT_NEAR(m.map->stop_lines[0].points[0].x(), 27, 0.001);
}

TEST(Map, CentrelineOutlineAndContainment) {
  const auto m = parse_osm(road(), kFrame);
  ASSERT_TRUE(m);
  const auto& right = m.map->lanelets[0];
  const auto c = right.centreline(1.0);
  EXPECT_GE(c.size(), 51u);
  for (const auto& p : c) EXPECT_NEAR(p.y(), -1.75, 0.02);
  EXPECT_TRUE(right.contains({10, -1}));
  EXPECT_FALSE(right.contains({10, 1}));
  const auto at = m.map->at({30, -1});  // the right lane and the crosswalk
  ASSERT_EQ(at.size(), 2u);
  EXPECT_TRUE(at[0]->crosswalk || at[1]->crosswalk);
}

TEST(Map, LineTypesSayWhatMayBeCrossed) {
  EXPECT_TRUE(crossable_left_to_right(LineKind::dashed));
  EXPECT_TRUE(crossable_right_to_left(LineKind::dashed));
  EXPECT_TRUE(crossable_left_to_right(LineKind::dashed_solid));
  EXPECT_FALSE(crossable_right_to_left(LineKind::dashed_solid));
  EXPECT_TRUE(crossable_right_to_left(LineKind::solid_dashed));
  EXPECT_FALSE(crossable_left_to_right(LineKind::solid));
  EXPECT_FALSE(crossable_left_to_right(LineKind::curbstone));
}

TEST(Map, FaultsNameTheElement) {
  auto error = [](const std::string& xml) {
    const auto m = parse_osm(xml, kFrame);
    EXPECT_FALSE(m);
    EXPECT_FALSE(m.map.has_value());
    return m.error ? m.error->to_string() : std::string();
  };
  EXPECT_NE(error("<osm><node id='1' lat='48'/></osm>").find("node 1: no lat or lon"), std::string::npos);
  EXPECT_NE(error("<osm>" + node(1, 0, 0) + way(5, {1, 2}, "line_thin", "solid") + "</osm>")
                .find("way 5: node 2 is not in the file"),
            std::string::npos);
  EXPECT_NE(error("<osm>" + node(1, 0, 0) + node(2, 1, 0) + way(5, {1, 2}, "line_thin", "solid") +
                  lanelet(9, 5, 6, "") + "</osm>")
                .find("relation 9: member way 6 (right) is not in the file"),
            std::string::npos);
  EXPECT_NE(error("<osm>" + node(1, 0, 0) + node(2, 1, 0) + way(5, {1, 2}, "line_thin", "wavy") +
                  way(6, {1, 2}, "line_thin", "solid") + lanelet(9, 5, 6, "") + "</osm>")
                .find("way 5: unknown lane boundary type \"line_thin\" / \"wavy\""),
            std::string::npos);
  EXPECT_NE(error("<osm>" + node(1, 0, 0) + node(2, 1, 0) + way(5, {1, 2}, "line_thin", "solid") +
                  way(6, {1, 2}, "line_thin", "solid") + lanelet(9, 5, 6, "<tag k='speed_limit' v='fast'/>") + "</osm>")
                .find("relation 9: speed_limit \"fast\" is not a speed"),
            std::string::npos);
  EXPECT_NE(error("<osm><node").find("map: not XML"), std::string::npos);
  EXPECT_NE(error("<map/>").find("no <osm> element"), std::string::npos);
}
