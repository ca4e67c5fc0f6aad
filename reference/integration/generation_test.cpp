#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <ostream>
#include <stdexcept>
#include <tuple>
#include <vector>

#include "capture_builder.hpp"
#include "cpm/codec.hpp"
#include "cpm/reference/generation.hpp"
#include "cpm/view.hpp"
#include "scene.hpp"

namespace ct = cpm::conform::test;
using cpm::conform::Verdict;
using cpm::reference::GenerationService;

namespace {

struct RunSpec {
  int version = 2;
  cpm::reference::StationKind kind = cpm::reference::StationKind::rsu;
  std::int64_t period_ms = 100;  ///< T_GenCpm: one generation event every period
  double seconds = 30;
  std::size_t max_size = 1100;
  int extra = 0;
};

// The service over `seconds` of the scene, an event every period_ms (the vehicle on its loop);
// capture time = generation time + 2 ms. The GN source's station type is the sender's.
std::vector<ct::Tx> run(const RunSpec& p) {
  cpm::reference::StationConfig c;
  c.version = p.version;
  c.kind = p.kind;
  c.station_id = 77;
  c.latitude_deg = 48.137, c.longitude_deg = 11.575;
  c.max_size = p.max_size;
  GenerationService g(c);
  const bool vehicle = p.kind == cpm::reference::StationKind::vehicle;
  cpm::capture::FrameSpec spec;
  spec.source.station_type = vehicle ? 5 : 15;
  spec.lifetime_ms = 1000;
  const std::int64_t t0 = ct::its_ms(1767225600.0);
  std::vector<ct::Tx> out;
  for (std::int64_t k = 0; static_cast<double>(k * p.period_ms) < p.seconds * 1000; ++k) {
    const std::int64_t now = t0 + p.period_ms * k;
    const double t = static_cast<double>(k * p.period_ms) / 1000;
    auto objs = cpm::reference::test::scene(t, p.version, p.extra);
    const auto ego = cpm::reference::test::ego(t);
    for (auto& b : g.generate(now, objs, vehicle ? &ego : nullptr))
      out.push_back({ct::unix_s(now) + 0.002, b, spec, false});
  }
  return out;
}

// The RSU at 10 Hz.
std::vector<ct::Tx> run(int version, double seconds, std::size_t max_size = 1100, int extra = 0) {
  return run({.version = version, .seconds = seconds, .max_size = max_size, .extra = extra});
}

void expect_no_fail_no_warn(const cpm::conform::Report& r) {
  for (auto& v : r.verdicts)
    EXPECT_TRUE(v.verdict == Verdict::Pass || v.verdict == Verdict::Inconc)
        << v.id << " " << to_string(v.verdict) << ": " << v.evidence;
}

}  // namespace

class Generation : public ::testing::TestWithParam<int> {};

TEST_P(Generation, OutputPassesCpmConformWithoutFailOrWarn) {
  auto txs = run(GetParam(), 30);
  auto r = ct::judge(txs);
  ASSERT_EQ(r.stations.size(), 1u) << ct::dump(r);
  expect_no_fail_no_warn(r);
  // the rules were exercised, not skipped
  for (const char* tp : {"TIM-001", "TIM-002", "CAD-001", "CAD-002", "OBJ-001", "OBJ-002", "OBJ-003", "OBJ-004"}) {
    auto* l = ct::line(r, "CPM" + std::to_string(GetParam()) + "-" + tp);
    ASSERT_NE(l, nullptr) << tp;
    EXPECT_EQ(l->verdict, Verdict::Pass) << tp << ": " << l->evidence;
  }
}

TEST_P(Generation, SegmentsToTheSizeLimitAndStillPasses) {
  auto txs = run(GetParam(), 5, 300, 40);
  for (auto& t : txs) EXPECT_LE(t.payload.size(), 300u);
  auto r = ct::judge(txs, {.max_size = 300});
  ASSERT_EQ(r.stations.size(), 1u);
  EXPECT_GT(r.stations[0].segmented_events, 0u) << ct::dump(r);
  expect_no_fail_no_warn(r);
  for (const char* tp : {"SEG-001", "SEG-002", "SEG-003", "SEG-004"}) {
    auto* l = ct::line(r, "CPM" + std::to_string(GetParam()) + "-" + tp);
    ASSERT_NE(l, nullptr);
    EXPECT_EQ(l->verdict, Verdict::Pass) << tp << ": " << l->evidence;
  }
}

TEST_P(Generation, IncludesObjectsByTheRules) {
  auto txs = run(GetParam(), 3);
  // Count inclusions per object id over 3 s (30 events).
  std::map<int, int> n;
  int with_sensors = 0;
  for (auto& t : txs) {
    auto d = cpm::decode(t.payload);
    ASSERT_TRUE(d);
    auto v = cpm::view(*d.message);
    with_sensors += !v.sensors.empty();
    for (auto& o : v.objects) ++n[*o.id];
  }
  EXPECT_EQ(with_sensors, 3);  // t = 0, 1, 2 s
  EXPECT_EQ(n[2], 3);          // parked: every T_GenCpmMax
  EXPECT_EQ(n[1], 6);          // 10 m/s: every 0.5 s (moved > 4 m)
  EXPECT_EQ(n[4], 6);          // pedestrian: Type-A every 500 ms
  EXPECT_GT(n[3], 3);          // turning bus: its direction changes 1 degree per event
}

// The inclusion rule reads the class the message carries: a short name the physical input takes
// ("pedestrian", "bicyclist") follows the rule of the class it names. Parked objects: Type-A
// ones go every 500 ms with the group, Type-B ones every T_GenCpmMax.
TEST_P(Generation, ShortClassNamesFollowTheRuleOfTheirClass) {
  struct Case {
    const char* name;
    bool type_a;
  };
  const std::vector<Case> cases = GetParam() == 1 ? std::vector<Case>{{"pedestrian", true},
                                                                      {"cyclist", true},
                                                                      {"personGroup", true},
                                                                      {"passengerCar", false},
                                                                      {"moped", false}}
                                                  : std::vector<Case>{{"pedestrian", true},
                                                                      {"bicyclist", true},
                                                                      {"road-worker", true},
                                                                      {"passengerCar", false},
                                                                      {"moped", false}};
  cpm::reference::StationConfig c;
  c.version = GetParam();
  GenerationService g(c);
  std::vector<cpm::reference::PerceivedObject> objs;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    cpm::reference::PerceivedObject o;
    o.id = static_cast<std::int64_t>(i + 1), o.x_m = 10.0 * static_cast<double>(i), o.class_name = cases[i].name;
    objs.push_back(o);
  }
  std::map<int, int> n;
  const std::int64_t t0 = ct::its_ms(1767225600.0);
  for (int k = 0; k < 30; ++k)
    for (auto& b : g.generate(t0 + 100 * k, objs)) {
      auto d = cpm::decode(b);
      ASSERT_TRUE(d);
      for (auto& o : cpm::view(*d.message).objects) ++n[*o.id];
    }
  for (std::size_t i = 0; i < cases.size(); ++i)
    EXPECT_EQ(n[static_cast<int>(i + 1)], cases[i].type_a ? 6 : 3) << cases[i].name;
}

INSTANTIATE_TEST_SUITE_P(Versions, Generation, ::testing::Values(1, 2),
                         [](auto& i) { return "v" + std::to_string(i.param); });

// Versions x sender x T_GenCpm: every combination passes the whole catalogue. The vehicle turns
// through the scene, so v1's relative velocities and frame rotation are exercised.
namespace cpm::reference {
// gtest names the kind in a failing parameter's message.
inline void PrintTo(StationKind k, std::ostream* os) { *os << (k == StationKind::rsu ? "rsu" : "vehicle"); }
}  // namespace cpm::reference

using Sender = std::tuple<int, cpm::reference::StationKind, std::int64_t>;
class GenerationSender : public ::testing::TestWithParam<Sender> {};

TEST_P(GenerationSender, OutputPassesCpmConformWithoutFailOrWarn) {
  auto [version, kind, period] = GetParam();
  auto txs = run({.version = version, .kind = kind, .period_ms = period});
  ASSERT_FALSE(txs.empty());
  const bool vehicle = kind == cpm::reference::StationKind::vehicle;
  for (auto& t : txs) {
    auto d = cpm::decode(t.payload);
    ASSERT_TRUE(d);
    auto v = cpm::view(*d.message);
    EXPECT_EQ(v.heading_deg.has_value(), vehicle);  // the originating vehicle container
    if (version == 1) EXPECT_EQ(v.station_type, vehicle ? 5 : 15);
  }
  auto r = ct::judge(txs);
  ASSERT_EQ(r.stations.size(), 1u) << ct::dump(r);
  expect_no_fail_no_warn(r);
  for (const char* tp : {"TIM-001", "CAD-001", "OBJ-002", "OBJ-004"}) {
    auto* l = ct::line(r, "CPM" + std::to_string(version) + "-" + tp);
    ASSERT_NE(l, nullptr) << tp;
    EXPECT_EQ(l->verdict, Verdict::Pass) << tp << ": " << l->evidence;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Generation, GenerationSender,
    ::testing::Combine(::testing::Values(1, 2),
                       ::testing::Values(cpm::reference::StationKind::rsu, cpm::reference::StationKind::vehicle),
                       ::testing::Values(std::int64_t{100}, std::int64_t{500}, std::int64_t{1000})),
    [](auto& i) {
      return "v" + std::to_string(std::get<0>(i.param)) +
             (std::get<1>(i.param) == cpm::reference::StationKind::rsu ? "_rsu_" : "_vehicle_") +
             std::to_string(std::get<2>(i.param)) + "ms";
    });

namespace {

// One v1/v2 vehicle message of objects around an ego heading East at 12 m/s, read back.
cpm::PerceptionView vehicle_view(int version, const std::vector<cpm::reference::PerceivedObject>& objs) {
  cpm::reference::StationConfig c;
  c.version = version;
  c.kind = cpm::reference::StationKind::vehicle;
  c.latitude_deg = 48.137, c.longitude_deg = 11.575;
  c.sensors.clear();
  GenerationService g(c);
  cpm::reference::EgoState ego{.east_m = 100, .north_m = 50, .heading_deg = 90, .speed_mps = 12};
  auto out = g.generate(ct::its_ms(1767225600.0), objs, &ego);
  EXPECT_EQ(out.size(), 1u);
  auto d = cpm::decode(out.at(0));
  EXPECT_TRUE(d);
  return cpm::view(*d.message);
}

std::vector<cpm::reference::PerceivedObject> alongside_and_parked() {
  cpm::reference::PerceivedObject ahead, left;
  ahead.id = 1, ahead.x_m = 110, ahead.y_m = 50, ahead.vx_mps = 12;  // 10 m ahead, same velocity
  left.id = 2, left.x_m = 100, left.y_m = 55;                        // 5 m to the left (North), parked
  return {ahead, left};
}

}  // namespace

// v1: the vehicle's frame (x forward, y left) and velocities relative to the vehicle.
TEST(GenerationVehicle, V1CarriesVehicleFramePositionsAndRelativeVelocities) {
  auto v = vehicle_view(1, alongside_and_parked());
  ASSERT_EQ(v.objects.size(), 2u);
  ASSERT_TRUE(v.heading_deg);
  EXPECT_NEAR(v.heading_deg->value, 90, 0.05);
  EXPECT_EQ(v.station_type, 5);
  auto& a = v.objects[0];
  EXPECT_NEAR(a.x_m->value, 10, 0.01);
  EXPECT_NEAR(a.y_m->value, 0, 0.01);
  EXPECT_NEAR(a.vx_mps->value, 0, 0.01);
  EXPECT_NEAR(a.vy_mps->value, 0, 0.01);
  auto& b = v.objects[1];
  EXPECT_NEAR(b.x_m->value, 0, 0.01);
  EXPECT_NEAR(b.y_m->value, 5, 0.01);
  EXPECT_NEAR(b.vx_mps->value, -12, 0.01);  // a parked car goes backwards past the vehicle
  EXPECT_NEAR(b.vy_mps->value, 0, 0.01);
  // The reference position is the ego position: 100 m East, 50 m North of the origin.
  const double m_per_deg = 6378137.0 * std::numbers::pi / 180;
  EXPECT_NEAR((*v.reference_position.latitude_deg - 48.137) * m_per_deg, 50, 0.02);
  EXPECT_NEAR((*v.reference_position.longitude_deg - 11.575) * m_per_deg * std::cos(48.137 * std::numbers::pi / 180),
              100, 0.02);
}

// v2: East/North relative to the ego position, velocities over ground.
TEST(GenerationVehicle, V2CarriesEastNorthOffsetsAndGroundVelocities) {
  auto v = vehicle_view(2, alongside_and_parked());
  ASSERT_EQ(v.objects.size(), 2u);
  ASSERT_TRUE(v.heading_deg);
  EXPECT_NEAR(v.heading_deg->value, 90, 0.05);
  auto& a = v.objects[0];
  EXPECT_NEAR(a.x_m->value, 10, 0.01);
  EXPECT_NEAR(a.y_m->value, 0, 0.01);
  EXPECT_NEAR(a.vx_mps->value, 12, 0.01);
  EXPECT_NEAR(a.vy_mps->value, 0, 0.01);
  auto& b = v.objects[1];
  EXPECT_NEAR(b.x_m->value, 0, 0.01);
  EXPECT_NEAR(b.y_m->value, 5, 0.01);
  EXPECT_NEAR(b.vx_mps->value, 0, 0.01);
}

// The inclusion rules see the ground: a parked car is not re-sent as the vehicle passes it
// (its relative position and velocity change every event), only every T_GenCpmMax.
TEST(GenerationVehicle, InclusionRulesUseAbsolutePositionsAndGroundVelocities) {
  for (int version : {1, 2}) {
    cpm::reference::StationConfig c;
    c.version = version;
    c.kind = cpm::reference::StationKind::vehicle;
    GenerationService g(c);
    cpm::reference::PerceivedObject parked;
    parked.id = 1, parked.x_m = 50, parked.y_m = 5;
    const std::vector<cpm::reference::PerceivedObject> objs{parked};
    int n = 0;
    const std::int64_t t0 = ct::its_ms(1767225600.0);
    for (int k = 0; k < 30; ++k) {
      auto ego = cpm::reference::test::ego(0.1 * k);
      for (auto& b : g.generate(t0 + 100 * k, objs, &ego)) {
        auto d = cpm::decode(b);
        ASSERT_TRUE(d);
        n += static_cast<int>(cpm::view(*d.message).objects.size());
      }
    }
    EXPECT_EQ(n, 3) << "v" << version;  // t = 0, 1, 2 s
  }
}

TEST(GenerationVehicle, EgoStateMustFitTheStationKind) {
  cpm::reference::StationConfig c;
  GenerationService rsu(c);
  cpm::reference::EgoState ego;
  EXPECT_THROW(rsu.generate(0, {}, &ego), std::runtime_error);
  c.kind = cpm::reference::StationKind::vehicle;
  GenerationService car(c);
  EXPECT_THROW(car.generate(0, {}), std::runtime_error);
  ego.speed_mps = -1;
  EXPECT_THROW(car.generate(0, {}, &ego), std::runtime_error);
}

// What a receiver (and the judge once it adds the sender's velocity) rebuilds from each message
// alone, the heading and speed as sent: every object's ground position and velocity, v1 and v2,
// along the whole loop. Tolerances: 0.1 deg heading rounding at up to ~150 m and 12 m/s.
TEST(GenerationVehicle, MessagesGiveBackGroundPositionsAndVelocities) {
  for (int version : {1, 2}) {
    auto txs = run({.version = version, .kind = cpm::reference::StationKind::vehicle});
    const double t0 = ct::unix_s(ct::its_ms(1767225600.0));
    const double m_per_deg = 6378137.0 * std::numbers::pi / 180, coslat = std::cos(48.137 * std::numbers::pi / 180);
    int checked = 0;
    for (auto& tx : txs) {
      const double t = std::round((tx.time_s - 0.002 - t0) * 10) / 10;
      auto d = cpm::decode(tx.payload);
      ASSERT_TRUE(d);
      auto v = cpm::view(*d.message);
      ASSERT_TRUE(v.heading_deg);
      const double e0 = (*v.reference_position.longitude_deg - 11.575) * m_per_deg * coslat;
      const double n0 = (*v.reference_position.latitude_deg - 48.137) * m_per_deg;
      double c = 1, s = 0, ve = 0, vn = 0;  // v2: East/North already, ground velocities
      if (version == 1) {
        const double h = v.heading_deg->value * std::numbers::pi / 180;
        c = std::sin(h), s = std::cos(h);  // forward = (sin h, cos h), as facts.cpp
        auto& p = std::get<cpm::v1::CPM>(*d.message).cpm.cpmParameters;
        const double speed =
            static_cast<double>(
                std::get<cpm::v1::OriginatingVehicleContainer>(*p.stationDataContainer).speed.speedValue) /
            100;
        ve = speed * c, vn = speed * s;
      }
      auto rot = [&](double x, double y) { return std::pair{x * c - y * s, x * s + y * c}; };
      for (auto& o : v.objects) {
        auto truth = cpm::reference::test::scene(t, version);
        auto it = std::find_if(truth.begin(), truth.end(), [&](auto& g) { return g.id == *o.id; });
        ASSERT_NE(it, truth.end());
        auto [e, n] = rot(o.x_m->value, o.y_m->value);
        auto [vx, vy] = rot(o.vx_mps->value, o.vy_mps->value);
        EXPECT_NEAR(e0 + e, it->x_m, 0.3) << "v" << version << " t " << t << " object " << it->id;
        EXPECT_NEAR(n0 + n, it->y_m, 0.3) << "v" << version << " t " << t << " object " << it->id;
        EXPECT_NEAR(vx + ve, it->vx_mps, 0.05) << "v" << version << " t " << t << " object " << it->id;
        EXPECT_NEAR(vy + vn, it->vy_mps, 0.05) << "v" << version << " t " << t << " object " << it->id;
        ++checked;
      }
    }
    EXPECT_GT(checked, 100) << "v" << version;
  }
}
