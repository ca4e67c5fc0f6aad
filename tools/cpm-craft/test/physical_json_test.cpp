// The JSON front end of cpm::physical (cpm-craft's --from physical): the
// documented examples as written, field by field against the SI view after
// encode -> decode, the errors with their JSON paths, the explicit semantic
// overrides, and a RapidCheck property over random physical documents of both
// versions (values within one DE unit, conf95 >= 1.96 sigma, no validation
// warnings). The model itself is tested in codec/physical/test.
#include "physical_json.hpp"

#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "cpm/confidence.hpp"
#include "cpm/view.hpp"

#ifndef CPM_PHYSICAL_DOC
#error "define CPM_PHYSICAL_DOC (docs/physical-input.md)"
#endif

using nlohmann::json;
namespace cf = cpm::confidence;
using cpm::Measured;
using cpm::PerceptionView;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// The ```json blocks of docs/physical-input.md, in order.
std::vector<json> doc_examples() {
  std::ifstream f(CPM_PHYSICAL_DOC);
  std::stringstream ss;
  ss << f.rdbuf();
  std::string text = ss.str();
  std::vector<json> out;
  const std::string open = "```json\n";
  for (auto at = text.find(open); at != std::string::npos; at = text.find(open, at)) {
    at += open.size();
    auto end = text.find("```", at);
    out.push_back(json::parse(text.substr(at, end - at)));
    at = end;
  }
  return out;
}

struct Trip {
  cpm::Message built;
  cpm::Message decoded;
  PerceptionView view;
  cpm::Diagnostics warnings;  // of validate(built) and decode
};

/// to_message -> encode -> decode -> view. Fails the test (and returns nullopt) on any error.
std::optional<Trip> trip(const json& j) {
  auto r = cpm::craft::physical_to_message(j);
  if (!r) {
    ADD_FAILURE() << r.error->to_string();
    return std::nullopt;
  }
  Trip t;
  t.built = *r.message;
  t.warnings = cpm::validate(t.built);
  auto e = cpm::encode(t.built);
  if (!e) {
    ADD_FAILURE() << e.error->to_string();
    return std::nullopt;
  }
  auto d = cpm::decode(*e.bytes);
  if (!d) {
    ADD_FAILURE() << d.error->to_string();
    return std::nullopt;
  }
  EXPECT_TRUE(*d.message == t.built);
  t.decoded = *d.message;
  t.warnings.insert(t.warnings.end(), d.warnings.begin(), d.warnings.end());
  t.view = cpm::view(t.decoded);
  return t;
}

std::string warnings_text(const cpm::Diagnostics& ds) {
  std::string s;
  for (auto& d : ds) s += d.to_string() + "\n";
  return s;
}

/// The value read back is within one DE unit: v1 rounds to nearest (half a
/// unit), v2 rounds up into the CDD's bin (0 .. one unit above).
void near_value(const std::optional<Measured>& m, double x, double unit, int version, const std::string& what) {
  ASSERT_TRUE(m.has_value()) << what;
  double d = m->value - x;
  if (version == 1)
    EXPECT_LE(std::abs(d), unit / 2 + 1e-9) << what << ": " << m->value << " for " << x;
  else
    EXPECT_TRUE(d >= -1e-9 && d <= unit + 1e-9) << what << ": " << m->value << " for " << x;
}

/// Angles modulo 360.
void near_angle(const std::optional<Measured>& m, double x, int version, const std::string& what) {
  ASSERT_TRUE(m.has_value()) << what;
  double d = std::fmod(m->value - x, 360.0);
  if (d < -180) d += 360;
  if (d > 180) d -= 360;
  if (version == 1)
    EXPECT_LE(std::abs(d), 0.05 + 1e-9) << what << ": " << m->value << " for " << x;
  else
    EXPECT_TRUE(d >= -1e-9 && d <= 0.1 + 1e-9) << what << ": " << m->value << " for " << x;
}

/// conf95 >= 1.96 sigma (at most one unit more, or the smallest code);
/// outOfRange (+inf) exactly when 1.96 sigma exceeds the DE; NaN sigma: unavailable.
void conf_ok(const std::optional<double>& conf95, double sigma, const cf::Scale& s, const std::string& what) {
  if (std::isnan(sigma)) {
    EXPECT_FALSE(conf95.has_value()) << what;
    return;
  }
  ASSERT_TRUE(conf95.has_value()) << what;
  double need = cf::k1_95 * sigma;
  if (need > cf::half_width(s, s.max_code)) {
    EXPECT_EQ(*conf95, kInf) << what << " sigma " << sigma;
    return;
  }
  EXPECT_GE(*conf95, need) << what << " sigma " << sigma;
  double step = s.unit > 0 ? s.unit : *conf95;  // binned: within its bin
  EXPECT_LE(*conf95, std::max(need + step, cf::half_width(s, s.min_code)) + 1e-12) << what << " sigma " << sigma;
}

json example(int version) {
  for (auto& j : doc_examples())
    if (j["version"] == version) return j;
  ADD_FAILURE() << "no v" << version << " example in " << CPM_PHYSICAL_DOC;
  return json::object();
}

}  // namespace

// ----------------------------------------------------- the documented examples --

TEST(PhysicalDocs, ExamplesConvertWithoutWarnings) {
  auto ex = doc_examples();
  ASSERT_EQ(ex.size(), 2u);
  for (auto& j : ex) {
    auto t = trip(j);
    ASSERT_TRUE(t);
    EXPECT_EQ(t->view.version, j["version"].get<int>());
    EXPECT_TRUE(t->warnings.empty()) << warnings_text(t->warnings);
  }
}

TEST(PhysicalDocs, V1ExampleReadsBack) {
  json j = example(1);
  auto t = trip(j);
  ASSERT_TRUE(t);
  const auto& m = std::get<cpm::v1::CPM>(t->decoded);
  const auto& v = t->view;
  EXPECT_EQ(m.header.protocolVersion, 1);
  EXPECT_EQ(m.header.messageID, 14);
  EXPECT_EQ(v.station_id, 4711u);
  EXPECT_EQ(v.station_type, 5);
  EXPECT_EQ(m.cpm.generationDeltaTime, 600000000123LL % 65536);
  EXPECT_NEAR(*v.reference_position.latitude_deg, 48.1372, 1e-9);
  EXPECT_NEAR(*v.reference_position.longitude_deg, 11.5756, 1e-9);
  near_value(v.reference_position.altitude_m, 519.4, 0.01, 1, "altitude");
  EXPECT_EQ(v.reference_position.altitude_m->conf95, 2.0);  // 1.96 x 0.8 = 1.568 -> alt-002-00
  // ellipse of [[0.25, 0.05], [0.05, 0.16]]: eigenvalues 0.2717, 0.1383
  double l1 = (0.41 + std::sqrt(0.09 * 0.09 + 4 * 0.05 * 0.05)) / 2, l2 = 0.41 - l1;
  EXPECT_GE(*v.reference_position.semi_major_m, cf::k2_95 * std::sqrt(l1));
  EXPECT_LE(*v.reference_position.semi_major_m, cf::k2_95 * std::sqrt(l1) + 0.02);
  EXPECT_GE(*v.reference_position.semi_minor_m, cf::k2_95 * std::sqrt(l2));
  EXPECT_LE(*v.reference_position.semi_minor_m, cf::k2_95 * std::sqrt(l2) + 0.02);
  // major axis: atan2(east, north) of the eigenvector (0.05, l1 - 0.25) ... closer to East
  double orient = std::atan2(l1 - 0.16, 0.05) * 180 / std::numbers::pi;
  EXPECT_NEAR(*v.reference_position.semi_major_orientation_deg, orient, 0.05 + 1e-9);
  EXPECT_EQ(v.originating_station, cpm::OriginatingStation::vehicle);
  near_angle(v.heading_deg, 92.5, 1, "heading");
  EXPECT_NEAR(*v.heading_deg->conf95, 0.8, 1e-12);  // 1.96 x 0.4 = 0.784 -> 0.8
  const auto& ov = std::get<cpm::v1::OriginatingVehicleContainer>(*m.cpm.cpmParameters.stationDataContainer);
  EXPECT_EQ(ov.speed.speedValue, 1390);
  EXPECT_EQ(ov.speed.speedConfidence, 10);  // 0.098 m/s -> 0.10
  ASSERT_EQ(v.sensors.size(), 2u);
  EXPECT_EQ(v.sensors[0].type_name, "radar");
  EXPECT_EQ(v.sensors[0].area_kind, "vehicleSensor");
  EXPECT_NEAR(*v.sensors[0].range_m, 150.0, 1e-9);
  EXPECT_NEAR(*v.sensors[0].region_confidence, 0.9, 1e-12);
  EXPECT_EQ(v.sensors[1].type_name, "monovideo");
  const auto& vs =
      std::get<cpm::v1::VehicleSensor>(m.cpm.cpmParameters.sensorInformationContainer->at(0).detectionArea);
  EXPECT_EQ(vs.zSensorOffset, 50);
  EXPECT_EQ(vs.vehicleSensorPropertyList.at(0).horizontalOpeningAngleStart, 3300);  // -30 deg
  EXPECT_EQ(vs.vehicleSensorPropertyList.at(0).horizontalOpeningAngleEnd, 300);

  ASSERT_EQ(v.objects.size(), 2u);
  EXPECT_EQ(m.cpm.cpmParameters.numberOfPerceivedObjects, 2);
  const auto& o = v.objects[0];
  EXPECT_EQ(o.id, 12);
  EXPECT_NEAR(o.measurement_time_offset_s, -0.04, 1e-12);
  EXPECT_NEAR(*o.age_s, 1.2, 1e-12);
  near_value(o.x_m, 25.3, 0.01, 1, "x");
  conf_ok(o.x_m->conf95, 0.3, cf::v1::kDistanceConfidence, "x");
  EXPECT_NEAR(*o.x_m->conf95, 0.59, 1e-12);  // 1.96 x 0.3 = 0.588
  conf_ok(o.y_m->conf95, 0.2, cf::v1::kDistanceConfidence, "y");
  near_value(o.vx_mps, -2.5, 0.01, 1, "vx");
  conf_ok(o.vy_mps->conf95, 0.3, cf::v1::kSpeedConfidence, "vy");
  near_value(o.ax_mps2, -0.5, 0.1, 1, "ax");
  conf_ok(o.ax_mps2->conf95, 0.3, cf::v1::kAccelerationConfidence, "ax");
  near_angle(o.yaw_deg, 178.0, 1, "yaw");
  conf_ok(o.yaw_deg->conf95, 2.0, cf::v1::kAngleConfidence, "yaw");
  near_value(o.size_x_m, 4.6, 0.1, 1, "size x");
  conf_ok(o.size_x_m->conf95, 0.2, cf::v1::kObjectDimensionConfidence, "size x");
  EXPECT_FALSE(o.size_z_m->conf95.has_value());
  ASSERT_EQ(o.classes.size(), 2u);
  EXPECT_EQ(o.classes[0].name, "vehicle/passengerCar");
  EXPECT_NEAR(*o.classes[0].confidence, 0.85, 1e-12);
  EXPECT_EQ(o.classes[1].name, "vehicle/lightTruck");
  EXPECT_NEAR(*o.quality, 0.9, 1e-12);
  EXPECT_EQ(o.sensor_ids, (std::vector<int>{1, 2}));
  const auto& p = v.objects[1];
  EXPECT_FALSE(p.z_m->conf95.has_value());  // sigma null
  EXPECT_EQ(p.classes.at(0).name, "person/pedestrian");
  EXPECT_FALSE(p.quality.has_value());  // objectConfidence absent: DEFAULT 0 unknown
}

TEST(PhysicalDocs, V2ExampleReadsBack) {
  json j = example(2);
  auto t = trip(j);
  ASSERT_TRUE(t);
  const auto& m = std::get<cpm::v2::CollectivePerceptionMessage>(t->decoded);
  const auto& v = t->view;
  EXPECT_EQ(m.header.protocolVersion, 2);
  EXPECT_EQ(m.payload.managementContainer.referenceTime, 631152000250LL);
  EXPECT_FALSE(v.station_type.has_value());
  // ellipse95 given: 0.5 x 0.3 m at 45 deg
  EXPECT_NEAR(*v.reference_position.semi_major_m, 0.5, 1e-12);
  EXPECT_NEAR(*v.reference_position.semi_minor_m, 0.3, 1e-12);
  EXPECT_NEAR(*v.reference_position.semi_major_orientation_deg, 45.0, 1e-12);
  EXPECT_EQ(v.reference_position.altitude_m->conf95, 1.0);  // 0.588 m -> alt-001-00
  EXPECT_EQ(v.originating_station, cpm::OriginatingStation::rsu);
  ASSERT_EQ(v.sensors.size(), 2u);
  EXPECT_EQ(v.sensors[0].type_name, "lidar");
  EXPECT_EQ(v.sensors[0].area_kind, "radial");
  EXPECT_EQ(v.sensors[1].type_name, "monovideo");
  EXPECT_NEAR(*v.sensors[0].region_confidence, 0.95, 1e-12);

  ASSERT_EQ(v.objects.size(), 2u);
  const auto& o = v.objects[0];
  EXPECT_EQ(o.id, 301);
  EXPECT_NEAR(o.measurement_time_offset_s, -0.025, 1e-12);
  near_value(o.x_m, 12.4, 0.01, 2, "x");
  EXPECT_NEAR(*o.x_m->conf95, 0.40, 1e-12);
  conf_ok(o.y_m->conf95, 0.3, cf::v2::kCoordinateConfidence, "y");
  conf_ok(o.z_m->conf95, 0.1, cf::v2::kCoordinateConfidence, "z");
  near_value(o.vx_mps, 8.3, 0.01, 2, "vx");
  conf_ok(o.vy_mps->conf95, 0.15, cf::v2::kSpeedConfidence, "vy");
  conf_ok(o.ax_mps2->conf95, 0.2, cf::v2::kAccelerationConfidence, "ax");
  near_angle(o.yaw_deg, 357.2, 2, "yaw");
  EXPECT_NEAR(*o.yaw_deg->conf95, 3.0, 1e-12);
  near_value(o.yaw_rate_deg_per_s, -3.0, 1.0, 2, "yaw rate");
  EXPECT_EQ(*o.yaw_rate_deg_per_s->conf95, 2.0);  // 1.96 deg/s -> degSec-02
  near_value(o.size_z_m, 1.45, 0.1, 2, "size z");
  conf_ok(o.size_z_m->conf95, 0.1, cf::v2::kObjectDimensionConfidence, "size z");
  EXPECT_EQ(o.classes.at(0).name, "vehicle/passengerCar");
  EXPECT_NEAR(*o.quality, 12.0 / 15.0, 1e-12);
  // correlation matrices: position (x, y, z) and velocity (x, y)
  const auto& po =
      std::get<cpm::v2::PerceivedObjectContainer>(m.payload.cpmContainers.back().containerData).perceivedObjects.at(0);
  ASSERT_TRUE(po.lowerTriangularCorrelationMatrices);
  ASSERT_EQ(po.lowerTriangularCorrelationMatrices->size(), 2u);
  const auto& pm = po.lowerTriangularCorrelationMatrices->at(0);
  EXPECT_EQ(pm.componentsIncludedIntheMatrix.size, 13u);
  for (std::size_t b = 0; b < 13; ++b) EXPECT_EQ(pm.componentsIncludedIntheMatrix.bit(b), b < 3) << b;
  ASSERT_EQ(pm.matrix.size(), 2u);
  EXPECT_EQ(pm.matrix[0], (std::vector<std::int64_t>{20, 0}));  // 0.012 / (0.2 x 0.3)
  EXPECT_EQ(pm.matrix[1], (std::vector<std::int64_t>{0}));
  const auto& vm = po.lowerTriangularCorrelationMatrices->at(1);
  for (std::size_t b = 0; b < 13; ++b) EXPECT_EQ(vm.componentsIncludedIntheMatrix.bit(b), b == 3 || b == 4) << b;
  EXPECT_EQ(vm.matrix.at(0), (std::vector<std::int64_t>{-33}));  // -0.01 / (0.2 x 0.15)
  const auto& w = v.objects[1];
  ASSERT_EQ(w.classes.size(), 2u);
  EXPECT_EQ(w.classes[0].name, "vru/pedestrian/road-worker");
  EXPECT_EQ(w.classes[1].name, "vru/bicyclistAndLightVruVehicle/bicyclist");
  const auto& wo =
      std::get<cpm::v2::PerceivedObjectContainer>(m.payload.cpmContainers.back().containerData).perceivedObjects.at(1);
  EXPECT_FALSE(wo.lowerTriangularCorrelationMatrices.has_value());  // sigmas only
}

// ---------------------------------------------------------------- errors --

namespace {

void expect_error(json j, const std::string& path, const std::string& fragment) {
  auto r = cpm::craft::physical_to_message(j);
  ASSERT_FALSE(r) << "no error for " << path;
  EXPECT_EQ(r.error->path, path) << r.error->to_string();
  EXPECT_NE(r.error->message.find(fragment), std::string::npos) << r.error->to_string();
}

}  // namespace

TEST(PhysicalErrors, NameTheMember) {
  json v1 = example(1), v2 = example(2);
  {
    json j = v1;
    j.erase("stationId");
    expect_error(j, "", "missing required member \"stationId\"");
  }
  {
    json j = v1;
    j["version"] = 3;
    expect_error(j, "version", "outside");
  }
  {
    json j = v1;
    j["perceivedObjects"][1]["positon"] = j["perceivedObjects"][1]["position"];
    expect_error(j, "perceivedObjects[1].positon", "unknown member \"positon\"");
  }
  {
    json j = v1;
    j["perceivedObjects"][0]["velocity"]["sigma_mps"] = {0.1, 0.2, 0.3};
    expect_error(j, "perceivedObjects[0].velocity.sigma_mps", "expected 2 elements, got 3");
  }
  {
    json j = v1;
    j["perceivedObjects"][0]["position"]["covariance_m2"] = {{0.09, 0.1}, {0.1, 0.04}};
    expect_error(j, "perceivedObjects[0].position.covariance_m2", "not a covariance matrix");
  }
  {
    json j = v1;
    j["perceivedObjects"][0]["position"]["x_m"] = "25";
    expect_error(j, "perceivedObjects[0].position.x_m", "expected a number, got a string");
  }
  {
    json j = v1;
    j["perceivedObjects"][0]["position"]["x_m"] = 2000;
    expect_error(j, "perceivedObjects[0].position.x_m", "outside the range of DistanceValue");
  }
  {
    json j = v1;
    j["perceivedObjects"][0]["velocity"]["sigma_mps"][1] = -0.1;
    expect_error(j, "perceivedObjects[0].velocity.sigma_mps[1]", "must be >= 0");
  }
  {
    json j = v1;
    j["perceivedObjects"][0]["yawRate"] = {{"value_degps", 1}};
    expect_error(j, "perceivedObjects[0].yawRate", "not carried by a v1 CPM");
  }
  {
    json j = v2;
    j["stationType"] = "roadSideUnit";
    expect_error(j, "stationType", "not carried by a v2 CPM");
  }
  {
    json j = v1;
    j.erase("stationType");
    expect_error(j, "", "missing required member \"stationType\"");
  }
  {
    json j = v1;
    j["stationType"] = "car";
    expect_error(j, "stationType", "unknown StationType \"car\"");
  }
  {
    json j = v1;
    j["sensors"][0]["type"] = "sonar";
    expect_error(j, "sensors[0].type", "unknown SensorType");
  }
  {
    json j = v2;
    j["sensors"][0]["type"] = "fusion";  // v1 only
    expect_error(j, "sensors[0].type", "unknown SensorType \"fusion\"");
  }
  {
    json j = v2;
    j["perceivedObjects"][0]["classification"][0]["class"] = "unknown";
    expect_error(j, "perceivedObjects[0].classification[0].class", "ambiguous object class \"unknown\"");
  }
  {
    json j = v2;
    j["perceivedObjects"][0]["classification"][0]["class"] = "vehicle/4";
    expect_error(j, "perceivedObjects[0].classification[0].class", "is not a vehicle");
  }
  {
    json j = v2;
    j["perceivedObjects"][0]["classification"][0]["class"] = "group";
    expect_error(j, "perceivedObjects[0].classification[0]", "groupSize");
  }
  {
    json j = v1;
    j["perceivedObjects"][0]["classification"][0]["confidence"] = 1.5;
    expect_error(j, "perceivedObjects[0].classification[0].confidence", "not a confidence in 0..1");
  }
  {
    json j = v1;
    j["timestamp_s"] = 1.0;
    expect_error(j, "", "give only one of");
  }
  {
    json j = v2;
    j.erase("timestamp_s");
    expect_error(j, "", "missing the time");
  }
  {
    json j = v2;
    j["referencePosition"]["latitude_deg"] = 91;
    expect_error(j, "referencePosition.latitude_deg", "not a latitude");
  }
  {
    json j = v2;
    j["referencePosition"]["covariance_m2"] = {{1, 0}, {0, 1}};
    expect_error(j, "referencePosition", "either \"covariance_m2\" or \"ellipse95\"");
  }
  {
    json j = v1;
    j["originatingRsu"] = {{"intersectionId", 1}};
    expect_error(j, "", "at most one of \"originatingVehicle\" and \"originatingRsu\"");
  }
  {
    json j = v1;
    j.erase("originatingVehicle");
    j["originatingRsu"] = json::object();
    expect_error(j, "originatingRsu", "exactly one of");
  }
  {
    json j = v1;
    j["sensors"][0]["mounting_m"]["x"] = 1.0;  // XSensorOffset (-5000..0)
    expect_error(j, "sensors[0].mounting_m.x", "XSensorOffset");
  }
  {
    json j = v1;
    j["perceivedObjects"][0]["measurementTimeOffset_s"] = 2.0;
    expect_error(j, "perceivedObjects[0].measurementTimeOffset_s", "TimeOfMeasurement");
  }
  {
    json j = {{"version", 2},
              {"stationId", 1},
              {"timestamp_ms", 0},
              {"referencePosition", {{"latitude_deg", 0}, {"longitude_deg", 0}}}};
    expect_error(j, "", "at least one container");
  }
  expect_error(json::array(), "", "expected an object, got an array");
  {
    json j = v1;
    j["perceivedObjects"][0]["id"] = 256;
    expect_error(j, "perceivedObjects[0].id", "outside Identifier (0..255)");
  }
  {
    json j = v1;
    j["perceivedObjects"][0]["id"] = 1.5;
    expect_error(j, "perceivedObjects[0].id", "expected an integer");
  }
}

// ------------------------------------------------- explicit violations --

TEST(PhysicalSemantics, CountOverrideIsTheOnlyViolation) {
  for (int version : {1, 2}) {
    SCOPED_TRACE(version);
    json j = example(version);
    j["numberOfPerceivedObjects"] = 1;  // two objects listed
    auto r = cpm::craft::physical_to_message(j);
    ASSERT_TRUE(r) << r.error->to_string();
    auto w = cpm::validate(*r.message);
    ASSERT_EQ(w.size(), 1u) << warnings_text(w);
    EXPECT_EQ(w[0].code, cpm::Code::SemanticRule);
    EXPECT_NE(w[0].path.find("numberOfPerceivedObjects"), std::string::npos) << w[0].path;
    EXPECT_TRUE(cpm::encode(*r.message));  // non-strict encoding lets it through
    j.erase("numberOfPerceivedObjects");
    j["perceivedObjects"][1]["id"] = j["perceivedObjects"][0]["id"];
    auto dup = cpm::craft::physical_to_message(j);
    ASSERT_FALSE(dup);
    EXPECT_EQ(dup.error->path, "perceivedObjects[1].id");
    EXPECT_NE(dup.error->message.find("allowRepeatedIds"), std::string::npos);
    j["allowRepeatedIds"] = true;
    dup = cpm::craft::physical_to_message(j);
    ASSERT_TRUE(dup) << dup.error->to_string();
    w = cpm::validate(*dup.message);
    ASSERT_EQ(w.size(), 1u) << warnings_text(w);
    EXPECT_NE(w[0].message.find("repeats"), std::string::npos) << w[0].to_string();
    j["perceivedObjects"][1]["id"] = 99;
    j["sensors"][1]["id"] = j["sensors"][0]["id"];
    dup = cpm::craft::physical_to_message(j);
    ASSERT_TRUE(dup);
    EXPECT_EQ(cpm::validate(*dup.message).size(), 1u);
    j["allowRepeatedIds"] = false;
    dup = cpm::craft::physical_to_message(j);
    ASSERT_FALSE(dup);
    EXPECT_EQ(dup.error->path, "sensors[1].id");
    j["sensors"][1]["id"] = 9;
    j["numberOfPerceivedObjects"] = 40;  // more than listed (other segments): conforming
    r = cpm::craft::physical_to_message(j);
    ASSERT_TRUE(r);
    EXPECT_TRUE(cpm::validate(*r.message).empty());
  }
}

TEST(PhysicalSemantics, V2SaturatesWhereTheCddHasOutOfRangeCodes) {
  json j = example(2);
  j["perceivedObjects"][0]["velocity"]["x_mps"] = 200.0;
  j["perceivedObjects"][0]["position"]["x_m"] = -2000.0;
  j["perceivedObjects"][0]["dimensions"]["x_m"] = 30.0;
  j["perceivedObjects"][0]["velocity"]["covariance_m2ps2"] = {{4.0, 0}, {0, 0.0225}};  // sigma 2 m/s: outOfRange
  auto t = trip(j);
  ASSERT_TRUE(t);
  const auto& o = t->view.objects[0];
  EXPECT_TRUE(o.vx_mps->value_out_of_range);
  EXPECT_NEAR(o.vx_mps->value, 163.82, 1e-9);
  EXPECT_EQ(o.vx_mps->conf95, kInf);
  EXPECT_TRUE(o.x_m->value_out_of_range);
  EXPECT_TRUE(o.size_x_m->value_out_of_range);
  EXPECT_TRUE(t->warnings.empty()) << warnings_text(t->warnings);
  // v1 has no out-of-range value codes: an error
  json k = example(1);
  k["perceivedObjects"][0]["velocity"]["x_mps"] = 200.0;
  auto r = cpm::craft::physical_to_message(k);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error->path, "perceivedObjects[0].velocity.x_mps");
}

TEST(PhysicalSemantics, MinimalDocuments) {
  // v1: only what the management container needs
  json v1 = {{"version", 1},
             {"stationId", 7},
             {"stationType", 15},
             {"generationDeltaTime_ms", 65535},
             {"referencePosition", {{"latitude_deg", -33.9}, {"longitude_deg", 151.2}}}};
  auto t = trip(v1);
  ASSERT_TRUE(t);
  const auto& m = std::get<cpm::v1::CPM>(t->decoded);
  EXPECT_EQ(m.cpm.generationDeltaTime, 65535);
  EXPECT_EQ(m.cpm.cpmParameters.numberOfPerceivedObjects, 0);
  EXPECT_FALSE(m.cpm.cpmParameters.perceivedObjectContainer);
  EXPECT_FALSE(t->view.reference_position.altitude_m);                // unavailable
  EXPECT_FALSE(t->view.reference_position.semi_major_m.has_value());  // unavailable
  EXPECT_FALSE(t->view.reference_position.semi_major_orientation_deg.has_value());
  // v2: an empty object list is a container with zero objects
  json v2 = {{"version", 2},
             {"stationId", 7},
             {"timestamp_ms", 1},
             {"referencePosition", {{"latitude_deg", 0}, {"longitude_deg", -180}}},
             {"perceivedObjects", json::array()}};
  t = trip(v2);
  ASSERT_TRUE(t);
  EXPECT_NEAR(*t->view.reference_position.longitude_deg, 180.0, 1e-12);
  const auto& m2 = std::get<cpm::v2::CollectivePerceptionMessage>(t->decoded);
  ASSERT_EQ(m2.payload.cpmContainers.size(), 1u);
  EXPECT_EQ(m2.payload.cpmContainers[0].containerId, 5);
  EXPECT_TRUE(t->warnings.empty()) << warnings_text(t->warnings);
}

// ------------------------------------------------------------ property --

namespace {

double uniform(double lo, double hi) {
  auto k = *rc::gen::resize(rc::kNominalSize, rc::gen::inRange(0, 1000001));
  return lo + (hi - lo) * (k / 1e6);
}
int pick(int lo, int hi) { return *rc::gen::resize(rc::kNominalSize, rc::gen::inRange(lo, hi)); }

/// A sigma: usually inside the DE, sometimes beyond it, sometimes null.
json gen_sigma(double top) {
  switch (pick(0, 6)) {
    case 0: return nullptr;
    case 1: return uniform(top, 3 * top);
    case 2: return 0.0;
    default: return uniform(0, top);
  }
}

struct GenVec {
  json j;
  std::vector<double> v, sigma;
};

/// A vector with sigmas or a random covariance.
GenVec gen_vec(const std::array<const char*, 5>& names, double range, double sigma_top, bool allow_z) {
  GenVec g;
  int n = allow_z && pick(0, 2) ? 3 : 2;
  g.j = json::object();
  for (int i = 0; i < n; ++i) {
    g.v.push_back(uniform(-range, range));
    g.j[names[i]] = g.v.back();
  }
  if (pick(0, 2) == 0) {
    // covariance A A^T with A's entries up to sigma_top / sqrt(n)
    std::vector<double> a(n * n);
    for (auto& x : a) x = uniform(-sigma_top, sigma_top) / std::sqrt(n);
    json c = json::array();
    for (int i = 0; i < n; ++i) {
      json row = json::array();
      for (int k = 0; k < n; ++k) {
        double s = 0;
        for (int l = 0; l < n; ++l) s += a[i * n + l] * a[k * n + l];
        row.push_back(s);
      }
      c.push_back(row);
    }
    for (int i = 0; i < n; ++i) g.sigma.push_back(std::sqrt(c[i][i].get<double>()));
    g.j[names[4]] = c;
  } else {
    json s = json::array();
    for (int i = 0; i < n; ++i) {
      s.push_back(gen_sigma(sigma_top));
      g.sigma.push_back(s.back().is_null() ? kNaN : s.back().get<double>());
    }
    g.j[names[3]] = s;
  }
  return g;
}

}  // namespace

// physical -> to_message -> encode -> decode -> view: every value within one
// DE unit, every confidence >= 1.96 sigma (outOfRange exactly when too large,
// unavailable for null), no warnings.
RC_GTEST_PROP(PhysicalProperties, RoundTripThroughTheView, ()) {
  int version = pick(1, 3);
  RC_TAG(version);
  json j = {{"version", version}, {"stationId", pick(0, 1000000)}, {"timestamp_ms", pick(0, 2000000000)}};
  if (version == 1) j["stationType"] = pick(0, 16);
  double lat = uniform(-90, 90), lon = uniform(-180, 180);
  j["referencePosition"] = {{"latitude_deg", lat},
                            {"longitude_deg", lon},
                            {"altitude_m", uniform(-900, 7900)},
                            {"altitude_sigma_m", uniform(0, 120)}};
  // sometimes a horizontal covariance (semi-axes up to ~50 m: beyond SemiAxisLength too)
  std::optional<std::array<double, 3>> hcov;
  if (pick(0, 2)) {
    // L L^T of a random lower-triangular L: positive semi-definite by construction
    double l00 = uniform(0, 14), l10 = uniform(-14, 14), l11 = uniform(0, 14);
    hcov = std::array<double, 3>{l00 * l00, l00 * l10, l10 * l10 + l11 * l11};
    j["referencePosition"]["covariance_m2"] = {{(*hcov)[0], (*hcov)[1]}, {(*hcov)[1], (*hcov)[2]}};
  }
  int station = pick(0, 3);
  if (station == 1)
    j["originatingVehicle"] = {{"heading_deg", uniform(-360, 720)}, {"heading_sigma_deg", uniform(0, 8)}};
  if (station == 2) j["originatingRsu"] = {{"intersectionId", pick(0, 65536)}};

  struct Expect {
    GenVec pos, vel, acc;
    bool has_acc = false;
    double yaw = 0, yaw_sigma = 0, size = 0, size_sigma = 0;
  };
  std::vector<Expect> expect;
  json objects = json::array();
  int n = pick(0, 5);
  const double range = version == 1 ? 1300 : 1300;
  for (int i = 0; i < n; ++i) {
    Expect e;
    json o = {{"id", i}};
    e.pos = gen_vec({"x_m", "y_m", "z_m", "sigma_m", "covariance_m2"}, range, version == 1 ? 0.6 : 25, true);
    o["position"] = e.pos.j;
    e.vel = gen_vec({"x_mps", "y_mps", "z_mps", "sigma_mps", "covariance_m2ps2"}, 160, 0.7, true);
    o["velocity"] = e.vel.j;
    if (pick(0, 2)) {
      e.has_acc = true;
      e.acc = gen_vec({"x_mps2", "y_mps2", "z_mps2", "sigma_mps2", "covariance_m2ps4"}, 15.8, 5.5, true);
      o["acceleration"] = e.acc.j;
    }
    e.yaw = uniform(-360, 720);
    e.yaw_sigma = uniform(0, 7);
    o["yaw"] = {{"angle_deg", e.yaw}, {"sigma_deg", e.yaw_sigma}};
    e.size = uniform(0, version == 1 ? 100 : 25);
    e.size_sigma = uniform(0, version == 1 ? 0.55 : 1.6);
    o["dimensions"] = {{"x_m", e.size}, {"x_sigma_m", e.size_sigma}};
    o["measurementTimeOffset_s"] = uniform(-1.4, 1.4);
    objects.push_back(o);
    expect.push_back(e);
  }
  if (version == 2 || n > 0) j["perceivedObjects"] = objects;

  auto r = cpm::craft::physical_to_message(j);
  if (!r) RC_FAIL(r.error->to_string() + " in " + j.dump());
  RC_ASSERT(cpm::validate(*r.message).empty());
  auto e = cpm::encode(*r.message);
  RC_ASSERT(e.bytes.has_value());
  // Encoded in CDD 3.1 (the default); read so, as a receiver told the dialect would
  // (an auto read may find a pedestrian's bits complete in 4.x too: ambiguous-dialect).
  auto d = cpm::decode(*e.bytes, cpm::DecodeOptions{.cdd = cpm::Cdd::V2_1_1});
  RC_ASSERT(d.message.has_value());
  RC_ASSERT(d.warnings.empty());
  auto v = cpm::view(*d.message);

  // Run the GoogleTest checks and turn any failure into a RapidCheck failure.
  auto failures_before = ::testing::UnitTest::GetInstance()->current_test_info()->result()->total_part_count();
  const auto& pos_scale = version == 1 ? cf::v1::kDistanceConfidence : cf::v2::kCoordinateConfidence;
  const auto& speed_scale = version == 1 ? cf::v1::kSpeedConfidence : cf::v2::kSpeedConfidence;
  const auto& acc_scale = version == 1 ? cf::v1::kAccelerationConfidence : cf::v2::kAccelerationConfidence;
  const auto& dim_scale = version == 1 ? cf::v1::kObjectDimensionConfidence : cf::v2::kObjectDimensionConfidence;
  EXPECT_NEAR(*v.reference_position.latitude_deg, lat, 0.5e-7 + 1e-12);
  EXPECT_NEAR(*v.reference_position.longitude_deg, lon == -180 ? 180 : lon, 0.5e-7 + 1e-12);
  conf_ok(v.reference_position.altitude_m->conf95, j["referencePosition"]["altitude_sigma_m"].get<double>(),
          version == 1 ? cf::v1::kAltitudeConfidence : cf::v2::kAltitudeConfidence, "altitude");
  if (hcov) {
    auto [ee, en, nn] = *hcov;
    double mid = (ee + nn) / 2, rad = std::hypot((ee - nn) / 2, en);
    double a_true = cf::k2_95 * std::sqrt(mid + rad);
    cf::EllipseCodes codes = std::visit(
        [](const auto& msg) {
          const auto& e = [&]() -> const auto& {
            if constexpr (std::is_same_v<std::decay_t<decltype(msg)>, cpm::v1::CPM>)
              return msg.cpm.cpmParameters.managementContainer.referencePosition.positionConfidenceEllipse;
            else
              return msg.payload.managementContainer.referencePosition.positionConfidenceEllipse;
          }
          ();
          return cf::EllipseCodes{static_cast<int>(e.semiMajorConfidence), static_cast<int>(e.semiMinorConfidence),
                                  static_cast<int>(e.semiMajorOrientation)};
        },
        *d.message);
    const auto& axis = version == 1 ? cf::v1::kSemiAxisLength : cf::v2::kSemiAxisLength;
    auto b = cf::from_ellipse(axis, codes);
    if (a_true > 40.93 * (1 + 1e-12)) {
      EXPECT_EQ(*v.reference_position.semi_major_m, kInf);
    } else if (b.kind == cf::Kind::value) {
      // the sent ellipse's covariance bound minus the true covariance is PSD
      double dee = b.covariance_upper.ee - ee, den = b.covariance_upper.en - en, dnn = b.covariance_upper.nn - nn;
      double tol = 1e-9 * (1 + ee + nn);
      EXPECT_GE(dee + dnn, -tol);
      EXPECT_GE(dee * dnn - den * den, -tol * (1 + std::abs(dee) + std::abs(dnn)));
      EXPECT_GE(*v.reference_position.semi_major_m, a_true - 1e-9);
    }
  }
  if (station == 1) {
    near_angle(v.heading_deg, j["originatingVehicle"]["heading_deg"].get<double>(), 1, "heading");  // nearest in both
    conf_ok(v.heading_deg->conf95, j["originatingVehicle"]["heading_sigma_deg"].get<double>(),
            version == 1 ? cf::v1::kHeadingConfidence : cf::v2::kWgs84AngleConfidence, "heading");
  }
  EXPECT_EQ(v.objects.size(), static_cast<std::size_t>(n));
  for (int i = 0; i < n && i < static_cast<int>(v.objects.size()); ++i) {
    const auto& o = v.objects[i];
    const auto& x = expect[i];
    std::string at = "object " + std::to_string(i);
    const std::optional<Measured>* p[] = {&o.x_m, &o.y_m, &o.z_m};
    for (std::size_t k = 0; k < x.pos.v.size(); ++k) {
      near_value(*p[k], x.pos.v[k], 0.01, version, at + " position");
      if (*p[k]) conf_ok((*p[k])->conf95, x.pos.sigma[k], pos_scale, at + " position");
    }
    if (version == 2 && x.pos.j.contains("covariance_m2")) {
      const auto& po =
          std::get<cpm::v2::PerceivedObjectContainer>(
              std::get<cpm::v2::CollectivePerceptionMessage>(*d.message).payload.cpmContainers.back().containerData)
              .perceivedObjects.at(i);
      const auto& c = x.pos.j["covariance_m2"];
      double rho = c[1][0].get<double>() / std::sqrt(c[0][0].get<double>() * c[1][1].get<double>());
      if (x.pos.v.size() == 2 && std::isfinite(rho) && c[1][0].get<double>() != 0) {
        EXPECT_TRUE(po.lowerTriangularCorrelationMatrices.has_value()) << at;
        if (po.lowerTriangularCorrelationMatrices) {
          const auto& cell = po.lowerTriangularCorrelationMatrices->at(0).matrix.at(0).at(0);
          EXPECT_NEAR(cell / 100.0, rho, 0.005 + 1e-9) << at;
        }
      }
    }
    const std::optional<Measured>* q[] = {&o.vx_mps, &o.vy_mps, &o.vz_mps};
    for (std::size_t k = 0; k < x.vel.v.size(); ++k) {
      near_value(*q[k], x.vel.v[k], 0.01, version, at + " velocity");
      if (*q[k]) conf_ok((*q[k])->conf95, x.vel.sigma[k], speed_scale, at + " velocity");
    }
    if (x.has_acc) {
      const std::optional<Measured>* a[] = {&o.ax_mps2, &o.ay_mps2, &o.az_mps2};
      for (std::size_t k = 0; k < x.acc.v.size(); ++k) {
        near_value(*a[k], x.acc.v[k], 0.1, version, at + " acceleration");
        if (*a[k]) conf_ok((*a[k])->conf95, x.acc.sigma[k], acc_scale, at + " acceleration");
      }
    }
    near_angle(o.yaw_deg, x.yaw, version, at + " yaw");
    if (o.yaw_deg)
      conf_ok(o.yaw_deg->conf95, x.yaw_sigma, version == 1 ? cf::v1::kAngleConfidence : cf::v2::kAngleConfidence,
              at + " yaw");
    if (version == 2 && x.size <= 0.1) {
      EXPECT_NEAR(o.size_x_m->value, 0.1, 1e-9) << at;  // the smallest ObjectDimensionValue
    } else {
      near_value(o.size_x_m, x.size, 0.1, version, at + " size");
    }
    if (o.size_x_m) conf_ok(o.size_x_m->conf95, x.size_sigma, dim_scale, at + " size");
  }
  auto failures_after = ::testing::UnitTest::GetInstance()->current_test_info()->result()->total_part_count();
  if (failures_after != failures_before) RC_FAIL("see the GoogleTest failures above; input " + j.dump());
}

// objectAge is DeltaTimeMilliSecondSigned (0..2047) in v2: a negative age is
// an input error naming the member, not an encoder failure later.
TEST(PhysicalErrors, NegativeAgeIsRefusedInBothVersions) {
  for (int version : {1, 2}) {
    SCOPED_TRACE(version);
    json j = example(version);
    j["perceivedObjects"][0]["age_s"] = -0.5;
    auto r = cpm::craft::physical_to_message(j);
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error->path, "perceivedObjects[0].age_s");
    j["perceivedObjects"][0]["age_s"] = 0.0;
    EXPECT_TRUE(cpm::craft::physical_to_message(j));
  }
}

// An integer beyond 64 bits is reported with its own digits, as before the
// model existed (the reader passes it on clamped).
TEST(PhysicalErrors, HugeIntegersKeepTheirDigits) {
  json j = example(2);
  j["perceivedObjects"][0]["id"] = 18446744073709551615u;
  auto r = cpm::craft::physical_to_message(j);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error->to_string(),
            "physical input: perceivedObjects[0].id: 18446744073709551615 is outside Identifier2B (0..65535)");
}

// The front end gives the model; converting it gives what the JSON gives.
TEST(PhysicalDocs, FrontEndGivesTheModel) {
  for (int version : {1, 2}) {
    auto d = cpm::craft::read_physical(example(version));
    ASSERT_TRUE(d.model) << d.error->to_string();
    EXPECT_EQ(d.model->index(), static_cast<std::size_t>(version - 1));
    auto m = std::visit([](const auto& c) { return cpm::physical::to_message(c); }, *d.model);
    auto j = cpm::craft::physical_to_message(example(version));
    ASSERT_TRUE(m && j);
    EXPECT_TRUE(*m.message == *j.message);
  }
}
