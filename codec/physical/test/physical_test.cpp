// The typed SI model -> CPM, filled as a program fills it: quantisation of
// both versions (v1 nearest, v2 the CDD's bins and out-of-range codes),
// covariances to confidences and correlations, the checks of values and
// consistency with their JSON paths, the explicit semantic overrides, and a
// RapidCheck property over random models of both versions through encode,
// decode and the SI view. The JSON front end is tested in tools/cpm-craft.
#include "cpm/physical.hpp"

#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <limits>

#include "cpm/confidence.hpp"
#include "cpm/view.hpp"

namespace cf = cpm::confidence;
namespace ph = cpm::physical;
using cpm::Measured;
using cpm::PerceptionView;

namespace {

/// Encoded in CDD 3.1 (the default) and read so, as a receiver told the dialect would.
cpm::DecodeOptions dialect_3_1() {
  cpm::DecodeOptions o;
  o.cdd = cpm::Cdd::V2_1_1;
  return o;
}

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// to_message -> encode -> decode (told the dialect) -> view; fails the test on any error or warning.
template <class C>
std::optional<std::pair<cpm::Message, PerceptionView>> trip(const C& c) {
  auto r = ph::to_message(c);
  if (!r) {
    ADD_FAILURE() << r.error->to_string();
    return std::nullopt;
  }
  EXPECT_TRUE(cpm::validate(*r.message).empty());
  auto e = cpm::encode(*r.message);
  if (!e) {
    ADD_FAILURE() << e.error->to_string();
    return std::nullopt;
  }
  auto d = cpm::decode(*e.bytes, dialect_3_1());
  if (!d) {
    ADD_FAILURE() << d.error->to_string();
    return std::nullopt;
  }
  EXPECT_TRUE(d.warnings.empty());
  EXPECT_TRUE(*d.message == *r.message);
  return std::pair{*d.message, cpm::view(*d.message)};
}

template <class C>
void expect_error(const C& c, const std::string& path, const std::string& fragment) {
  auto r = ph::to_message(c);
  ASSERT_FALSE(r) << "no error for " << path;
  EXPECT_EQ(r.error->path, path) << r.error->to_string();
  EXPECT_NE(r.error->message.find(fragment), std::string::npos) << r.error->to_string();
}

/// The v2 example of docs/physical-input.md, as a program fills it.
ph::v2::Cpm rsu_v2() {
  ph::v2::Cpm c;
  c.station_id = 900001;
  c.timestamp_ms = 631152000250;
  c.reference_position = {.latitude_deg = 52.52, .longitude_deg = 13.405, .altitude_m = 34.0, .altitude_sigma_m = 0.3};
  c.reference_position.ellipse95 = ph::Ellipse95{0.5, 0.3, 45.0};
  c.originating_rsu = ph::OriginatingRsu{.intersection_id = 301, .region = 7};
  ph::v2::Sensor lidar;
  lidar.id = 1;
  lidar.type = *ph::sensor_type("lidar", 2);
  lidar.range_m = 120;
  lidar.horizontal_opening_angle_deg = {{0, 180}};
  lidar.mounting_m = ph::Mounting{0, 0, 6.5};
  lidar.region_confidence = 0.95;
  c.sensors.push_back(lidar);
  ph::v2::Object car;
  car.id = 301;
  car.measurement_time_offset_s = -0.025;
  car.position = {.x_m = 12.4, .y_m = -7.9, .z_m = 0.4, .covariance_m2 = {0.04, 0.012, 0, 0.012, 0.09, 0, 0, 0, 0.01}};
  car.velocity = ph::Velocity{.x_mps = 8.3, .y_mps = -0.4, .sigma_mps = {0.2, std::nullopt}};
  car.yaw_deg = 357.2;
  car.yaw_sigma_deg = 1.5;
  car.yaw_rate_deg_per_s = -3.0;
  car.yaw_rate_sigma_deg_per_s = 1.0;
  car.size_x_m = 4.4;
  car.size_x_sigma_m = 0.15;
  car.classes = {{"passengerCar", 0.9, std::nullopt}};
  car.quality = 0.8;
  car.sensor_ids = {1};
  c.objects.push_back(car);
  ph::v2::Object worker;
  worker.id = 302;
  worker.position = {.x_m = -3.5, .y_m = 10.2, .sigma_m = {0.1, 0.1}};
  worker.classes = {{"vru/pedestrian/road-worker", 0.6, std::nullopt}, {"group", std::nullopt, 3}};
  c.objects.push_back(worker);
  return c;
}

/// A v1 vehicle with one radar and one object.
ph::v1::Cpm car_v1() {
  ph::v1::Cpm c;
  c.station_id = 4711;
  c.station_type = *ph::station_type("passengerCar");
  c.timestamp_ms = 600000000123;
  c.reference_position = {.latitude_deg = 48.1372, .longitude_deg = 11.5756};
  c.reference_position.covariance_m2 = {{0.25, 0.05, 0.05, 0.16}};
  c.originating_vehicle = ph::v1::OriginatingVehicle{92.5, 0.4, 13.9, 0.05};
  ph::v1::Sensor radar;
  radar.id = 1;
  radar.type = *ph::sensor_type("radar", 1);
  radar.range_m = 150;
  radar.horizontal_opening_angle_deg = {{-30, 30}};
  radar.mounting_m = ph::Mounting{0, 0, 0.5};
  c.sensors.push_back(radar);
  ph::v1::Object o;
  o.id = 12;
  o.measurement_time_offset_s = -0.04;
  o.age_s = 1.2;
  o.position = {.x_m = 25.3, .y_m = -3.1, .covariance_m2 = {0.09, 0.01, 0.01, 0.04}};
  o.velocity = ph::Velocity{.x_mps = -2.5, .y_mps = 0.1, .sigma_mps = {0.2, 0.3}};
  o.classes = {{"vehicle/passengerCar", 0.85, std::nullopt}};
  o.sensor_ids = {1};
  c.objects.push_back(o);
  return c;
}

}  // namespace

TEST(PhysicalModel, V2ContentReadsBack) {
  auto t = trip(rsu_v2());
  ASSERT_TRUE(t);
  const auto& v = t->second;
  EXPECT_EQ(v.version, 2);
  EXPECT_EQ(v.station_id, 900001u);
  EXPECT_EQ(v.originating_station, cpm::OriginatingStation::rsu);
  EXPECT_NEAR(v.reference_time_s, 631152000.25, 1e-9);
  ASSERT_EQ(v.objects.size(), 2u);
  const auto& o = v.objects[0];
  EXPECT_NEAR(o.x_m->value, 12.40, 1e-9);
  EXPECT_NEAR(*o.x_m->conf95, 0.40, 1e-9);  // 1.96 x 0.2 = 0.392 -> 0.40
  EXPECT_NEAR(o.yaw_deg->value, 357.2, 1e-9);
  EXPECT_NEAR(*o.yaw_deg->conf95, 3.0, 1e-9);  // 1.96 x 1.5 = 2.94 -> 3.0
  EXPECT_NEAR(o.measurement_time_offset_s, -0.025, 1e-12);
  EXPECT_FALSE(o.vy_mps->conf95.has_value());  // sigma unknown: unavailable
  EXPECT_EQ(o.classes.at(0).name, "vehicle/passengerCar");
  EXPECT_EQ(v.objects[1].classes.at(0).name, "vru/pedestrian/road-worker");
  EXPECT_EQ(v.objects[1].classes.at(1).name, "group");
  // rho_xy = 0.012 / (0.2 x 0.3) = 0.2 -> CorrelationCellValue 20
  const auto& m = std::get<cpm::v2::CollectivePerceptionMessage>(t->first);
  const auto& po =
      std::get<cpm::v2::PerceivedObjectContainer>(m.payload.cpmContainers.back().containerData).perceivedObjects[0];
  ASSERT_TRUE(po.lowerTriangularCorrelationMatrices);
  EXPECT_EQ(po.lowerTriangularCorrelationMatrices->at(0).matrix.at(0).at(0), 20);
  ASSERT_EQ(v.sensors.size(), 1u);
  EXPECT_EQ(v.sensors[0].type_name, "lidar");
  EXPECT_EQ(v.sensors[0].area_kind, "radial");
  EXPECT_NEAR(*v.sensors[0].region_confidence, 0.95, 1e-9);
}

TEST(PhysicalModel, V1ContentReadsBack) {
  auto t = trip(car_v1());
  ASSERT_TRUE(t);
  const auto& v = t->second;
  EXPECT_EQ(v.version, 1);
  EXPECT_EQ(v.station_type, 5);
  EXPECT_EQ(v.originating_station, cpm::OriginatingStation::vehicle);
  EXPECT_NEAR(v.reference_time_s, (600000000123 % 65536) / 1000.0, 1e-9);
  EXPECT_NEAR(v.heading_deg->value, 92.5, 1e-9);
  ASSERT_EQ(v.objects.size(), 1u);
  const auto& o = v.objects[0];
  EXPECT_NEAR(o.x_m->value, 25.3, 1e-9);
  EXPECT_NEAR(*o.x_m->conf95, 0.59, 1e-9);  // 1.96 x 0.3 = 0.588 -> 0.59
  EXPECT_NEAR(o.vx_mps->value, -2.5, 1e-9);
  EXPECT_NEAR(*o.age_s, 1.2, 1e-9);
  EXPECT_NEAR(o.measurement_time_offset_s, -0.04, 1e-12);
  EXPECT_EQ(v.sensors.at(0).area_kind, "vehicleSensor");
}

TEST(PhysicalModel, RoundingPerVersion) {
  // 0.014 m: v1 nearest 0.01, v2 the bin above, 0.02
  auto v1 = car_v1();
  v1.objects[0].position.x_m = 0.014;
  auto v2 = rsu_v2();
  v2.objects[0].position.x_m = 0.014;
  auto a = trip(v1), b = trip(v2);
  ASSERT_TRUE(a && b);
  EXPECT_NEAR(a->second.objects[0].x_m->value, 0.01, 1e-12);
  EXPECT_NEAR(b->second.objects[0].x_m->value, 0.02, 1e-12);
  // beyond the range: v2 saturates to its out-of-range code, v1 refuses
  v2.objects[0].velocity->x_mps = 200;
  v2.objects[0].size_x_m = 30;
  b = trip(v2);
  ASSERT_TRUE(b);
  EXPECT_TRUE(b->second.objects[0].vx_mps->value_out_of_range);
  EXPECT_TRUE(b->second.objects[0].size_x_m->value_out_of_range);
  v1.objects[0].position.x_m = 2000;
  expect_error(v1, "perceivedObjects[0].position.x_m", "outside the range of DistanceValue");
  // a sigma too large for its DE: outOfRange (+inf), unknown: unavailable
  v2 = rsu_v2();
  v2.objects[1].position.sigma_m = {50.0, kNaN};
  b = trip(v2);
  ASSERT_TRUE(b);
  EXPECT_EQ(*b->second.objects[1].x_m->conf95, kInf);
  EXPECT_FALSE(b->second.objects[1].y_m->conf95.has_value());
}

TEST(PhysicalModel, ValuesAreChecked) {
  {
    auto c = car_v1();
    c.objects[0].velocity->sigma_mps = {0.1, 0.2, 0.3};
    expect_error(c, "perceivedObjects[0].velocity.sigma_mps", "expected 2 elements, got 3");
  }
  {
    auto c = car_v1();
    c.objects[0].velocity->sigma_mps[1] = -0.1;
    expect_error(c, "perceivedObjects[0].velocity.sigma_mps[1]", "must be >= 0");
  }
  {
    auto c = car_v1();
    c.objects[0].position.covariance_m2 = {0.09, 0.1, 0.1, 0.04};
    expect_error(c, "perceivedObjects[0].position.covariance_m2", "not a covariance matrix");
  }
  {
    auto c = car_v1();
    c.objects[0].position.covariance_m2 = {0.09, 0.01, 0.01};
    expect_error(c, "perceivedObjects[0].position.covariance_m2", "expected 4 elements");
  }
  {
    auto c = car_v1();
    c.objects[0].position.sigma_m = {0.1, 0.1};
    expect_error(c, "perceivedObjects[0].position", "give either \"sigma_m\" or \"covariance_m2\"");
  }
  {
    auto c = car_v1();
    c.objects[0].position.y_m = kNaN;
    expect_error(c, "perceivedObjects[0].position.y_m", "finite");
  }
  {
    auto c = car_v1();
    c.objects[0].id = 256;
    expect_error(c, "perceivedObjects[0].id", "outside Identifier (0..255)");
  }
  {
    auto c = car_v1();
    c.station_type = 256;
    expect_error(c, "stationType", "outside StationType");
  }
  {
    auto c = car_v1();
    c.originating_rsu = ph::OriginatingRsu{.intersection_id = 1};
    expect_error(c, "", "at most one of \"originatingVehicle\" and \"originatingRsu\"");
  }
  {
    auto c = car_v1();
    c.originating_vehicle.reset();
    c.originating_rsu = ph::OriginatingRsu{};
    expect_error(c, "originatingRsu", "exactly one of");
  }
  {
    auto c = car_v1();
    c.sensors[0].mounting_m->x = 1.0;  // XSensorOffset (-5000..0)
    expect_error(c, "sensors[0].mounting_m.x", "XSensorOffset");
  }
  {
    auto c = car_v1();
    c.sensors[0].range_m.reset();
    c.sensors[0].horizontal_opening_angle_deg.reset();
    expect_error(c, "sensors[0]", "a v1 sensor needs its detection area");
  }
  {
    auto c = car_v1();
    c.objects[0].classes[0].group_size = 2;
    expect_error(c, "perceivedObjects[0].classification[0].groupSize", "not carried by a v1 CPM");
  }
  {
    auto c = car_v1();
    c.objects[0].yaw_sigma_deg = 1.0;
    expect_error(c, "perceivedObjects[0].yaw.sigma_deg", "needs \"angle_deg\"");
  }
  {
    auto c = car_v1();
    c.objects[0].size_z_sigma_m = 0.1;
    expect_error(c, "perceivedObjects[0].dimensions.z_sigma_m", "needs \"z_m\"");
  }
  {
    auto c = car_v1();
    c.objects[0].classes.assign(9, {"pedestrian", 0.5, std::nullopt});
    expect_error(c, "perceivedObjects[0].classification", "expected 1..8 elements, got 9");
  }
  {
    auto c = rsu_v2();
    c.objects[0].classes[0].name = "unknown";
    expect_error(c, "perceivedObjects[0].classification[0].class", "ambiguous object class \"unknown\"");
  }
  {
    auto c = rsu_v2();
    c.objects[1].classes[1].group_size.reset();
    expect_error(c, "perceivedObjects[1].classification[1]", "groupSize");
  }
  {
    auto c = rsu_v2();
    c.objects[0].age_s = -0.5;
    expect_error(c, "perceivedObjects[0].age_s", "objectAge");
  }
  {
    auto c = rsu_v2();
    c.reference_position.latitude_deg = 91;
    expect_error(c, "referencePosition.latitude_deg", "not a latitude");
  }
  {
    auto c = rsu_v2();
    c.reference_position.covariance_m2 = {{1, 0, 0, 1}};
    expect_error(c, "referencePosition", "either \"covariance_m2\" or \"ellipse95\"");
  }
  {
    auto c = rsu_v2();
    c.timestamp_ms = -1;
    expect_error(c, "timestamp_ms", "outside TimestampIts");
  }
  {
    ph::v2::Cpm c;  // no container
    expect_error(c, "", "at least one container");
    c.number_of_perceived_objects = 3;
    expect_error(c, "numberOfPerceivedObjects", "needs \"perceivedObjects\"");
    c.perceived_object_container = true;  // an empty container carries the count
    auto r = ph::to_message(c);
    ASSERT_TRUE(r) << r.error->to_string();
  }
}

// A v1 stationary sensor's position East/North of the reference position is its AreaRadial's
// sensorPositionOffset, in the narrowest DSRC node-XY alternative; the height is sensorHeight.
TEST(PhysicalModel, V1StationarySensorOffset) {
  ph::v1::Cpm c;
  c.station_id = 1;
  c.station_type = 15;
  c.timestamp_ms = 631152000250;
  c.reference_position = {.latitude_deg = 52.52, .longitude_deg = 13.405};
  auto& s = c.sensors.emplace_back();
  s.id = 1;
  s.type = *ph::sensor_type("lidar", 1);
  s.range_m = 50;
  s.horizontal_opening_angle_deg = {{0, 90}};
  auto area = [&](double x, double y) {
    s.mounting_m = ph::Mounting{x, y, 6.5};
    auto r = ph::to_message(c);
    EXPECT_TRUE(r) << r.error->to_string();
    return std::get<cpm::v1::AreaRadial>(
        (*std::get<cpm::v1::CPM>(*r.message).cpm.cpmParameters.sensorInformationContainer)[0].detectionArea);
  };
  auto a = area(3.2, -1.5);
  ASSERT_TRUE(a.sensorPositionOffset);
  EXPECT_EQ(a.sensorPositionOffset->nodeOffsetPointxy,
            cpm::v1::NodeOffsetPointXY(cpm::v1::NodeOffsetPointXY_node_XY1{320, -150}));
  EXPECT_FALSE(a.sensorPositionOffset->nodeOffsetPointZ);
  EXPECT_EQ(a.sensorHeight, 650);
  EXPECT_EQ(area(-20.48, 0).sensorPositionOffset->nodeOffsetPointxy,  // -2048 cm: Offset-B12's lowest
            cpm::v1::NodeOffsetPointXY(cpm::v1::NodeOffsetPointXY_node_XY3{-2048, 0}));
  EXPECT_EQ(area(0, 327.67).sensorPositionOffset->nodeOffsetPointxy,
            cpm::v1::NodeOffsetPointXY(cpm::v1::NodeOffsetPointXY_node_XY6{0, 32767}));
  EXPECT_FALSE(area(0, 0).sensorPositionOffset);  // at the reference position: not sent
  s.mounting_m = ph::Mounting{400, 0, std::nullopt};
  expect_error(c, "sensors[0].mounting_m.x", "Offset-B16");
}

TEST(PhysicalModel, ExplicitViolations) {
  auto c = rsu_v2();
  c.objects[1].id = c.objects[0].id;
  expect_error(c, "perceivedObjects[1].id", "allowRepeatedIds");
  c.allow_repeated_ids = true;
  auto r = ph::to_message(c);
  ASSERT_TRUE(r) << r.error->to_string();
  EXPECT_EQ(cpm::validate(*r.message).size(), 1u);
  auto v1 = car_v1();
  v1.number_of_perceived_objects = 0;  // one object listed
  r = ph::to_message(v1);
  ASSERT_TRUE(r);
  EXPECT_EQ(cpm::validate(*r.message).size(), 1u);
  // a region confidence "unavailable" (NaN) is sent as 101, none is not sent
  auto s = rsu_v2();
  s.sensors[0].region_confidence = kNaN;
  r = ph::to_message(s);
  ASSERT_TRUE(r);
  const auto& m = std::get<cpm::v2::CollectivePerceptionMessage>(*r.message);
  const auto& si = std::get<cpm::v2::SensorInformationContainer>(m.payload.cpmContainers[1].containerData);
  EXPECT_EQ(si.at(0).perceptionRegionConfidence, 101);
  s.sensors[0].region_confidence.reset();
  r = ph::to_message(s);
  ASSERT_TRUE(r);
  EXPECT_FALSE(std::get<cpm::v2::SensorInformationContainer>(
                   std::get<cpm::v2::CollectivePerceptionMessage>(*r.message).payload.cpmContainers[1].containerData)
                   .at(0)
                   .perceptionRegionConfidence);
}

TEST(PhysicalModel, NamesOfTheTypes) {
  EXPECT_EQ(ph::station_type("roadsideunit"), 15);
  EXPECT_EQ(ph::sensor_type("inductionLoop", 2), 8);
  EXPECT_EQ(ph::sensor_type("inductionloop", 1), 9);  // renumbered from 8 on
  EXPECT_FALSE(ph::sensor_type("fusion", 2));
  EXPECT_FALSE(ph::station_type("car"));
}

// ------------------------------------------------------------ property --

namespace {

double uniform(double lo, double hi) {
  auto k = *rc::gen::resize(rc::kNominalSize, rc::gen::inRange(0, 1000001));
  return lo + (hi - lo) * (k / 1e6);
}
int pick(int lo, int hi) { return *rc::gen::resize(rc::kNominalSize, rc::gen::inRange(lo, hi)); }

/// A sigma: usually inside the DE, sometimes beyond it, sometimes unknown.
ph::Sigma gen_sigma(double top) {
  switch (pick(0, 6)) {
    case 0: return std::nullopt;
    case 1: return uniform(top, 3 * top);
    case 2: return 0.0;
    default: return uniform(0, top);
  }
}

/// Components, and sigmas or a covariance A A^T; `sigma` gets the effective sigmas (NaN unknown).
void gen_vec(double range, double sigma_top, std::vector<double>& v, std::optional<double>& z,
             std::vector<ph::Sigma>& sig, std::vector<double>& cov, std::vector<double>& sigma) {
  std::size_t n = pick(0, 2) ? 3 : 2;
  v = {uniform(-range, range), uniform(-range, range)};
  if (n == 3) z = uniform(-range, range);
  if (pick(0, 2) == 0) {
    std::vector<double> a(n * n);
    for (auto& x : a) x = uniform(-sigma_top, sigma_top) / std::sqrt(static_cast<double>(n));
    cov.assign(n * n, 0);
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t k = 0; k < n; ++k)
        for (std::size_t l = 0; l < n; ++l) cov[i * n + k] += a[i * n + l] * a[k * n + l];
    for (std::size_t i = 0; i < n; ++i) sigma.push_back(std::sqrt(cov[i * n + i]));
  } else {
    for (std::size_t i = 0; i < n; ++i) {
      sig.push_back(gen_sigma(sigma_top));
      sigma.push_back(sig.back() ? *sig.back() : kNaN);
    }
  }
}

void near_value(const std::optional<Measured>& m, double x, double unit, int version) {
  RC_ASSERT(m.has_value());
  double d = m->value - x;
  if (version == 1)
    RC_ASSERT(std::abs(d) <= unit / 2 + 1e-9);
  else
    RC_ASSERT(d >= -1e-9 && d <= unit + 1e-9);
}

void conf_ok(const std::optional<double>& conf95, double sigma, const cf::Scale& s) {
  if (std::isnan(sigma)) {
    RC_ASSERT(!conf95.has_value());
    return;
  }
  RC_ASSERT(conf95.has_value());
  double need = cf::k1_95 * sigma;
  if (need > cf::half_width(s, s.max_code)) {
    RC_ASSERT(*conf95 == kInf);
    return;
  }
  RC_ASSERT(*conf95 >= need);
  double step = s.unit > 0 ? s.unit : *conf95;
  RC_ASSERT(*conf95 <= std::max(need + step, cf::half_width(s, s.min_code)) + 1e-12);
}

struct Expect {
  std::vector<double> pos, vel, pos_sigma, vel_sigma;
  double yaw = 0;
};

template <class C>
void fill(C& c, int version, std::vector<Expect>& expect) {
  c.station_id = static_cast<std::uint32_t>(pick(0, 1000000));
  c.timestamp_ms = pick(0, 2000000000);
  c.reference_position = {.latitude_deg = uniform(-90, 90),
                          .longitude_deg = uniform(-180, 180),
                          .altitude_m = uniform(-900, 7900),
                          .altitude_sigma_m = uniform(0, 120)};
  int n = pick(0, 5);
  for (int i = 0; i < n; ++i) {
    typename decltype(c.objects)::value_type o;
    Expect e;
    o.id = i;
    std::vector<double> v;
    gen_vec(1300, version == 1 ? 0.6 : 25, v, o.position.z_m, o.position.sigma_m, o.position.covariance_m2,
            e.pos_sigma);
    o.position.x_m = v[0];
    o.position.y_m = v[1];
    e.pos = v;
    if (o.position.z_m) e.pos.push_back(*o.position.z_m);
    ph::Velocity vel;
    gen_vec(160, 0.7, v, vel.z_mps, vel.sigma_mps, vel.covariance_m2ps2, e.vel_sigma);
    vel.x_mps = v[0];
    vel.y_mps = v[1];
    e.vel = v;
    if (vel.z_mps) e.vel.push_back(*vel.z_mps);
    o.velocity = vel;
    e.yaw = uniform(-360, 720);
    o.yaw_deg = e.yaw;
    o.yaw_sigma_deg = uniform(0, 7);
    o.measurement_time_offset_s = uniform(-1.4, 1.4);
    c.objects.push_back(o);
    expect.push_back(e);
  }
}

template <class C>
void check(const C& c, int version, const std::vector<Expect>& expect) {
  auto r = ph::to_message(c);
  if (!r) RC_FAIL(r.error->to_string());
  RC_ASSERT(cpm::validate(*r.message).empty());
  auto e = cpm::encode(*r.message);
  RC_ASSERT(e.bytes.has_value());
  auto d = cpm::decode(*e.bytes, dialect_3_1());
  RC_ASSERT(d.message.has_value());
  RC_ASSERT(d.warnings.empty());
  auto v = cpm::view(*d.message);
  RC_ASSERT(std::abs(*v.reference_position.latitude_deg - c.reference_position.latitude_deg) <= 0.5e-7 + 1e-12);
  RC_ASSERT(v.objects.size() == expect.size());
  const auto& pos_scale = version == 1 ? cf::v1::kDistanceConfidence : cf::v2::kCoordinateConfidence;
  const auto& speed_scale = version == 1 ? cf::v1::kSpeedConfidence : cf::v2::kSpeedConfidence;
  for (std::size_t i = 0; i < expect.size(); ++i) {
    const auto& o = v.objects[i];
    const std::optional<Measured>* p[] = {&o.x_m, &o.y_m, &o.z_m};
    const std::optional<Measured>* q[] = {&o.vx_mps, &o.vy_mps, &o.vz_mps};
    for (std::size_t k = 0; k < expect[i].pos.size(); ++k) {
      near_value(*p[k], expect[i].pos[k], 0.01, version);
      conf_ok((*p[k])->conf95, expect[i].pos_sigma[k], pos_scale);
    }
    for (std::size_t k = 0; k < expect[i].vel.size(); ++k) {
      near_value(*q[k], expect[i].vel[k], 0.01, version);
      conf_ok((*q[k])->conf95, expect[i].vel_sigma[k], speed_scale);
    }
    RC_ASSERT(o.yaw_deg.has_value());
  }
}

}  // namespace

// A random model -> to_message -> encode -> decode -> view: every value within
// one DE unit, every confidence >= 1.96 sigma (outOfRange exactly when too
// large, unavailable when unknown), no warnings; both versions.
RC_GTEST_PROP(PhysicalModelProperties, RoundTripThroughTheView, ()) {
  int version = pick(1, 3);
  RC_TAG(version);
  std::vector<Expect> expect;
  if (version == 1) {
    ph::v1::Cpm c;
    c.station_type = pick(0, 256);
    fill(c, 1, expect);
    check(c, 1, expect);
  } else {
    ph::v2::Cpm c;
    c.perceived_object_container = true;
    fill(c, 2, expect);
    check(c, 2, expect);
  }
}
