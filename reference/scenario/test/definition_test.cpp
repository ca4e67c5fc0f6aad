#include "cpm/reference/scenario/definition.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

using namespace cpm::reference;
using namespace cpm::reference::scenario;

namespace {

const std::string kDir = CPM_CAV_SCENARIOS_DIR;

std::string read(const std::string& name) {
  std::ifstream f(kDir + "/" + name);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

/// lab-crossing.json with one member replaced (a JSON pointer) and parsed against its map.
Parsed with(const std::string& pointer, const std::string& value) {
  auto j = nlohmann::json::parse(read("lab-crossing.json"));
  const nlohmann::json::json_pointer ptr(pointer);
  if (value.empty())
    j[ptr.parent_pointer()].erase(ptr.back());
  else
    j[ptr] = nlohmann::json::parse(value);
  return parse(j.dump(), [](const std::string& m) -> std::optional<std::string> {
    if (!std::ifstream(kDir + "/" + m)) return std::nullopt;
    return read(m);
  });
}

std::string fault(const Parsed& p) { return p ? "(parsed)" : p.error->to_string(); }

}  // namespace

TEST(Definition, EveryBundledScenarioLoads) {
  const auto all = bundled(kDir);
  ASSERT_EQ(all.size(), 4u);
  EXPECT_EQ(all[0].name, "lab-crossing");
  for (const auto& b : all) {
    EXPECT_FALSE(b.summary.empty()) << b.name;
    auto p = load(kDir + "/" + b.name + ".json");
    ASSERT_TRUE(p) << b.name << ": " << fault(p);
    EXPECT_EQ(p.definition->name, b.name);
    EXPECT_FALSE(p.definition->map.lanelets.empty());
  }
}

TEST(Definition, TheMapsLandWhereTheirGeneratorPutThem) {
  // make_maps.py writes each node's metric position beside its lat/lon; the projection back
  // must agree to a centimetre.
  auto p = load(kDir + "/lab-crossing.json");
  ASSERT_TRUE(p) << fault(p);
  const auto& d = *p.definition;
  const map::Lanelet* north = nullptr;
  for (const auto& l : d.map.lanelets)
    if (l.id == 101) north = &l;
  ASSERT_NE(north, nullptr);
  EXPECT_NEAR(north->left.points.front().x(), 13.5, 0.01);
  EXPECT_NEAR(north->left.points.front().y(), -35, 0.01);
  EXPECT_NEAR(north->right.points.back().x(), 17, 0.01);
  EXPECT_NEAR(north->right.points.back().y(), -2, 0.01);
  ASSERT_NEAR(*north->speed_limit_mps, 11 / 3.6, 1e-9);
  ASSERT_EQ(d.map.stop_lines.size(), 1u);
  EXPECT_NEAR(d.map.stop_lines[0].points[0].y(), -2, 0.01);
  EXPECT_EQ(d.cav.route, (std::vector<std::int64_t>{101, 102, 103}));
  EXPECT_TRUE(d.cav.v2x.enabled);
  auto off = load(kDir + "/lab-crossing-no-v2x.json");
  ASSERT_TRUE(off) << fault(off);
  EXPECT_FALSE(off.definition->cav.v2x.enabled);
  auto corner = load(kDir + "/urban-corner.json");
  ASSERT_TRUE(corner) << fault(corner);
  EXPECT_EQ(corner.definition->cav.manual_road_user, "cv");
  EXPECT_NEAR(corner.definition->cav.length_m, 4.5, 1e-12);
  EXPECT_EQ(corner.definition->cav.localisation.corrections_s, std::vector<double>{6});
}

TEST(Definition, FaultsNameTheMember) {
  EXPECT_EQ(fault(with("/cav/route/1", "7")), "scenario: cav.route[1]: lanelet 7 is not in the map");
  EXPECT_EQ(fault(with("/cav/route/0", "301")), "scenario: cav.route[0]: lanelet 301 is a crosswalk");
  EXPECT_EQ(fault(with("/cav/v2x/enabled", "\"yes\"")), "scenario: cav.v2x.enabled: must be true or false");
  EXPECT_EQ(fault(with("/cav/spead", "1")), "scenario: cav.spead: unknown member");
  EXPECT_EQ(fault(with("/scene/road_users/0/kind", "\"truck\"")),
            "scenario: scene.road_users[0].kind: unknown class \"truck\" (pedestrian, cyclist, car)");
  EXPECT_EQ(fault(with("/map", "\"nowhere.osm\"")), "scenario: map: cannot read \"nowhere.osm\"");
  EXPECT_EQ(fault(with("/cav/manual_road_user", "\"runner\"")),
            "scenario: cav.manual_road_user: \"runner\" is not a car");
  EXPECT_EQ(fault(with("/cav/localisation/random_walk_m_per_sqrt_s", "-1")),
            "scenario: cav.localisation.random_walk_m_per_sqrt_s: must be >= 0 and <= 100");
  EXPECT_EQ(fault(with("/cpm_version", "3")), "scenario: cpm_version: must be 1 or 2");
  EXPECT_EQ(fault(with("/cav/goal_m", "")), "scenario: cav.goal_m: missing");
  const auto bad_map =
      parse(read("lab-crossing.json"), [](const std::string&) { return std::optional<std::string>("<osm>"); });
  EXPECT_EQ(fault(bad_map).rfind("scenario: map: lab-crossing.osm: map: not XML", 0), 0u) << fault(bad_map);
  EXPECT_EQ(
      fault(parse("{", [](const std::string&) { return std::nullopt; })).rfind("scenario: (document): not JSON", 0),
      0u);
  EXPECT_EQ(fault(load(kDir)), "scenario: (document): cannot read the file");
  EXPECT_EQ(fault(load(kDir + "/missing.json")), "scenario: (document): cannot read the file");
}
