#include <gtest/gtest.h>

#include <map>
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

// The service at 10 Hz over `seconds` of the scene; capture time = generation time + 2 ms.
std::vector<ct::Tx> run(int version, double seconds, std::size_t max_size = 1100, int extra = 0) {
  cpm::reference::StationConfig c;
  c.version = version;
  c.station_id = 77;
  c.latitude_deg = 48.137, c.longitude_deg = 11.575;
  c.max_size = max_size;
  GenerationService g(c);
  const std::int64_t t0 = ct::its_ms(1767225600.0);
  std::vector<ct::Tx> out;
  for (int k = 0; k * 0.1 < seconds; ++k) {
    std::int64_t now = t0 + 100 * k;
    auto objs = cpm::reference::test::scene(0.1 * k, version, extra);
    for (auto& b : g.generate(now, objs)) out.push_back({ct::unix_s(now) + 0.002, b, {}, false});
  }
  return out;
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
