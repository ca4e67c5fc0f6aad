// facts_of reads the decoded model directly; these tests hold it to what the judge read before,
// through cpm::view() (the SI view): the same value for every fact, on random messages of both
// versions, and a sensor fingerprint that changes exactly when the view's sensors do.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <map>
#include <numbers>
#include <random>

#include "../src/facts.hpp"
#include "cpm/de.hpp"
#include "cpm/rules.hpp"
#include "cpm/testkit/random_message.hpp"
#include "cpm/view.hpp"

namespace cpm::conform {
namespace {

// The facts of the objects and the position as the judge derived them from cpm::view().
struct ViewFacts {
  std::optional<double> latitude_deg, longitude_deg;
  std::vector<ObjectFacts> objects;
};

ViewFacts from_view(const Message& m) {
  const PerceptionView v = view(m);
  ViewFacts out;
  out.latitude_deg = v.reference_position.latitude_deg;
  out.longitude_deg = v.reference_position.longitude_deg;
  // v1 vehicle: its frame rotated by its heading, its speed added to the relative velocities
  bool vehicle_v1 = false;
  std::optional<double> own_speed;
  if (const auto* a = std::get_if<v1::CPM>(&m)) {
    const auto& p = a->cpm.cpmParameters;
    if (p.stationDataContainer)
      if (const auto* veh = std::get_if<v1::OriginatingVehicleContainer>(&*p.stationDataContainer)) {
        vehicle_v1 = true;
        if (de::v1::kSpeed.regular(veh->speed.speedValue)) {
          own_speed = de::v1::kSpeed.si_of(veh->speed.speedValue);
          if (veh->driveDirection == v1::DriveDirection::backward) own_speed = -*own_speed;
        }
      }
  }
  double c = 1, s = 0;
  bool can_place = true;
  if (vehicle_v1) {
    if (v.heading_deg) {
      double h = v.heading_deg->value * std::numbers::pi / 180;
      c = std::sin(h), s = std::cos(h);
    } else {
      can_place = false;
    }
  }
  auto rot = [&](double x, double y) { return std::pair{x * c - y * s, x * s + y * c}; };
  const bool can_move = can_place && (!vehicle_v1 || own_speed);
  const double own_e = vehicle_v1 && own_speed ? *own_speed * c : 0.0;
  const double own_n = vehicle_v1 && own_speed ? *own_speed * s : 0.0;
  for (const auto& o : v.objects) {
    ObjectFacts of;
    if (o.id) of.id = *o.id;
    const bool xy = o.x_m && o.y_m && !o.x_m->value_out_of_range && !o.y_m->value_out_of_range;
    if (xy) of.x_m = o.x_m->value, of.y_m = o.y_m->value;
    if (can_place && xy) {
      auto [e, n] = rot(o.x_m->value, o.y_m->value);
      of.east_m = e, of.north_m = n;
    }
    if (can_move && o.vx_mps && o.vy_mps && !o.vx_mps->value_out_of_range && !o.vy_mps->value_out_of_range) {
      auto [ve, vn] = rot(o.vx_mps->value, o.vy_mps->value);
      ve += own_e, vn += own_n;
      of.speed_mps = std::hypot(ve, vn);
      of.direction_deg = std::atan2(vn, ve) * 180 / std::numbers::pi;
    }
    of.type_a = rules::type_a(o);
    if (o.age_s) of.age_ms = *o.age_s * 1000;
    of.sensor_ids.assign(o.sensor_ids.begin(), o.sensor_ids.end());
    out.objects.push_back(std::move(of));
  }
  return out;
}

// What the fingerprint stands for: the view's sensors.
using SensorKey = std::vector<std::tuple<int, int, std::string, std::optional<double>, std::optional<double>>>;
SensorKey sensors_of(const Message& m) {
  SensorKey k;
  for (const auto& s : view(m).sensors) k.emplace_back(s.id, s.type, s.area_kind, s.range_m, s.region_confidence);
  return k;
}

// `raw`: also the DEs as sent (which the view does not give).
void expect_same_objects(const std::vector<ObjectFacts>& got, const std::vector<ObjectFacts>& want,
                         const std::string& where, bool raw = false) {
  ASSERT_EQ(got.size(), want.size()) << where;
  for (std::size_t i = 0; i < got.size(); ++i) {
    const auto& g = got[i];
    const auto& w = want[i];
    SCOPED_TRACE(where + " object " + std::to_string(i));
    EXPECT_EQ(g.id, w.id);
    EXPECT_EQ(g.x_m, w.x_m);
    EXPECT_EQ(g.y_m, w.y_m);
    EXPECT_EQ(g.east_m, w.east_m);
    EXPECT_EQ(g.north_m, w.north_m);
    EXPECT_EQ(g.speed_mps, w.speed_mps);
    EXPECT_EQ(g.direction_deg, w.direction_deg);
    EXPECT_EQ(g.type_a, w.type_a);
    EXPECT_EQ(g.age_ms, w.age_ms);
    EXPECT_EQ(g.sensor_ids, w.sensor_ids);
    if (raw) {
      EXPECT_EQ(g.measurement_raw, w.measurement_raw);
      EXPECT_EQ(g.age_raw, w.age_raw);
      EXPECT_EQ(g.age_at_cap, w.age_at_cap);
      EXPECT_EQ(g.quality_raw, w.quality_raw);
    }
  }
}

class FactsAgainstView : public ::testing::TestWithParam<int> {};

TEST_P(FactsAgainstView, RandomMessagesGiveTheViewsFacts) {
  const int version = GetParam();
  std::mt19937_64 rng(20261224 + version);
  testkit::GenConfig cfg;
  cfg.max_list = 8;
  MessageFacts reused;  // one for all, as the judge keeps it: what one message left must not leak
  std::map<SensorKey, std::uint64_t> fingerprint_of;
  std::map<std::uint64_t, SensorKey> key_of;
  for (int i = 0; i < 3000; ++i) {
    cfg.cdd4 = version == 2 && i % 2 == 1;
    const Message m = testkit::random_message(rng, version, cfg);
    const std::string where = "message " + std::to_string(i);
    facts_of(m, reused);
    const ViewFacts want = from_view(m);
    EXPECT_EQ(reused.latitude_deg, want.latitude_deg) << where;
    EXPECT_EQ(reused.longitude_deg, want.longitude_deg) << where;
    expect_same_objects(reused.objects, want.objects, where);
    // a fresh MessageFacts agrees with the reused one
    const MessageFacts fresh = facts_of(m);
    expect_same_objects(fresh.objects, reused.objects, where + " (fresh)", true);
    EXPECT_EQ(fresh.sensor_fingerprint, reused.sensor_fingerprint) << where;
    EXPECT_EQ(fresh.regions.size(), reused.regions.size()) << where;
    EXPECT_EQ(fresh.free_space_sensor_ids, reused.free_space_sensor_ids) << where;
    for (std::size_t k = 0; k < fresh.regions.size() && k < reused.regions.size(); ++k) {
      EXPECT_EQ(fresh.regions[k].sensor_ids, reused.regions[k].sensor_ids) << where;
      EXPECT_EQ(fresh.regions[k].object_ids, reused.regions[k].object_ids) << where;
      EXPECT_EQ(fresh.regions[k].area.has_value(), reused.regions[k].area.has_value()) << where;
    }
    // the fingerprint and the view's sensors determine each other
    const SensorKey key = sensors_of(m);
    auto f = fingerprint_of.emplace(key, reused.sensor_fingerprint).first;
    EXPECT_EQ(f->second, reused.sensor_fingerprint) << where;
    auto k = key_of.emplace(reused.sensor_fingerprint, key).first;
    EXPECT_TRUE(k->second == key) << where << ": two sensor informations with one fingerprint";
  }
  // (the messages differ: the bijection above compared many fingerprints)
  EXPECT_GT(fingerprint_of.size(), 100u);
}

INSTANTIATE_TEST_SUITE_P(Versions, FactsAgainstView, ::testing::Values(1, 2));

TEST(Facts, FingerprintFollowsWhatTheViewSaysOfTheSensors) {
  std::mt19937_64 rng(7);
  for (int tries = 0; tries < 200; ++tries) {
    auto m = std::get<v2::CollectivePerceptionMessage>(testkit::random_message(rng, 2));
    v2::SensorInformationContainer* sic = nullptr;
    for (auto& c : m.payload.cpmContainers)
      if (auto* s = std::get_if<v2::SensorInformationContainer>(&c.containerData)) sic = s;
    if (!sic || sic->empty()) continue;
    const auto before = facts_of(Message{m}).sensor_fingerprint;
    auto same = m;
    for (auto& c : same.payload.cpmContainers)
      if (auto* s = std::get_if<v2::SensorInformationContainer>(&c.containerData))
        for (auto& x : *s) x.shadowingApplies = !x.shadowingApplies;  // not in the view
    EXPECT_EQ(facts_of(Message{same}).sensor_fingerprint, before);
    auto other = m;
    for (auto& c : other.payload.cpmContainers)
      if (auto* s = std::get_if<v2::SensorInformationContainer>(&c.containerData))
        (*s)[0].sensorId = ((*s)[0].sensorId + 1) % 256;
    EXPECT_NE(facts_of(Message{other}).sensor_fingerprint, before);
    auto shape = m;
    for (auto& c : shape.payload.cpmContainers)
      if (auto* s = std::get_if<v2::SensorInformationContainer>(&c.containerData)) {
        auto& x = (*s)[0];
        x.perceptionRegionShape =
            x.perceptionRegionShape ? std::nullopt : std::optional<v2::Shape>(v2::CircularShape{});
      }
    EXPECT_NE(facts_of(Message{shape}).sensor_fingerprint, before);
    return;
  }
  FAIL() << "no random message with sensor information";
}

TEST(Facts, AnEmptiedFactsHoldsNoMessage) {
  std::mt19937_64 rng(11);
  MessageFacts f;
  for (int i = 0; i < 50; ++i) facts_of(testkit::random_message(rng, 1 + i % 2), f);
  clear_facts(f);
  EXPECT_EQ(f.version, 0);
  EXPECT_TRUE(f.objects.empty());
  EXPECT_TRUE(f.regions.empty());
  EXPECT_TRUE(f.sensor_ids.empty());
  EXPECT_TRUE(f.container_ids.empty());
  EXPECT_TRUE(f.free_space.empty());
  EXPECT_FALSE(f.latitude_deg || f.segment || f.station_type || f.rate_min_hz);
}

}  // namespace
}  // namespace cpm::conform
