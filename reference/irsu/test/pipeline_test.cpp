// The reference IRSU end to end: scene, sensors, detector, tracker, CPMs.
#include "cpm/reference/irsu/pipeline.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "cpm/codec.hpp"
#include "cpm/reference/irsu/metrics.hpp"
#include "cpm/view.hpp"

using namespace cpm::reference;
using namespace cpm::reference::irsu;

namespace {

scene::Scenario walker(double x, double seconds) {
  const std::string json = R"({"name": "walker", "seed": 3, "duration_s": )" + std::to_string(seconds) +
                           R"(, "road_users": [{"name": "walker", "kind": "pedestrian", "size_m": [0.5, 0.6, 1.75],
      "trajectory": {"waypoints": [{"position_m": [)" +
                           std::to_string(x) + R"(, -3], "speed_mps": 1.0}, {"position_m": [)" + std::to_string(x) +
                           R"(, 3], "speed_mps": 1.0}]}}]})";
  auto p = scene::parse(json);
  EXPECT_TRUE(p) << (p.error ? p.error->to_string() : "");
  return *p.scenario;
}

scene::Scenario bundled(const std::string& name) {
  std::ifstream f(std::string(CPM_SCENARIOS_DIR) + "/" + name + ".json");
  std::stringstream ss;
  ss << f.rdbuf();
  auto p = scene::parse(ss.str());
  EXPECT_TRUE(p) << name;
  return *p.scenario;
}

}  // namespace

class Pipeline : public ::testing::TestWithParam<int> {};

TEST_P(Pipeline, AWalkerAt12MetresIsTrackedAndBroadcast) {
  IrsuOptions o;
  o.cpm_version = GetParam();
  Irsu irsu(walker(12, 5), o);
  int steps = 0, cpms = 0, with_walker = 0;
  double last_with_walker = 0;
  while (!irsu.done()) {
    const Step s = irsu.step();
    ++steps;
    ASSERT_LE(s.cpms.size(), 1u) << "t " << s.t_s;  // one generation event per 100 ms, no segments
    ASSERT_EQ(s.truth.size(), 1u);
    std::vector<const Track*> near;
    for (const auto& t : s.tracks)
      if ((t.state.head<2>() - s.truth[0].position_m).norm() < 0.5) near.push_back(&t);
    if (s.t_s >= 1.0) {
      ASSERT_EQ(near.size(), 1u) << "t " << s.t_s;
      EXPECT_EQ(near[0]->kind, scene::Kind::pedestrian);
    }
    if (s.cpms.empty()) continue;
    ++cpms;
    const auto d = cpm::decode(s.cpms[0].uper);
    ASSERT_TRUE(d) << d.error->to_string();
    EXPECT_EQ(static_cast<int>(d.message->index()) + 1, GetParam());
    const auto v = cpm::view(*d.message);
    // The surveyed position, 5 mm per axis: the smallest ellipse the DE has (1 cm).
    ASSERT_TRUE(v.reference_position.semi_major_m);
    EXPECT_LE(*v.reference_position.semi_major_m, 0.02);
    if (near.empty()) continue;
    // The CPM carries the walker where its track is, to the DE's resolution (1 cm).
    for (const auto& obj : v.objects)
      if (obj.x_m && std::abs(obj.x_m->value - near[0]->state(0)) < 0.02 &&
          std::abs(obj.y_m->value - near[0]->state(1)) < 0.02) {
        ++with_walker;
        if (s.t_s >= 1.0) {
          // A pedestrian (Type-A) is included at least every T_GenCpmMax / 2.
          EXPECT_LE(s.t_s - last_with_walker, 0.5 + 1e-9) << "t " << s.t_s;
          last_with_walker = s.t_s;
        }
        break;
      }
    if (s.t_s < 1.0 && with_walker) last_with_walker = s.t_s;
  }
  EXPECT_EQ(steps, 51);
  EXPECT_GE(cpms, 9);         // at least every 500 ms, with the sensor information every second
  EXPECT_GE(with_walker, 8);  // 1 .. 5 s at 2 Hz at least
}

TEST_P(Pipeline, TheSameSeedGivesTheSameCpms) {
  IrsuOptions o;
  o.cpm_version = GetParam();
  Irsu a(walker(15, 2), o), b(walker(15, 2), o);
  while (!a.done()) {
    const auto sa = a.step(), sb = b.step();
    ASSERT_EQ(sa.cpms.size(), sb.cpms.size());
    for (std::size_t i = 0; i < sa.cpms.size(); ++i) EXPECT_EQ(sa.cpms[i].uper, sb.cpms[i].uper) << "t " << sa.t_s;
  }
}

INSTANTIATE_TEST_SUITE_P(Versions, Pipeline, ::testing::Values(1, 2),
                         [](const auto& i) { return "v" + std::to_string(i.param); });

TEST(PipelineScenario, TwoPedestriansCrossingKeepTheirLabelsAndTheCarStaysACar) {
  const auto sc = bundled("carpark-two-pedestrians-car");
  Irsu irsu(sc);
  MetricsRecorder rec(sc, {});
  int car_near_pedestrian = 0;
  while (!irsu.done()) {
    const Step s = irsu.step();
    rec.add(s);
    for (const auto& t : s.tracks)
      for (const auto& tr : s.truth)
        if (tr.kind == scene::Kind::pedestrian && t.kind == scene::Kind::car &&
            (t.state.head<2>() - tr.position_m).norm() < 1.5)
          ++car_near_pedestrian;
  }
  const auto m = rec.finish();
  for (const auto& u : m.road_users) {
    SCOPED_TRACE(u.name);
    if (u.kind != scene::Kind::pedestrian) continue;
    EXPECT_EQ(u.label_switches, 0);
    EXPECT_EQ(u.labels.size(), 1u);
    EXPECT_GT(u.tracked_steps, 0.85 * u.present_steps);  // births, the crossing behind each other
  }
  EXPECT_EQ(car_near_pedestrian, 0);
  EXPECT_TRUE(m.road_users[2].first_tracked_s.has_value());  // the car
}

TEST(PipelineOptions, AVersionOtherThanOneOrTwoIsRefused) {
  IrsuOptions o;
  o.cpm_version = 3;
  EXPECT_THROW({ Irsu irsu(walker(10, 1), o); }, std::invalid_argument);
  o.cpm_version = 2;
  o.step_s = 0;
  EXPECT_THROW({ Irsu irsu(walker(10, 1), o); }, std::invalid_argument);
}

TEST(Pipeline, AnActorOutsideTheScenarioIsSensedTrackedAndInTheTruth) {
  // The CAV: a car driven by its own planner, 16 m east of the IRSU going north at 2 m/s.
  Irsu irsu(walker(-12, 4), {});
  Actor cav;
  cav.position_m = {16, -6};
  cav.heading_deg = 90;
  cav.speed_mps = 2;
  int tracked = 0;
  while (!irsu.done()) {
    const Step s = irsu.step({cav});
    ASSERT_EQ(s.truth.size(), 2u);
    EXPECT_EQ(s.truth[1].road_user, 1);
    EXPECT_EQ(s.truth[1].kind, scene::Kind::car);
    EXPECT_NEAR((s.truth[1].position_m - cav.position_m).norm(), 0, 1e-9);
    EXPECT_NEAR(s.truth[1].velocity_mps.y(), 2, 1e-9);
    for (const auto& t : s.tracks)
      if (t.kind == scene::Kind::car && (t.state.head<2>() - cav.position_m).norm() < 1.0) ++tracked;
    cav.position_m.y() += 0.2;
  }
  EXPECT_GE(tracked, 30);  // of 41 steps: tracked from its first second on
  // Without the actor the scene holds no car.
  Irsu alone(walker(-12, 4), {});
  while (!alone.done())
    for (const auto& t : alone.step().tracks) EXPECT_NE(t.kind, scene::Kind::car);
}
