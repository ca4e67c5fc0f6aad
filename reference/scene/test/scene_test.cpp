#include "cpm/reference/scene.hpp"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

namespace sc = cpm::reference::scene;

namespace {

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A minimal valid scenario with `road_user` as its only road user.
std::string with(const std::string& road_user, const std::string& extra = "") {
  return R"({"name": "t", "duration_s": 10, )" + extra + R"("road_users": [)" + road_user + "]}";
}
const std::string kWalker =
    R"({"name": "p", "kind": "pedestrian", "size_m": [0.5, 0.6, 1.7],
        "trajectory": {"waypoints": [{"position_m": [0, 0], "speed_mps": 2}, {"position_m": [10, 0], "speed_mps": 1}]}})";

std::string error_of(const std::string& text) {
  auto p = sc::parse(text);
  EXPECT_FALSE(p) << text;
  return p.error ? p.error->to_string() : "";
}

}  // namespace

TEST(Trajectory, WalksEachSegmentAtItsSpeedAndEndsAnOpenPath) {
  sc::Trajectory t({{{0, 0}, 2}, {{10, 0}, 1}, {{10, 5}, 1}}, false);
  EXPECT_DOUBLE_EQ(t.period_s(), 10.0);  // 10 m at 2 m/s, 5 m at 1 m/s
  auto s = t.at(2.5);
  EXPECT_TRUE(s.present);
  EXPECT_NEAR(s.position_m.x, 5, 1e-12);
  EXPECT_NEAR(s.velocity_mps.x, 2, 1e-12);
  s = t.at(7);
  EXPECT_NEAR(s.position_m.x, 10, 1e-12);
  EXPECT_NEAR(s.position_m.y, 2, 1e-12);
  EXPECT_NEAR(s.heading_deg, 90, 1e-9);
  EXPECT_NEAR(s.velocity_mps.y, 1, 1e-12);
  EXPECT_TRUE(t.at(10).present);  // its last point
  EXPECT_FALSE(t.at(10.01).present);
  EXPECT_FALSE(t.at(-0.01).present);
}

TEST(Trajectory, ALoopStartsOver) {
  sc::Trajectory t({{{0, 0}, 1}, {{4, 0}, 1}}, true);
  EXPECT_DOUBLE_EQ(t.period_s(), 8.0);  // there and back
  EXPECT_NEAR(t.at(6).position_m.x, 2, 1e-12);
  EXPECT_NEAR(t.at(6).velocity_mps.x, -1, 1e-12);
  EXPECT_NEAR(t.at(8 * 100 + 1).position_m.x, 1, 1e-9);
}

TEST(Trajectory, FigureEightSpansItsTwoCirclesAtItsSpeed) {
  auto t = sc::Trajectory::figure_eight({13.5, 0}, 4.25, 1.4);
  // one lap: two circles of 72 chords each (0.03 % shorter than the arcs)
  EXPECT_NEAR(t.period_s(), 2 * 72 * 2 * 4.25 * std::sin(M_PI / 72) / 1.4, 1e-9);
  EXPECT_NEAR(t.period_s(), 2 * 2 * M_PI * 4.25 / 1.4, 0.02);
  double min_x = 1e9, max_x = -1e9, max_y = 0;
  for (double s = 0; s < t.period_s(); s += 0.05) {
    auto st = t.at(s);
    ASSERT_TRUE(st.present);
    EXPECT_NEAR(std::hypot(st.velocity_mps.x, st.velocity_mps.y), 1.4, 1e-9);
    min_x = std::min(min_x, st.position_m.x), max_x = std::max(max_x, st.position_m.x);
    max_y = std::max(max_y, std::abs(st.position_m.y));
  }
  EXPECT_NEAR(min_x, 5.0, 0.01);  // the car park's 5 to 22 m in front of the IRSU
  EXPECT_NEAR(max_x, 22.0, 0.01);
  EXPECT_NEAR(max_y, 4.25, 0.01);
  // it starts at the crossing, heading North, and comes back to it halfway
  EXPECT_NEAR(t.at(0).position_m.x, 13.5, 1e-9);
  EXPECT_NEAR(t.at(0).heading_deg, 90, 2.6);
  EXPECT_NEAR(t.at(t.period_s() / 2).position_m.x, 13.5, 1e-6);
}

// Positions are continuous: no step between two instants 10 ms apart is longer than the speed allows.
RC_GTEST_PROP(Trajectory, MovesNoFasterThanItsSpeeds, ()) {
  const int n = *rc::gen::inRange(2, 8);
  std::vector<sc::Waypoint> w;
  double vmax = 0;
  for (int i = 0; i < n; ++i) {
    const double v = *rc::gen::inRange(1, 300) / 10.0;
    vmax = std::max(vmax, v);
    w.push_back({{*rc::gen::inRange(-500, 500) / 10.0, *rc::gen::inRange(-500, 500) / 10.0}, v});
  }
  sc::Trajectory t(w, *rc::gen::arbitrary<bool>());
  for (double s = 0; s + 0.01 <= t.period_s(); s += 0.01) {
    auto a = t.at(s), b = t.at(s + 0.01);
    RC_ASSERT(a.present && b.present);
    RC_ASSERT(std::hypot(b.position_m.x - a.position_m.x, b.position_m.y - a.position_m.y) <= vmax * 0.01 + 1e-9);
  }
}

TEST(Scenario, TheCarParkScenariosOfTheRepoParse) {
  auto a = sc::parse(read(CPM_SCENARIOS_DIR "/carpark-figure-eight.json"));
  ASSERT_TRUE(a) << a.error->to_string();
  EXPECT_EQ(a.scenario->name, "carpark-figure-eight");
  EXPECT_EQ(a.scenario->duration_s, 60);
  ASSERT_EQ(a.scenario->road_users.size(), 1u);
  EXPECT_EQ(a.scenario->road_users[0].kind, sc::Kind::pedestrian);
  EXPECT_TRUE(a.scenario->road_users[0].trajectory.loop());
  auto b = sc::parse(read(CPM_SCENARIOS_DIR "/carpark-two-pedestrians-car.json"));
  ASSERT_TRUE(b) << b.error->to_string();
  ASSERT_EQ(b.scenario->road_users.size(), 3u);
  EXPECT_EQ(b.scenario->road_users[2].kind, sc::Kind::car);
  EXPECT_EQ(b.scenario->buildings.size(), 1u);
  // the two pedestrians' paths cross: at some time they are within 1 m of each other
  double closest = 1e9;
  for (double t = 0; t < b.scenario->duration_s; t += 0.05) {
    auto p = b.scenario->road_users[0].at(t), q = b.scenario->road_users[1].at(t);
    if (p.present && q.present)
      closest = std::min(closest, std::hypot(p.position_m.x - q.position_m.x, p.position_m.y - q.position_m.y));
  }
  EXPECT_LT(closest, 1.0);
  // a road user is absent before its start
  EXPECT_FALSE(b.scenario->road_users[2].at(3.9).present);
  EXPECT_TRUE(b.scenario->road_users[2].at(4.1).present);
  // the detection-range scenario: both road users come in from beyond the paper's ranges
  auto c = sc::parse(read(CPM_SCENARIOS_DIR "/carpark-detection-range.json"));
  ASSERT_TRUE(c) << c.error->to_string();
  ASSERT_EQ(c.scenario->road_users.size(), 2u);
  const auto p0 = c.scenario->road_users[0].at(0), c0 = c.scenario->road_users[1].at(0);
  EXPECT_GT(std::hypot(p0.position_m.x, p0.position_m.y), 30);
  EXPECT_GT(std::hypot(c0.position_m.x, c0.position_m.y), 60);
  const auto p1 = c.scenario->road_users[0].at(25);
  EXPECT_LT(std::hypot(p1.position_m.x, p1.position_m.y), 10);
}

TEST(Scenario, TheSameTextGivesTheSameScene) {
  const std::string text = read(CPM_SCENARIOS_DIR "/carpark-two-pedestrians-car.json");
  auto a = sc::parse(text), b = sc::parse(text);
  ASSERT_TRUE(a && b);
  EXPECT_EQ(a.scenario->seed, b.scenario->seed);
  for (double t = 0; t < 30; t += 0.37)
    for (std::size_t i = 0; i < 3; ++i) {
      auto p = a.scenario->road_users[i].at(t), q = b.scenario->road_users[i].at(t);
      EXPECT_EQ(p.present, q.present);
      EXPECT_EQ(p.position_m.x, q.position_m.x);
      EXPECT_EQ(p.position_m.y, q.position_m.y);
    }
}

TEST(Scenario, AFaultNamesTheJsonMember) {
  ASSERT_TRUE(sc::parse(with(kWalker))) << error_of(with(kWalker));
  struct Case {
    std::string text, expected;
  };
  auto replace = [](std::string s, const std::string& from, const std::string& to) {
    auto at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return s.replace(at, from.size(), to);
  };
  const std::vector<Case> cases = {
      {"{", "scenario: (document): not JSON: "},
      {"[]", "scenario: (document): must be an object"},
      {R"({"duration_s": 1, "road_users": []})", "scenario: name: missing"},
      {with(kWalker, R"("durationS": 3, )"), "scenario: durationS: unknown member"},
      {with(replace(kWalker, R"("pedestrian")", R"("truck")")),
       R"(scenario: road_users[0].kind: unknown class "truck" (pedestrian, cyclist, car))"},
      {with(replace(kWalker, R"("speed_mps": 1})", R"("speed_mps": 0})")),
       "scenario: road_users[0].trajectory.waypoints[1].speed_mps: must be > 0 and <= 70"},
      {with(replace(kWalker, "[0.5, 0.6, 1.7]", "[0.5, 0.6]")),
       "scenario: road_users[0].size_m: must be [length, width, height] in metres"},
      {with(replace(kWalker, "[10, 0]", R"([10, "a"])")),
       "scenario: road_users[0].trajectory.waypoints[1].position_m[1]: must be a number"},
      {with(replace(kWalker, R"("waypoints")", R"("figure_eight": {}, "waypoints")")),
       "scenario: road_users[0].trajectory: needs exactly one of figure_eight and waypoints"},
      {with(kWalker + ", " + kWalker), R"(scenario: road_users[1].name: "p" names another road user too)"},
      {with(kWalker, R"("buildings": [{"footprint_m": [[0, 0], [1, 0]], "height_m": 3}], )"),
       "scenario: buildings[0].footprint_m: must be a list of at least 3 corners [x, y]"},
      {with(kWalker, R"("seed": -1, )"), "scenario: seed: must be an integer >= 0"},
  };
  for (auto& c : cases) {
    auto e = error_of(c.text);
    EXPECT_EQ(e.substr(0, c.expected.size()), c.expected) << c.text;
  }
}
