// v1 <-> v2 translation (cpm/translate.hpp): round trips keep every value both
// versions carry within the coarser DE's resolution, and what is reported as
// dropped is exactly what the target lacks.
#include "cpm/translate.hpp"

#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <random>
#include <regex>
#include <set>

#include "cpm/physical.hpp"
#include "cpm/testkit/files.hpp"
#include "cpm/testkit/random_message.hpp"
#include "cpm/view.hpp"
#include "offset_point.hpp"

namespace {

using cpm::translate::Loss;
using cpm::translate::translate;

constexpr std::int64_t kTime = 631152000250;  // a TimestampIts (2024)

std::string losses_text(const std::vector<Loss>& l) {
  std::string s;
  for (auto& x : l) s += x.to_string() + "\n";
  return s;
}

// The views of two messages agree on every value both carry, within `tol` per unit.
void expect_same_view(const cpm::PerceptionView& a, const cpm::PerceptionView& b, double units) {
  ASSERT_EQ(a.objects.size(), b.objects.size());
  ASSERT_EQ(a.sensors.size(), b.sensors.size());
  EXPECT_EQ(a.station_id, b.station_id);
  EXPECT_EQ(a.reference_time_s, b.reference_time_s);
  EXPECT_EQ(a.reference_position.latitude_deg, b.reference_position.latitude_deg);
  EXPECT_EQ(a.reference_position.longitude_deg, b.reference_position.longitude_deg);
  auto near = [&](const std::optional<cpm::Measured>& x, const std::optional<cpm::Measured>& y, double unit,
                  double conf_unit, const std::string& what) {
    ASSERT_EQ(x.has_value(), y.has_value()) << what;
    if (!x) return;
    EXPECT_NEAR(x->value, y->value, units * unit + 1e-9) << what;
    ASSERT_EQ(x->conf95.has_value(), y->conf95.has_value()) << what;
    if (x->conf95 && std::isfinite(*x->conf95)) {
      EXPECT_NEAR(*x->conf95, *y->conf95, units * conf_unit + 1e-9) << what;
    }
    if (x->conf95 && !std::isfinite(*x->conf95)) {
      EXPECT_FALSE(std::isfinite(*y->conf95)) << what;
    }
  };
  near(a.heading_deg, b.heading_deg, 0.1, 0.1, "heading");
  for (std::size_t i = 0; i < a.objects.size(); ++i) {
    const auto& x = a.objects[i];
    const auto& y = b.objects[i];
    std::string w = "object " + std::to_string(i) + " ";
    EXPECT_EQ(x.id, y.id) << w;
    EXPECT_NEAR(x.measurement_time_offset_s, y.measurement_time_offset_s, 1e-9) << w;
    EXPECT_EQ(x.age_s.has_value(), y.age_s.has_value()) << w;
    near(x.x_m, y.x_m, 0.01, 0.01, w + "x");
    near(x.y_m, y.y_m, 0.01, 0.01, w + "y");
    near(x.z_m, y.z_m, 0.01, 0.01, w + "z");
    near(x.vx_mps, y.vx_mps, 0.01, 0.01, w + "vx");
    near(x.vy_mps, y.vy_mps, 0.01, 0.01, w + "vy");
    near(x.ax_mps2, y.ax_mps2, 0.1, 0.1, w + "ax");
    near(x.yaw_deg, y.yaw_deg, 0.1, 0.1, w + "yaw");
    near(x.size_x_m, y.size_x_m, 0.1, 0.1, w + "size_x");
    near(x.size_y_m, y.size_y_m, 0.1, 0.1, w + "size_y");
    EXPECT_EQ(x.classes.size(), y.classes.size()) << w;
    for (std::size_t k = 0; k < std::min(x.classes.size(), y.classes.size()); ++k)
      EXPECT_EQ(x.classes[k].name, y.classes[k].name) << w;
    EXPECT_EQ(x.sensor_ids, y.sensor_ids) << w;
  }
  for (std::size_t i = 0; i < a.sensors.size(); ++i) {
    EXPECT_EQ(a.sensors[i].id, b.sensors[i].id);
    EXPECT_EQ(a.sensors[i].type_name, b.sensors[i].type_name);
    EXPECT_EQ(a.sensors[i].range_m.has_value(), b.sensors[i].range_m.has_value());
    if (a.sensors[i].range_m) {
      EXPECT_NEAR(*a.sensors[i].range_m, *b.sensors[i].range_m, 1e-9);
    }
  }
}

cpm::Message decode_file(const std::string& name) {
  auto bytes = cpm::testkit::interop(name);
  auto r = cpm::decode(bytes);
  EXPECT_TRUE(r) << name;
  return *r.message;
}

// ------------------------------------------------ other encoders' CPMs --

TEST(Translate, InteropV1ThroughV2AndBack) {
  for (const char* f : {"erlang-checked-v1-2objects.uper", "vanetza_cpm_v1_one_object.uper",
                        "vanetza_cpm_v1_plain.uper", "tshark-checked-v1-empty.uper"}) {
    SCOPED_TRACE(f);
    auto m1 = decode_file(f);
    auto to2 = translate(m1, {.to_version = 2, .timestamp_ms = kTime});
    ASSERT_TRUE(to2.message) << (to2.error ? to2.error->to_string() : "");
    auto enc = cpm::encode(*to2.message);
    ASSERT_TRUE(enc) << enc.error->to_string();
    auto back = translate(*to2.message, {.to_version = 1, .timestamp_ms = kTime});
    ASSERT_TRUE(back.message);
    // What was not dropped on the way to v2 comes back.
    if (to2.losses.empty()) expect_same_view(cpm::view(m1), cpm::view(*back.message), 2);
    // Each loss names a member of the source.
    for (auto& l : to2.losses)
      EXPECT_EQ(l.path.rfind("cpm.", 0) == 0 || l.path.rfind("header", 0) == 0, true) << l.path;
  }
}

TEST(Translate, V1VehicleObjectsAreRotatedIntoEastNorth) {
  auto m1 = decode_file("erlang-checked-v1-2objects.uper");
  auto v1 = cpm::view(m1);
  ASSERT_TRUE(v1.heading_deg);
  ASSERT_FALSE(v1.objects.empty());
  auto to2 = translate(m1, {.to_version = 2, .timestamp_ms = kTime});
  ASSERT_TRUE(to2.message);
  auto v2 = cpm::view(*to2.message);
  ASSERT_EQ(v2.objects.size(), v1.objects.size());
  double th = (90.0 - v1.heading_deg->value) * 3.14159265358979 / 180.0;
  const auto& a = v1.objects[0];
  const auto& b = v2.objects[0];
  EXPECT_NEAR(b.x_m->value, std::cos(th) * a.x_m->value - std::sin(th) * a.y_m->value, 0.011);
  EXPECT_NEAR(b.y_m->value, std::sin(th) * a.x_m->value + std::cos(th) * a.y_m->value, 0.011);
}

TEST(Translate, V1ToV2NeedsTheAbsoluteTime) {
  auto r = translate(decode_file("vanetza_cpm_v1_plain.uper"), {.to_version = 2});
  ASSERT_TRUE(r.error);
  EXPECT_FALSE(r.message);
  EXPECT_EQ(r.error->path, "cpm.generationDeltaTime");
}

TEST(Translate, V1StationTypeHasNoV2CounterpartUnlessTheFrameCarriesIt) {
  auto m1 = decode_file("tshark-checked-v1-empty.uper");  // stationType 5
  auto bare = translate(m1, {.to_version = 2, .timestamp_ms = kTime});
  ASSERT_TRUE(bare.message) << bare.error->to_string();
  ASSERT_EQ(bare.losses.size(), 1u) << losses_text(bare.losses);
  EXPECT_EQ(bare.losses[0].path, "cpm.cpmParameters.managementContainer.stationType");
  EXPECT_EQ(bare.losses[0].kind, Loss::Kind::dropped);
  auto framed = translate(m1, {.to_version = 2, .timestamp_ms = kTime, .gn_station_type = 5});
  EXPECT_TRUE(framed.losses.empty()) << losses_text(framed.losses);
}

TEST(Translate, V2OnlyMembersAreReportedWithTheirPaths) {
  cpm::physical::v2::Cpm c;
  c.station_id = 7;
  c.timestamp_ms = kTime;
  c.reference_position = {.latitude_deg = 48.1, .longitude_deg = 11.5};
  c.originating_rsu = cpm::physical::OriginatingRsu{.intersection_id = 3};
  auto& o = c.objects.emplace_back();
  o.id = 4;
  o.position = {.x_m = 3, .y_m = 4, .sigma_m = {0.2, 0.2}};
  o.yaw_rate_deg_per_s = 12;
  auto m = cpm::physical::to_message(c);
  ASSERT_TRUE(m);
  auto r = translate(*m.message, {.to_version = 1, .timestamp_ms = kTime});
  ASSERT_TRUE(r.message);
  bool yaw_rate = false;
  for (auto& l : r.losses)
    if (l.path == "payload.cpmContainers[1].containerData.perceivedObjects[0].zAngularVelocity.value" ||
        l.path.find("zAngularVelocity") != std::string::npos)
      yaw_rate = l.kind == Loss::Kind::dropped;
  EXPECT_TRUE(yaw_rate) << losses_text(r.losses);
  // With the time of the frame, the absolute referenceTime is recovered: nothing else is lost.
  for (auto& l : r.losses) EXPECT_NE(l.path.find("zAngularVelocity"), std::string::npos) << l.to_string();
  auto without_time = translate(*m.message, {.to_version = 1});
  bool time = false;
  for (auto& l : without_time.losses) time |= l.path == "payload.managementContainer.referenceTime";
  EXPECT_TRUE(time) << losses_text(without_time.losses);
}

TEST(Translate, AValueBeyondTheTargetsRangeIsReportedAndItsObjectLeftOut) {
  cpm::physical::v2::Cpm c;
  c.station_id = 7;
  c.timestamp_ms = kTime;
  c.reference_position = {.latitude_deg = 48.1, .longitude_deg = 11.5};
  auto& o = c.objects.emplace_back();
  o.id = 300;  // v1 objectID is 0..255
  o.position = {.x_m = 3, .y_m = 4};
  auto& o2 = c.objects.emplace_back();
  o2.id = 5;
  o2.position = {.x_m = 1, .y_m = 2};
  auto m = cpm::physical::to_message(c);
  ASSERT_TRUE(m);
  auto r = translate(*m.message, {.to_version = 1, .timestamp_ms = kTime});
  ASSERT_TRUE(r.message);
  EXPECT_EQ(cpm::view(*r.message).objects.size(), 1u);
  ASSERT_FALSE(r.losses.empty());
  bool named = false;
  for (auto& l : r.losses)
    named |= l.path.rfind("payload.cpmContainers[0].containerData.perceivedObjects[0]", 0) == 0 &&
             l.message.find("0..255") != std::string::npos;
  EXPECT_TRUE(named) << losses_text(r.losses);
}

TEST(Translate, SameVersionIsUnchanged) {
  auto m1 = decode_file("vanetza_cpm_v1_one_object.uper");
  auto r = translate(m1, {.to_version = 1});
  ASSERT_TRUE(r.message);
  EXPECT_TRUE(r.losses.empty());
  EXPECT_EQ(*r.message, m1);
}

TEST(Translate, EveryClassBothVersionsHaveSurvivesTheRoundTrip) {
  const char* const classes[] = {"vehicle/unknown",
                                 "vehicle/moped",
                                 "vehicle/motorcycle",
                                 "vehicle/passengerCar",
                                 "vehicle/bus",
                                 "vehicle/lightTruck",
                                 "vehicle/heavyTruck",
                                 "vehicle/trailer",
                                 "vehicle/specialVehicles",
                                 "vehicle/tram",
                                 "vehicle/agricultural",
                                 "person/pedestrian",
                                 "person/cyclist",
                                 "person/personInWheelchair",
                                 "person/personOnSkates",
                                 "animal/unknown",
                                 "other/unknown"};
  for (const char* name : classes) {
    SCOPED_TRACE(name);
    cpm::physical::v1::Cpm c;
    c.station_id = 1;
    c.station_type = 15;
    c.timestamp_ms = kTime;
    c.originating_rsu = cpm::physical::OriginatingRsu{.intersection_id = 1};
    auto& o = c.objects.emplace_back();
    o.id = 1;
    o.classes = {{.name = name, .confidence = 0.7}};
    auto m = cpm::physical::to_message(c);
    ASSERT_TRUE(m.message) << m.error->to_string();
    auto to2 = translate(*m.message, {.to_version = 2, .timestamp_ms = kTime});
    ASSERT_TRUE(to2.message);
    EXPECT_TRUE(to2.losses.empty()) << losses_text(to2.losses);
    ASSERT_EQ(cpm::view(*to2.message).objects.at(0).classes.size(), 1u);
    auto back = translate(*to2.message, {.to_version = 1, .timestamp_ms = kTime});
    ASSERT_TRUE(back.message);
    EXPECT_TRUE(back.losses.empty()) << losses_text(back.losses);
    auto v = cpm::view(*back.message);
    ASSERT_EQ(v.objects.at(0).classes.size(), 1u);
    EXPECT_EQ(v.objects[0].classes[0].name, name);
    EXPECT_EQ(v.objects[0].classes[0].confidence, 0.7);
  }
}

// ---------------------------------------------------------- properties --

// A CPM holding only what both versions carry, with values inside both versions' ranges.
struct Common {
  bool vehicle = false;
  double heading = 0;
  std::vector<std::array<double, 8>> objects;  // x, y, vx, vy, sx, sy, yaw, size
  std::vector<int> classes;                    // index into the shared class list
  double range = 50;
};

const char* const kSharedV1[] = {"vehicle/passengerCar", "person/pedestrian", "person/cyclist",
                                 "animal/unknown",       "vehicle/bus",       "vehicle/heavyTruck"};

rc::Gen<Common> gen_common() {
  return rc::gen::exec([] {
    Common c;
    c.vehicle = *rc::gen::arbitrary<bool>();
    c.heading = *rc::gen::inRange(0, 3600) * 0.1;
    int n = *rc::gen::inRange(0, 6);
    for (int i = 0; i < n; ++i) {
      std::array<double, 8> o;
      o[0] = *rc::gen::inRange(-50000, 50000) * 0.01;
      o[1] = *rc::gen::inRange(-50000, 50000) * 0.01;
      o[2] = *rc::gen::inRange(-3000, 3000) * 0.01;
      o[3] = *rc::gen::inRange(-3000, 3000) * 0.01;
      o[4] = *rc::gen::inRange(1, 40) * 0.01;  // sigmas small enough for v1's 1 m DistanceConfidence
      o[5] = *rc::gen::inRange(1, 40) * 0.01;
      o[6] = *rc::gen::inRange(0, 3599) * 0.1;
      o[7] = *rc::gen::inRange(1, 200) * 0.1;
      c.objects.push_back(o);
      c.classes.push_back(*rc::gen::inRange(0, 6));
    }
    c.range = *rc::gen::inRange(1, 4000) * 0.1;
    return c;
  });
}

template <class C>
C make(const Common& k) {
  C c;
  c.station_id = 4242;
  c.timestamp_ms = kTime;
  c.reference_position = {.latitude_deg = 52.5, .longitude_deg = 13.4, .ellipse95 = cpm::physical::Ellipse95{2, 1, 30}};
  if (k.vehicle) {
    c.originating_vehicle.emplace();
    c.originating_vehicle->heading_deg = k.heading;
    c.originating_vehicle->heading_sigma_deg = 0.5;
  } else {
    c.originating_rsu = cpm::physical::OriginatingRsu{.intersection_id = 17};
  }
  if constexpr (std::is_same_v<C, cpm::physical::v1::Cpm>) c.station_type = k.vehicle ? 5 : 15;
  auto& s = c.sensors.emplace_back();
  s.id = 1;
  s.type = *cpm::physical::sensor_type("lidar", std::is_same_v<C, cpm::physical::v1::Cpm> ? 1 : 2);
  s.range_m = k.range;
  s.horizontal_opening_angle_deg = {{10, 120}};
  for (std::size_t i = 0; i < k.objects.size(); ++i) {
    const auto& v = k.objects[i];
    auto& o = c.objects.emplace_back();
    o.id = static_cast<std::int64_t>(i + 1);
    o.position = {.x_m = v[0], .y_m = v[1], .sigma_m = {v[4], v[5]}};
    o.velocity = cpm::physical::Velocity{.x_mps = v[2], .y_mps = v[3], .sigma_mps = {0.1, 0.2}};
    o.yaw_deg = v[6];
    o.yaw_sigma_deg = 1.0;
    o.size_x_m = v[7];
    o.size_x_sigma_m = 0.2;
    std::string name = kSharedV1[k.classes[i]];
    if constexpr (std::is_same_v<C, cpm::physical::v2::Cpm>) {
      // the same classes by their v2 names
      static const char* const v2[] = {
          "vehicle/passengerCar", "vru/pedestrian", "vru/bicyclistAndLightVruVehicle/bicyclist",
          "vru/animal",           "vehicle/bus",    "vehicle/heavyTruck"};
      name = v2[k.classes[i]];
    }
    o.classes = {{.name = name, .confidence = 0.8}};
    o.sensor_ids = {1};
  }
  return c;
}

RC_GTEST_PROP(TranslateProperties, V1ToV2ToV1KeepsWhatBothCarry, ()) {
  auto k = *gen_common();
  auto c = make<cpm::physical::v1::Cpm>(k);
  auto m = cpm::physical::to_message(c);
  RC_ASSERT(m.message.has_value());
  auto to2 = translate(*m.message, {.to_version = 2, .timestamp_ms = kTime, .gn_station_type = k.vehicle ? 5 : 15});
  RC_ASSERT(to2.message.has_value());
  RC_LOG() << losses_text(to2.losses);
  RC_ASSERT(to2.losses.empty());
  RC_ASSERT(cpm::encode(*to2.message).bytes.has_value());
  auto back = translate(*to2.message, {.to_version = 1, .timestamp_ms = kTime, .gn_station_type = k.vehicle ? 5 : 15});
  RC_ASSERT(back.message.has_value());
  RC_LOG() << losses_text(back.losses);
  RC_ASSERT(back.losses.empty());
  // One unit of each DE per translation; a vehicle's rotation adds the rounding of the other component.
  expect_same_view(cpm::view(*m.message), cpm::view(*back.message), k.vehicle ? 4 : 2);
  RC_ASSERT(!::testing::Test::HasFailure());
}

RC_GTEST_PROP(TranslateProperties, V2ToV1ToV2KeepsWhatBothCarry, ()) {
  auto k = *gen_common();
  const std::optional<int> gn = k.vehicle ? 5 : 15;
  // A vehicle's v2 covariances are East/North; v1 holds only those that are diagonal in the vehicle's
  // frame, so the v2 message of a vehicle is the translation of a v1 one (an RSU's is made directly).
  cpm::Message m2;
  if (k.vehicle) {
    auto m1 = cpm::physical::to_message(make<cpm::physical::v1::Cpm>(k));
    RC_ASSERT(m1.message.has_value());
    auto t = translate(*m1.message, {.to_version = 2, .timestamp_ms = kTime, .gn_station_type = gn});
    RC_ASSERT(t.message.has_value());
    m2 = *t.message;
  } else {
    auto m = cpm::physical::to_message(make<cpm::physical::v2::Cpm>(k));
    RC_ASSERT(m.message.has_value());
    m2 = *m.message;
  }
  const cpm::translate::Options o{.to_version = 1, .timestamp_ms = kTime + 1234, .gn_station_type = gn};
  auto to1 = translate(m2, o);
  RC_ASSERT(to1.message.has_value());
  RC_LOG() << losses_text(to1.losses);
  RC_ASSERT(to1.losses.empty());
  auto back = translate(*to1.message, {.to_version = 2, .timestamp_ms = kTime + 1234, .gn_station_type = gn});
  RC_ASSERT(back.message.has_value());
  RC_LOG() << losses_text(back.losses);
  RC_ASSERT(back.losses.empty());
  expect_same_view(cpm::view(m2), cpm::view(*back.message), k.vehicle ? 4 : 2);
  RC_ASSERT(!::testing::Test::HasFailure());
}

// A random valid message of the schema as it is (no additions of a newer one, no values beyond roots).
cpm::Message random_of(int version) {
  cpm::testkit::GenConfig cfg;
  cfg.extension_values = false;
  cfg.unknown_extensions = false;
  cfg.violations = 0;
  std::mt19937_64 rng(*rc::gen::arbitrary<std::uint64_t>());
  return cpm::testkit::random_message(rng, version, cfg);
}

// What v1 lacks of a v2 CPM, by member path: the TS 103 324 / CDD 2.1.1 members TR 103 562 has no
// field for. Everything else, sensor areas, trailers and map positions included, is translated.
const std::regex kV2Only(
    "payload\\.managementContainer\\.(segmentationInfo|messageRateRange).*|"
    ".*\\.(zAngularVelocity|lowerTriangularCorrelationMatrices)(\\..*|\\[.*)?|"
    ".*\\.mapPosition\\.mapReference\\..*|"
    ".*\\.angles\\.(yAngle|xAngle).*|"
    ".*\\.shadowingApplies|.*\\.groupSubClass.*");

// Every member v1 lacks is reported, and nothing else is reported as not translated.
RC_GTEST_PROP(TranslateProperties, WhatV2ToV1DropsIsWhatV1Lacks, ()) {
  auto m = random_of(2);
  const auto& m2 = std::get<cpm::v2::CollectivePerceptionMessage>(m);
  // Perception regions (container 4) are v2's own.
  std::vector<std::string> regions;
  for (std::size_t k = 0; k < m2.payload.cpmContainers.size(); ++k)
    if (std::holds_alternative<cpm::v2::PerceptionRegionContainer>(m2.payload.cpmContainers[k].containerData))
      regions.push_back("payload.cpmContainers[" + std::to_string(k) + "]");
  auto v2_only = [&](const std::string& p) {
    if (std::regex_match(p, kV2Only)) return true;
    for (auto& r : regions)
      if (p.rfind(r, 0) == 0) return true;
    return false;
  };
  auto r = translate(m, {.to_version = 1, .timestamp_ms = m2.payload.managementContainer.referenceTime});
  if (r.error) RC_LOG() << r.error->to_string() << "\n";
  RC_ASSERT(r.message.has_value());
  std::set<std::string> reported;
  for (const auto& l : r.losses) {
    RC_LOG() << l.to_string() << "\n";
    reported.insert(l.path);
    if (l.message.find("not translated") != std::string::npos && !v2_only(l.path)) {
      for (auto& rg : regions) RC_LOG() << "region " << rg << "\n";
      RC_FAIL("reported as not translated, but v1 has it: " + l.to_string());
    }
  }
  // Conversely: each leaf of a member v1 lacks is reported (sensor shapes and values that do not fit
  // are reported as values; they are checked by the other tests).
  cpm::v2::CollectivePerceptionMessage copy = m2;
  std::size_t lacking = 0;
  for (const auto& l : r.losses) lacking += v2_only(l.path);
  if (m2.payload.managementContainer.segmentationInfo) RC_ASSERT(lacking > 0);
  for (auto& rg : regions) {
    bool found = false;
    for (auto& p : reported) found |= p.rfind(rg, 0) == 0;
    RC_ASSERT(found);
  }
  for (std::size_t k = 0; k < m2.payload.cpmContainers.size(); ++k)
    if (const auto* po = std::get_if<cpm::v2::PerceivedObjectContainer>(&m2.payload.cpmContainers[k].containerData))
      for (std::size_t i = 0; i < po->perceivedObjects.size(); ++i)
        if (po->perceivedObjects[i].zAngularVelocity) {
          std::string p = "payload.cpmContainers[" + std::to_string(k) + "].containerData.perceivedObjects[" +
                          std::to_string(i) + "]";
          bool found = false;
          for (auto& q : reported) found |= q.rfind(p, 0) == 0;
          RC_ASSERT(found);
        }
}

// What v2 lacks of a v1 CPM (TR 103 562 members TS 103 324 has no field for): the same check the
// other way.
const std::regex kV1Only(
    "cpm\\.cpmParameters\\.managementContainer\\.perceivedObjectContainerSegmentInfo.*|"
    "cpm\\.cpmParameters\\.freeSpaceAddendumContainer.*|"
    ".*\\.originatingVehicleContainer\\.(driveDirection|longitudinalAcceleration|lateralAcceleration|"
    "verticalAcceleration|yawRate|vehicleLength|vehicleWidth|vehicleHeight|vehicleOrientationAngle)(\\..*)?|"
    ".*\\.(objectRefPoint|dynamicStatus)|.*\\.class\\.(vehicle|person|animal|other)\\.confidence");

RC_GTEST_PROP(TranslateProperties, WhatV1ToV2DropsIsWhatV2Lacks, ()) {
  auto m = random_of(1);
  auto r = translate(m, {.to_version = 2, .timestamp_ms = kTime});
  if (r.error) RC_LOG() << r.error->to_string() << "\n";
  RC_ASSERT(r.message.has_value());
  auto e = cpm::encode(*r.message);
  if (e.error) RC_LOG() << "encode: " << e.error->to_string() << "\n";
  RC_ASSERT(e.bytes.has_value());
  for (const auto& l : r.losses) {
    RC_LOG() << l.to_string() << "\n";
    if (l.message.find("not translated") != std::string::npos && !std::regex_match(l.path, kV1Only))
      RC_FAIL("reported as not translated, but v2 has it: " + l.to_string());
  }
  // Conversely: a v1 vehicle's speed (v2 has none) is always reported.
  const auto& p = std::get<cpm::v1::CPM>(m).cpm.cpmParameters;
  if (p.stationDataContainer)
    if (const auto* v = std::get_if<cpm::v1::OriginatingVehicleContainer>(&*p.stationDataContainer))
      if (v->speed.speedValue != 16383) {
        bool found = false;
        for (const auto& l : r.losses) found |= l.path.find("originatingVehicleContainer.speed") != std::string::npos;
        RC_ASSERT(found);
      }
}

// ------------------------------ sensor areas, further radial shapes, trailers, lane positions --

namespace dt = cpm::physical::detail;

std::int64_t pick(std::int64_t lo, std::int64_t hi) { return *rc::gen::inRange<std::int64_t>(lo, hi + 1); }

// An offset both versions hold: v2's CartesianCoordinate keeps +-327.67 m for its regular values.
// `z_low`: a centre's z under a semiHeight sits that far above v2's lowest coordinate.
cpm::v1::OffsetPoint gen_offset_v1(bool z, std::int64_t z_low = -32766) {
  cpm::v1::OffsetPoint p;
  // Mostly short offsets, so that every node-XY width is used.
  const std::int64_t r = *rc::gen::element<std::int64_t>(500, 2000, 8000, 32766);
  p.nodeOffsetPointxy = dt::node_xy(pick(-r, r), pick(-r, r));
  if (z) p.nodeOffsetPointZ = dt::node_z(pick(std::max(-r, z_low), r));
  return p;
}

cpm::v2::CartesianPosition3d gen_position_v2(bool z) {
  const std::int64_t r = *rc::gen::element<std::int64_t>(500, 8000, 16000);
  cpm::v2::CartesianPosition3d p{pick(-r, r), pick(-r, r), std::nullopt};
  if (z) p.zCoordinate = pick(-r, r);
  return p;
}

/// A v1 area other than radial that v2 can hold (lengths up to 409.5 m, semiHeight up to 100 m).
cpm::v1::DetectionArea gen_area_v1() {
  std::optional<std::int64_t> semi;
  if (*rc::gen::arbitrary<bool>()) semi = pick(0, 1000);
  std::optional<cpm::v1::OffsetPoint> c;
  if (*rc::gen::arbitrary<bool>()) c = gen_offset_v1(*rc::gen::arbitrary<bool>(), -32766 + semi.value_or(0) * 10);
  switch (pick(0, 3)) {
    case 0: return cpm::v1::AreaCircular{c, pick(0, 4095)};
    case 1: return cpm::v1::AreaEllipse{c, pick(0, 4095), pick(0, 4095), pick(0, 3601), semi};
    case 2: return cpm::v1::AreaRectangle{c, pick(0, 4095), pick(0, 4095), pick(0, 3601), semi};
    default: {
      cpm::v1::AreaPolygon g;
      for (std::int64_t k = 0, n = pick(3, 16); k < n; ++k)
        g.polyPointList.push_back(gen_offset_v1(*rc::gen::arbitrary<bool>()));
      return g;
    }
  }
}

cpm::v2::Shape gen_shape_v2() {
  std::optional<cpm::v2::CartesianPosition3d> c;
  if (*rc::gen::arbitrary<bool>()) c = gen_position_v2(*rc::gen::arbitrary<bool>());
  std::optional<std::int64_t> h, o;
  if (*rc::gen::arbitrary<bool>()) h = pick(0, 4095);
  if (*rc::gen::arbitrary<bool>()) o = pick(0, 3601);
  switch (pick(0, 3)) {
    case 0: return cpm::v2::CircularShape{c, pick(0, 4095), h};
    case 1: return cpm::v2::EllipticalShape{c, pick(0, 4095), pick(0, 4095), o, h};
    case 2: return cpm::v2::RectangularShape{c, pick(0, 4095), pick(0, 4095), o, h};
    default: {
      cpm::v2::PolygonalShape g;
      g.shapeReferencePoint = c;
      for (std::int64_t k = 0, n = pick(3, 16); k < n; ++k)
        g.polygon.push_back(gen_position_v2(*rc::gen::arbitrary<bool>()));
      g.height = h;
      return g;
    }
  }
}

/// The shape with its centre lowered so that v1, which raises it by half the height, can still
/// hold it (TEST AnAreaTheTargetCannotHoldLeavesItsSensorOutWithTheReason drops the others).
cpm::v2::Shape fit_v1_half_height(cpm::v2::Shape shape) {
  auto fit = [](auto& s, auto& centre) {
    if (s.height && centre && centre->zCoordinate)
      centre->zCoordinate = std::min(*centre->zCoordinate, 32767 - *s.height * 5);
  };
  if (auto* e = std::get_if<cpm::v2::EllipticalShape>(&shape)) fit(*e, e->shapeReferencePoint);
  if (auto* r = std::get_if<cpm::v2::RectangularShape>(&shape)) fit(*r, r->centerPoint);
  return shape;
}

/// A message of the model's values, of an RSU or of a vehicle heading East (its frame is then
/// East/North, so the rotation changes no covariance).
template <class C>
cpm::Message base(bool vehicle) {
  Common k;
  k.vehicle = vehicle;
  k.heading = 90;
  k.range = 80;
  k.objects = {{3, 4, 1, 0, 0.2, 0.2, 10, 4.5}, {-8, 2, 0, 1, 0.2, 0.3, 20, 1.8}};
  k.classes = {0, 1};
  auto m = cpm::physical::to_message(make<C>(k));
  EXPECT_TRUE(m.message) << m.error->to_string();
  return *m.message;
}
cpm::v1::CPM base_v1(bool vehicle) { return std::get<cpm::v1::CPM>(base<cpm::physical::v1::Cpm>(vehicle)); }
cpm::v2::CollectivePerceptionMessage base_v2(bool vehicle) {
  return std::get<cpm::v2::CollectivePerceptionMessage>(base<cpm::physical::v2::Cpm>(vehicle));
}

/// A lane position came back: the same lane and value, the confidence as `conf_kept` says.
template <class M, class F>
void same_lane_position(const std::optional<M>& a, const std::optional<M>& b, F conf_kept) {
  RC_ASSERT(a.has_value() == b.has_value());
  if (!a) return;
  if constexpr (requires { a->laneID; })
    RC_ASSERT(a->laneID == b->laneID);
  else
    RC_ASSERT(a->laneId == b->laneId);
  RC_ASSERT(a->longitudinalLanePosition.has_value() == b->longitudinalLanePosition.has_value());
  if (!a->longitudinalLanePosition) return;
  const auto& x = *a->longitudinalLanePosition;
  const auto& y = *b->longitudinalLanePosition;
  RC_ASSERT(x.longitudinalLanePositionValue == y.longitudinalLanePositionValue);
  RC_ASSERT(conf_kept(x.longitudinalLanePositionConfidence, y.longitudinalLanePositionConfidence));
}

/// A CartesianAngle that v1 omits is sent by v2 as unavailable: the same for the comparison.
std::optional<cpm::v1::CartesianAngle> angle_or_unavailable(const std::optional<cpm::v1::CartesianAngle>& a) {
  return a.value_or(cpm::v1::CartesianAngle{3601, 127});
}

/// v1 -> v2 -> v1: every sensor area, further vehicle sensor property, sensor offset, trailer value v2
/// carries and lane position comes back; what is lost on the way is what v2's TrailerDataSet excludes.
RC_GTEST_PROP(TranslateProperties, V1AreasTrailersAndLanePositionsSurviveV2, ()) {
  const bool vehicle = *rc::gen::arbitrary<bool>();
  auto m = base_v1(vehicle);
  auto& p = m.cpm.cpmParameters;
  auto& sensors = *p.sensorInformationContainer;
  if (vehicle) {
    auto& vs = std::get<cpm::v1::VehicleSensor>(sensors[0].detectionArea);
    if (*rc::gen::arbitrary<bool>()) vs.refPointId = pick(1, 255);
    for (std::int64_t k = 0, n = pick(0, 9); k < n; ++k) {
      cpm::v1::VehicleSensorProperties d;
      d.range = pick(0, 4095), d.horizontalOpeningAngleStart = pick(0, 3601),
      d.horizontalOpeningAngleEnd = pick(0, 3601);
      if (*rc::gen::arbitrary<bool>())
        d.verticalOpeningAngleStart = pick(0, 3601), d.verticalOpeningAngleEnd = pick(0, 3601);
      vs.vehicleSensorPropertyList.push_back(d);
    }
    auto& ov = std::get<cpm::v1::OriginatingVehicleContainer>(*p.stationDataContainer);
    cpm::v1::TrailerDataContainer trailers;
    for (std::int64_t k = 0, n = pick(0, 2); k < n; ++k) {
      cpm::v1::TrailerData t;
      t.refPointId = pick(0, 255), t.hitchPointOffset = pick(0, 100), t.frontOverhang = pick(0, 50);
      t.rearOverhang = pick(0, 150);
      if (*rc::gen::arbitrary<bool>()) t.trailerWidth = pick(1, 62);
      if (*rc::gen::arbitrary<bool>()) t.hitchAngle = cpm::v1::CartesianAngle{pick(0, 3601), pick(1, 127)};
      trailers.push_back(t);
    }
    if (!trailers.empty()) ov.trailerDataContainer = trailers;
  } else {
    auto& ar = std::get<cpm::v1::AreaRadial>(sensors[0].detectionArea);
    if (*rc::gen::arbitrary<bool>()) ar.sensorPositionOffset = gen_offset_v1(false);
  }
  for (std::int64_t k = 0, n = pick(0, 4); k < n; ++k) {
    cpm::v1::SensorInformation s;
    s.sensorID = 10 + k;
    s.type = 1;
    s.detectionArea = gen_area_v1();
    sensors.push_back(s);
  }
  for (auto& o : *p.perceivedObjectContainer)
    if (*rc::gen::arbitrary<bool>()) {
      cpm::v1::MatchedPosition mp;
      mp.laneID = pick(0, 255);
      if (*rc::gen::arbitrary<bool>())
        mp.longitudinalLanePosition = cpm::v1::LongitudinalLanePosition{pick(0, 32765), pick(0, 102)};
      o.matchedPosition = mp;
    }
  RC_ASSERT(cpm::encode(m).bytes.has_value());

  auto to2 = translate(m, {.to_version = 2, .timestamp_ms = kTime, .gn_station_type = vehicle ? 5 : 15});
  RC_ASSERT(to2.message.has_value());
  RC_LOG() << losses_text(to2.losses);
  const std::regex v2_lacks(
      ".*\\.originatingVehicleContainer\\.(speed\\..*|trailerDataContainer\\[[01]\\]\\.(frontOverhang|rearOverhang|"
      "trailerWidth))");
  for (const auto& l : to2.losses) RC_ASSERT(std::regex_match(l.path, v2_lacks));
  auto e = cpm::encode(*to2.message);
  if (e.error) RC_LOG() << e.error->to_string() << "\n";
  RC_ASSERT(e.bytes.has_value());

  auto back = translate(*to2.message, {.to_version = 1, .timestamp_ms = kTime, .gn_station_type = vehicle ? 5 : 15});
  RC_ASSERT(back.message.has_value());
  RC_LOG() << losses_text(back.losses);
  const auto& q = std::get<cpm::v1::CPM>(*back.message).cpm.cpmParameters;
  RC_ASSERT(q.sensorInformationContainer.has_value());
  RC_ASSERT(q.sensorInformationContainer->size() == sensors.size());
  for (std::size_t i = 0; i < sensors.size(); ++i) {
    auto want = sensors[i].detectionArea;
    const auto& got = (*q.sensorInformationContainer)[i].detectionArea;
    if (auto* vs = std::get_if<cpm::v1::VehicleSensor>(&want); vs && vs->refPointId == 0) vs->refPointId.reset();
    // Under a semiHeight an absent centre, or z, is the reference position's: it comes back as 0.
    auto zero_centre = [](auto& area) {
      if (!area.semiHeight) return;
      if (!area.nodeCenterPoint) area.nodeCenterPoint = cpm::v1::OffsetPoint{dt::node_xy(0, 0), std::nullopt};
      if (!area.nodeCenterPoint->nodeOffsetPointZ) area.nodeCenterPoint->nodeOffsetPointZ = dt::node_z(0);
    };
    if (auto* e = std::get_if<cpm::v1::AreaEllipse>(&want)) zero_centre(*e);
    if (auto* r = std::get_if<cpm::v1::AreaRectangle>(&want)) zero_centre(*r);
    if (!(got == want))
      RC_LOG() << "sensor " << i << ": area " << want.index() << " came back as " << got.index() << "\n";
    RC_ASSERT(got == want);
  }
  for (std::size_t i = 0; i < p.perceivedObjectContainer->size(); ++i) {
    const auto& a = (*p.perceivedObjectContainer)[i].matchedPosition;
    const auto& b = (*q.perceivedObjectContainer)[i].matchedPosition;
    // v2's 0.1 m confidence: v1's 0.01 m code comes back rounded up to the next 0.1 m.
    same_lane_position(a, b, [](std::int64_t ca, std::int64_t cb) {
      return ca > 100 ? cb == ca : (cb >= ca && cb - ca < 10 && cb % 10 == 0);
    });
  }
  if (vehicle) {
    const auto& a = std::get<cpm::v1::OriginatingVehicleContainer>(*p.stationDataContainer).trailerDataContainer;
    const auto& b = std::get<cpm::v1::OriginatingVehicleContainer>(*q.stationDataContainer).trailerDataContainer;
    RC_ASSERT(a.has_value() == b.has_value());
    if (a) {
      RC_ASSERT(a->size() == b->size());
      for (std::size_t k = 0; k < a->size(); ++k) {
        RC_ASSERT((*a)[k].refPointId == (*b)[k].refPointId);
        RC_ASSERT((*a)[k].hitchPointOffset == (*b)[k].hitchPointOffset);
        RC_ASSERT(angle_or_unavailable((*a)[k].hitchAngle) == (*b)[k].hitchAngle);
      }
    }
  }
}

/// v2 -> v1 -> v2: the shapes and map positions come back within v1's resolution (a height in
/// v1's half-heights); trailers are reported, as v1 needs overhangs v2 does not carry.
RC_GTEST_PROP(TranslateProperties, V2ShapesTrailersAndMapPositionsSurviveV1, ()) {
  const bool vehicle = *rc::gen::arbitrary<bool>();
  auto m = base_v2(vehicle);
  cpm::v2::SensorInformationContainer* si = nullptr;
  cpm::v2::PerceivedObjectContainer* po = nullptr;
  cpm::v2::OriginatingVehicleContainer* ov = nullptr;
  for (auto& c : m.payload.cpmContainers) {
    if (auto* x = std::get_if<cpm::v2::SensorInformationContainer>(&c.containerData)) si = x;
    if (auto* x = std::get_if<cpm::v2::PerceivedObjectContainer>(&c.containerData)) po = x;
    if (auto* x = std::get_if<cpm::v2::OriginatingVehicleContainer>(&c.containerData)) ov = x;
  }
  RC_ASSERT(si && po);
  for (std::int64_t k = 0, n = pick(0, 4); k < n; ++k) {
    cpm::v2::SensorInformation s;
    s.sensorId = 10 + k;
    s.sensorType = 1;
    s.perceptionRegionShape = fit_v1_half_height(gen_shape_v2());
    s.shadowingApplies = true;
    si->push_back(s);
  }
  bool trailers = false;
  if (vehicle && *rc::gen::arbitrary<bool>()) {
    cpm::v2::TrailerData t;
    t.refPointId = pick(0, 255), t.hitchPointOffset = pick(0, 100), t.hitchAngle = {pick(0, 3601), pick(1, 127)};
    ov->trailerDataSet = cpm::v2::TrailerDataSet{t};
    trailers = true;
  }
  for (auto& o : po->perceivedObjects)
    if (*rc::gen::arbitrary<bool>()) {
      cpm::v2::MapPosition mp;
      mp.laneId = pick(0, 255);
      // (v2 names 32766 outOfRange and 32767 unavailable: TEST V2LanePositionCodes)
      if (*rc::gen::arbitrary<bool>())
        mp.longitudinalLanePosition = cpm::v2::LongitudinalLanePosition{pick(0, 32765), pick(0, 1023)};
      o.mapPosition = mp;
    }
  RC_ASSERT(cpm::encode(m).bytes.has_value());

  auto to1 = translate(m, {.to_version = 1, .timestamp_ms = kTime});
  RC_ASSERT(to1.message.has_value());
  RC_LOG() << losses_text(to1.losses);
  bool filled = false;
  for (const auto& l : to1.losses) {
    const bool trailer = l.path.find(".trailerDataSet[0]") != std::string::npos && l.kind == Loss::Kind::changed &&
                         l.message.find("written as 0") != std::string::npos;
    // v1 holds a lane position's confidence up to 1 m only; the rest is outOfRange.
    const bool confidence = l.path.find("longitudinalLanePositionConfidence") != std::string::npos;
    // v1's AreaCircular and AreaPolygon have no height.
    const bool height =
        l.message.find("area.height") != std::string::npos &&
        (l.path.find(".circular") != std::string::npos || l.path.find(".polygonal") != std::string::npos);
    filled |= trailer;
    RC_ASSERT(trailer || confidence || height);
  }
  RC_ASSERT(filled == trailers);
  auto back = translate(*to1.message, {.to_version = 2, .timestamp_ms = kTime});
  RC_ASSERT(back.message.has_value());
  RC_LOG() << losses_text(back.losses);
  const auto& b2 = std::get<cpm::v2::CollectivePerceptionMessage>(*back.message);
  std::vector<const cpm::v2::SensorInformation*> got;
  std::vector<const cpm::v2::PerceivedObject*> objects;
  for (auto& c : b2.payload.cpmContainers) {
    if (auto* x = std::get_if<cpm::v2::SensorInformationContainer>(&c.containerData))
      for (auto& s : *x) got.push_back(&s);
    if (auto* x = std::get_if<cpm::v2::PerceivedObjectContainer>(&c.containerData))
      for (auto& o : x->perceivedObjects) objects.push_back(&o);
  }
  RC_ASSERT(got.size() == si->size());
  for (std::size_t i = 1; i < si->size(); ++i) {
    const auto& want = *(*si)[i].perceptionRegionShape;
    RC_ASSERT(got[i]->perceptionRegionShape.has_value());
    const auto& have = *got[i]->perceptionRegionShape;
    RC_ASSERT(have.index() == want.index());
    auto orientation = [](const std::optional<std::int64_t>& o) { return o && *o != 3601 ? o : std::nullopt; };
    // A height comes back as twice v1's semiHeight (0.1 m), the base z by what that moved the centre.
    auto same_height = [&](const auto& a, const auto& b, bool v1_has_it) {
      if (!v1_has_it) return !b.height && true;
      if (a.height.has_value() != b.height.has_value()) return false;
      return !a.height || (*b.height - *a.height >= 0 && *b.height - *a.height <= 1);
    };
    auto same_centre = [&](const auto& a, const auto& b, const std::optional<std::int64_t>& height, bool v1_height) {
      if (!a) return !b || (height && v1_height && b->xCoordinate == 0 && b->yCoordinate == 0);
      if (!b || a->xCoordinate != b->xCoordinate || a->yCoordinate != b->yCoordinate) return false;
      const std::int64_t za = a->zCoordinate.value_or(0), zb = b->zCoordinate.value_or(0);
      return height && v1_height ? (za - zb >= 0 && za - zb <= 5) : (a->zCoordinate == b->zCoordinate);
    };
    if (auto* c = std::get_if<cpm::v2::CircularShape>(&want)) {
      auto& d = std::get<cpm::v2::CircularShape>(have);
      RC_ASSERT(d.radius == c->radius);
      RC_ASSERT(same_centre(c->shapeReferencePoint, d.shapeReferencePoint, c->height, false));
      RC_ASSERT(same_height(*c, d, false));  // v1's AreaCircular has no height
    } else if (auto* e = std::get_if<cpm::v2::EllipticalShape>(&want)) {
      auto& d = std::get<cpm::v2::EllipticalShape>(have);
      RC_ASSERT(d.semiMajorAxisLength == e->semiMajorAxisLength && d.semiMinorAxisLength == e->semiMinorAxisLength);
      RC_ASSERT(orientation(d.orientation) == orientation(e->orientation));
      RC_ASSERT(same_centre(e->shapeReferencePoint, d.shapeReferencePoint, e->height, true));
      RC_ASSERT(same_height(*e, d, true));
    } else if (auto* r = std::get_if<cpm::v2::RectangularShape>(&want)) {
      auto& d = std::get<cpm::v2::RectangularShape>(have);
      RC_ASSERT(d.semiLength == r->semiLength && d.semiBreadth == r->semiBreadth);
      RC_ASSERT(orientation(d.orientation) == orientation(r->orientation));
      RC_ASSERT(same_centre(r->centerPoint, d.centerPoint, r->height, true));
      RC_ASSERT(same_height(*r, d, true));
    } else {
      auto& g = std::get<cpm::v2::PolygonalShape>(want);
      auto& d = std::get<cpm::v2::PolygonalShape>(have);
      RC_ASSERT(d.polygon.size() == g.polygon.size());
      const auto ref = g.shapeReferencePoint.value_or(cpm::v2::CartesianPosition3d{0, 0, std::nullopt});
      for (std::size_t k = 0; k < g.polygon.size(); ++k) {  // the corners, with the reference point added
        RC_ASSERT(d.polygon[k].xCoordinate == g.polygon[k].xCoordinate + ref.xCoordinate);
        RC_ASSERT(d.polygon[k].yCoordinate == g.polygon[k].yCoordinate + ref.yCoordinate);
        RC_ASSERT(d.polygon[k].zCoordinate.value_or(0) ==
                  g.polygon[k].zCoordinate.value_or(0) + ref.zCoordinate.value_or(0));
      }
      RC_ASSERT(!d.height);  // v1's AreaPolygon has no height
    }
  }
  for (std::size_t i = 0; i < po->perceivedObjects.size(); ++i) {
    const auto& a = po->perceivedObjects[i].mapPosition;
    const auto& b = objects[i]->mapPosition;
    same_lane_position(a, b, [](std::int64_t ca, std::int64_t cb) {  // v1: up to 1 m, then outOfRange
      return (ca <= 10 || ca == 1023) ? cb == ca : cb == 1022;
    });
  }
}

TEST(Translate, AnAreaTheTargetCannotHoldLeavesItsSensorOutWithTheReason) {
  auto m = base_v1(false);
  cpm::v1::SensorInformation s;
  s.sensorID = 9;
  s.type = 2;
  s.detectionArea = cpm::v1::AreaCircular{std::nullopt, 5000};  // 500 m: v2's radius ends at 409.5 m
  m.cpm.cpmParameters.sensorInformationContainer->push_back(s);
  auto r = translate(m, {.to_version = 2, .timestamp_ms = kTime, .gn_station_type = 15});
  ASSERT_TRUE(r.message);
  ASSERT_EQ(r.losses.size(), 1u) << losses_text(r.losses);
  EXPECT_EQ(r.losses[0].to_string(),
            "cpm.cpmParameters.sensorInformationContainer[1]: dropped: left out of CPM v2: its radius or semi-major "
            "length 500 m is beyond v2's StandardLength12b (409.5 m)");
  EXPECT_EQ(cpm::view(*r.message).sensors.size(), 1u);

  // v2's coordinate 32767 is "greater than 327.66 m", not a v1 offset of 327.67 m.
  auto m2 = base_v2(false);
  for (auto& c : m2.payload.cpmContainers)
    if (auto* si = std::get_if<cpm::v2::SensorInformationContainer>(&c.containerData))
      si->push_back(
          {9, 2, cpm::v2::CircularShape{cpm::v2::CartesianPosition3d{32767, 0, std::nullopt}, 50, {}}, {}, true});
  auto r2 = translate(m2, {.to_version = 1, .timestamp_ms = kTime});
  ASSERT_TRUE(r2.message);
  EXPECT_NE(losses_text(r2.losses).find("containerData[1]: dropped: left out of CPM v1: the area's centre is out of "
                                        "v2's CartesianCoordinate range (its outOfRange code)"),
            std::string::npos)
      << losses_text(r2.losses);
}

TEST(Translate, AV2AreaV1CannotRaiseByHalfItsHeightIsLeftOut) {
  // v1 keeps half the height about a centre raised by it: 300 m + 50 m is beyond its +-327.68 m.
  auto m = base_v2(false);
  for (auto& c : m.payload.cpmContainers)
    if (auto* si = std::get_if<cpm::v2::SensorInformationContainer>(&c.containerData))
      si->push_back(
          {9, 2, cpm::v2::RectangularShape{cpm::v2::CartesianPosition3d{0, 0, 30000}, 50, 50, {}, 1000}, {}, true});
  auto r = translate(m, {.to_version = 1, .timestamp_ms = kTime});
  ASSERT_TRUE(r.message);
  EXPECT_NE(losses_text(r.losses).find("containerData[1]: dropped: left out of CPM v1: the area's centre, raised by "
                                       "half its height, is beyond CPM v1's Offset-B16 (+-327.68 m)"),
            std::string::npos)
      << losses_text(r.losses);
  EXPECT_EQ(cpm::view(*r.message).sensors.size(), 1u);
}

TEST(Translate, AV1LanePositionWithoutALaneIsReported) {
  auto m = base_v1(false);
  (*m.cpm.cpmParameters.perceivedObjectContainer)[1].matchedPosition =
      cpm::v1::MatchedPosition{std::nullopt, cpm::v1::LongitudinalLanePosition{120, 30}, {}};
  auto r = translate(m, {.to_version = 2, .timestamp_ms = kTime, .gn_station_type = 15});
  ASSERT_TRUE(r.message);
  ASSERT_EQ(r.losses.size(), 1u) << losses_text(r.losses);
  EXPECT_EQ(r.losses[0].path, "cpm.cpmParameters.perceivedObjectContainer[1].matchedPosition");
  EXPECT_NE(r.losses[0].message.find("needs a laneId"), std::string::npos) << r.losses[0].message;
}

// v2's lane position 32766 is outOfRange (> 3276.5 m) and 32767 unavailable; in v1 both are plain values.
TEST(Translate, V2LanePositionCodes) {
  auto m2 = base_v2(false);
  for (auto& c : m2.payload.cpmContainers)
    if (auto* po = std::get_if<cpm::v2::PerceivedObjectContainer>(&c.containerData))
      po->perceivedObjects[0].mapPosition =
          cpm::v2::MapPosition{{}, 3, {}, cpm::v2::LongitudinalLanePosition{32767, 5}, {}};
  auto unavailable = translate(m2, {.to_version = 1, .timestamp_ms = kTime});
  ASSERT_TRUE(unavailable.message);
  EXPECT_NE(losses_text(unavailable.losses)
                .find("longitudinalLanePositionValue: dropped: mapPosition.longitudinal unavailable"),
            std::string::npos)
      << losses_text(unavailable.losses);
  const auto& o1 = (*std::get<cpm::v1::CPM>(*unavailable.message).cpm.cpmParameters.perceivedObjectContainer)[0];
  ASSERT_TRUE(o1.matchedPosition);
  EXPECT_EQ(o1.matchedPosition->laneID, 3);
  EXPECT_FALSE(o1.matchedPosition->longitudinalLanePosition);  // v1 has no "unavailable"

  auto m1 = base_v1(false);
  (*m1.cpm.cpmParameters.perceivedObjectContainer)[0].matchedPosition =
      cpm::v1::MatchedPosition{3, cpm::v1::LongitudinalLanePosition{32767, 20}, {}};
  auto beyond = translate(m1, {.to_version = 2, .timestamp_ms = kTime, .gn_station_type = 15});
  ASSERT_TRUE(beyond.message);  // 3276.7 m: beyond v2's regular range
  EXPECT_NE(losses_text(beyond.losses)
                .find("changed: mapPosition.longitudinal 3276.7 does not fit CPM v2, which holds outOfRange"),
            std::string::npos)
      << losses_text(beyond.losses);
  for (auto& c : std::get<cpm::v2::CollectivePerceptionMessage>(*beyond.message).payload.cpmContainers) {
    if (auto* po = std::get_if<cpm::v2::PerceivedObjectContainer>(&c.containerData)) {
      EXPECT_EQ(po->perceivedObjects[0].mapPosition->longitudinalLanePosition->longitudinalLanePositionValue, 32766);
    }
  }
}

TEST(Translate, V2TrailersBeyondV1sTwoAreLeftOut) {
  auto m = base_v2(true);
  for (auto& c : m.payload.cpmContainers)
    if (auto* ov = std::get_if<cpm::v2::OriginatingVehicleContainer>(&c.containerData))
      ov->trailerDataSet = cpm::v2::TrailerDataSet(3, cpm::v2::TrailerData{1, 20, 5, 7, std::nullopt, {100, 10}, {}});
  auto r = translate(m, {.to_version = 1, .timestamp_ms = kTime, .gn_station_type = 5});
  ASSERT_TRUE(r.message);
  std::string all = losses_text(r.losses);
  EXPECT_NE(all.find("payload.cpmContainers[0].containerData.trailerDataSet[2]: dropped: left out of CPM v1: v1's "
                     "trailerDataContainer holds at most 2 trailers"),
            std::string::npos)
      << all;
  const auto& p = std::get<cpm::v1::CPM>(*r.message).cpm.cpmParameters;
  const auto& t = *std::get<cpm::v1::OriginatingVehicleContainer>(*p.stationDataContainer).trailerDataContainer;
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t[0].frontOverhang, 5);  // the overhangs the v2 message carried (outside the TS's constraint)
  EXPECT_EQ(t[0].rearOverhang, 7);
  EXPECT_EQ(t[0].hitchAngle, (cpm::v1::CartesianAngle{100, 10}));
}

}  // namespace
