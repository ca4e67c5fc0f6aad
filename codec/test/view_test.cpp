// The SI view of both CPM versions: scalings, sentinels, the v2 polar
// velocity, and the interop vectors' documented values (interop/SOURCES.md).
#include "cpm/view.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <limits>
#include <numbers>

#ifndef CPM_INTEROP_DIR
#error "define CPM_INTEROP_DIR (the folder with interop/SOURCES.md's .uper files)"
#endif

namespace {

using cpm::Measured;
using cpm::PerceptionView;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kEps = 1e-9;

// Value, half-width; nullopt half-width written as NaN to keep call sites short.
void expect_measured(const std::optional<Measured>& m, double value, double conf, bool oor = false) {
  ASSERT_TRUE(m.has_value());
  EXPECT_NEAR(m->value, value, kEps);
  if (std::isnan(conf)) {
    EXPECT_FALSE(m->conf95.has_value()) << *m->conf95;
  } else {
    ASSERT_TRUE(m->conf95.has_value());
    if (std::isinf(conf))
      EXPECT_EQ(*m->conf95, conf);
    else
      EXPECT_NEAR(*m->conf95, conf, kEps);
  }
  EXPECT_EQ(m->value_out_of_range, oor);
}
constexpr double kNoConf = std::numeric_limits<double>::quiet_NaN();

cpm::Message read_vector(const std::string& name) {
  std::ifstream f(std::string(CPM_INTEROP_DIR) + "/" + name, std::ios::binary);
  EXPECT_TRUE(f) << name;
  std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(f)), {});
  auto r = cpm::decode(bytes);
  EXPECT_TRUE(r) << name << ": " << (r.error ? r.error->message : "");
  return r ? *r.message : cpm::Message{};
}

// ------------------------------------------------------------------- v1 --

cpm::v1::ReferencePosition v1_position() {
  cpm::v1::ReferencePosition rp;
  rp.latitude = 487654321;  // 0.1 microdegree
  rp.longitude = -11543210;
  rp.positionConfidenceEllipse = {250, 4094, 450};  // 2.5 m, outOfRange, 45 deg
  rp.altitude = {12345, cpm::v1::AltitudeConfidence::alt_000_50};
  return rp;
}

cpm::v1::CPM v1_message() {
  using namespace cpm::v1;
  CPM m;
  m.header = {1, 14, 4000000000LL};
  m.cpm.generationDeltaTime = 65535;
  auto& p = m.cpm.cpmParameters;
  p.managementContainer.stationType = 5;
  p.managementContainer.referencePosition = v1_position();
  OriginatingVehicleContainer ov;
  ov.heading = {3599, 126};  // 359.9 deg, confidence outOfRange
  p.stationDataContainer = ov;

  SensorInformation radar;
  radar.sensorID = 3;
  radar.type = 8;  // v1 fusion(8) (v2 renumbered: 8 is inductionLoop)
  VehicleSensor vs;
  vs.vehicleSensorPropertyList = {{800, 0, 100}, {2500, 100, 200}};  // Range 0.1 m
  radar.detectionArea = vs;
  radar.freeSpaceConfidence = 101;  // unavailable
  SensorInformation fixed;
  fixed.sensorID = 4;
  fixed.type = 2;
  AreaRadial ar;
  ar.range = 1234;
  fixed.detectionArea = ar;
  fixed.freeSpaceConfidence = 90;
  SensorInformation circle;
  circle.sensorID = 5;
  circle.type = 11;
  circle.detectionArea = AreaCircular{std::nullopt, 100};
  p.sensorInformationContainer = SensorInformationContainer{radar, fixed, circle};

  PerceivedObject o;
  o.objectID = 7;
  o.sensorIDList = SensorIdList{3, 4};
  o.timeOfMeasurement = 120;  // 120 ms before generation
  o.objectAge = 1500;
  o.objectConfidence = 85;
  o.xDistance = {-132768, 101};  // 0.01 m; confidence outOfRange
  o.yDistance = {12345, 102};    // confidence unavailable
  o.zDistance = ObjectDistanceWithConfidence{-50, 7};
  o.xSpeed = {-1234, 5};  // 0.01 m/s
  o.ySpeed = {16383, 5};  // unavailable
  o.zSpeed = SpeedExtended{1, 127};
  o.xAcceleration = LongitudinalAcceleration{-25, 3};  // 0.1 m/s^2
  o.yAcceleration = LateralAcceleration{161, 3};       // unavailable
  o.zAcceleration = VerticalAcceleration{4, 101};      // confidence outOfRange
  o.yawAngle = CartesianAngle{900, 15};
  o.planarObjectDimension1 = ObjectDimension{45, 10};   // 4.5 m +- 0.1 m (0.01 m unit in v1)
  o.planarObjectDimension2 = ObjectDimension{18, 102};  // confidence unavailable
  o.verticalObjectDimension = ObjectDimension{15, 101};
  ObjectClassDescription cls;
  cls.push_back({70, VehicleSubclass{3, 60}});
  cls.push_back({20, PersonSubclass{1, std::nullopt}});
  cls.push_back({101, OtherSubclass{1, std::nullopt}});
  cls.push_back({0, AnimalSubclass{}});
  cls.push_back({5, VehicleSubclass{200, std::nullopt}});  // unnamed subclass code
  o.classification = cls;

  PerceivedObject bare;  // every optional absent, DEFAULTs implied
  bare.objectID = 8;
  bare.timeOfMeasurement = -40;
  p.perceivedObjectContainer = PerceivedObjectContainer{o, bare};
  p.numberOfPerceivedObjects = 2;
  return m;
}

TEST(ViewV1, HeaderManagementAndStation) {
  auto v = cpm::view(v1_message());
  EXPECT_EQ(v.version, 1);
  EXPECT_EQ(v.station_id, 4000000000u);
  EXPECT_EQ(v.station_type, 5);
  EXPECT_EQ(v.originating_station, cpm::OriginatingStation::vehicle);
  EXPECT_NEAR(v.reference_time_s, 65.535, kEps);
  const auto& rp = v.reference_position;
  EXPECT_NEAR(*rp.latitude_deg, 48.7654321, kEps);
  EXPECT_NEAR(*rp.longitude_deg, -1.154321, kEps);
  expect_measured(rp.altitude_m, 123.45, 0.5);
  EXPECT_NEAR(*rp.semi_major_m, 2.5, kEps);
  EXPECT_EQ(*rp.semi_minor_m, kInf);  // SemiAxisLength outOfRange(4094)
  EXPECT_NEAR(*rp.semi_major_orientation_deg, 45.0, kEps);
  expect_measured(v.heading_deg, 359.9, kInf);
}

TEST(ViewV1, Sensors) {
  auto v = cpm::view(v1_message());
  ASSERT_EQ(v.sensors.size(), 3u);
  EXPECT_EQ(v.sensors[0].id, 3);
  EXPECT_EQ(v.sensors[0].type, 8);
  EXPECT_EQ(v.sensors[0].type_name, "fusion");
  EXPECT_EQ(v.sensors[0].area_kind, "vehicleSensor");
  EXPECT_NEAR(*v.sensors[0].range_m, 250.0, kEps);  // largest of the property list
  EXPECT_FALSE(v.sensors[0].region_confidence);
  EXPECT_EQ(v.sensors[1].type_name, "lidar");
  EXPECT_EQ(v.sensors[1].area_kind, "stationarySensorRadial");
  EXPECT_NEAR(*v.sensors[1].range_m, 123.4, kEps);
  EXPECT_NEAR(*v.sensors[1].region_confidence, 0.9, kEps);
  EXPECT_EQ(v.sensors[2].type_name, "itssaggregation");
  EXPECT_EQ(v.sensors[2].area_kind, "stationarySensorCircular");
  EXPECT_FALSE(v.sensors[2].range_m);
}

TEST(ViewV1, ObjectKinematicsAndSentinels) {
  auto v = cpm::view(v1_message());
  ASSERT_EQ(v.objects.size(), 2u);
  const auto& o = v.objects[0];
  EXPECT_EQ(o.id, 7);
  EXPECT_NEAR(o.measurement_time_offset_s, -0.12, kEps);  // sign flipped: before the reference time
  EXPECT_NEAR(*o.age_s, 1.5, kEps);
  expect_measured(o.x_m, -1327.68, kInf);
  expect_measured(o.y_m, 123.45, kNoConf);
  expect_measured(o.z_m, -0.5, 0.07);
  expect_measured(o.vx_mps, -12.34, 0.05);
  EXPECT_FALSE(o.vy_mps);  // SpeedValueExtended unavailable(16383)
  expect_measured(o.vz_mps, 0.01, kNoConf);
  EXPECT_FALSE(o.speed_mps);  // polar form is v2 only
  expect_measured(o.ax_mps2, -2.5, 0.3);
  EXPECT_FALSE(o.ay_mps2);
  expect_measured(o.az_mps2, 0.4, kInf);
  expect_measured(o.yaw_deg, 90.0, 1.5);
  EXPECT_FALSE(o.yaw_rate_deg_per_s);
  expect_measured(o.size_x_m, 4.5, 0.1);  // v1 ObjectDimensionConfidence: 0.01 m
  expect_measured(o.size_y_m, 1.8, kNoConf);
  expect_measured(o.size_z_m, 1.5, kInf);
  EXPECT_NEAR(*o.quality, 0.85, kEps);
  EXPECT_EQ(o.sensor_ids, (std::vector<int>{3, 4}));
}

TEST(ViewV1, Classification) {
  auto v = cpm::view(v1_message());
  const auto& c = v.objects[0].classes;
  ASSERT_EQ(c.size(), 5u);
  EXPECT_EQ(c[0].name, "vehicle/passengerCar");
  EXPECT_NEAR(*c[0].confidence, 0.7, kEps);
  EXPECT_EQ(c[1].name, "person/pedestrian");
  EXPECT_NEAR(*c[1].confidence, 0.2, kEps);
  EXPECT_EQ(c[2].name, "other/roadSideUnit");
  EXPECT_FALSE(c[2].confidence);  // unavailable(101)
  EXPECT_EQ(c[3].name, "animal/unknown");
  EXPECT_FALSE(c[3].confidence);  // unknown(0)
  EXPECT_EQ(c[4].name, "vehicle/200");
}

TEST(ViewV1, AbsentOptionalsAndDefaults) {
  auto v = cpm::view(v1_message());
  const auto& o = v.objects[1];
  EXPECT_EQ(o.id, 8);
  EXPECT_EQ(o.path, "cpm.cpmParameters.perceivedObjectContainer[1]");
  EXPECT_NEAR(o.measurement_time_offset_s, 0.04, kEps);
  EXPECT_FALSE(o.age_s);
  EXPECT_TRUE(o.x_m && o.y_m && o.vx_mps && o.vy_mps);  // mandatory in v1
  EXPECT_FALSE(o.z_m || o.vz_mps || o.ax_mps2 || o.yaw_deg || o.size_x_m || o.size_z_m);
  EXPECT_FALSE(o.quality);  // objectConfidence DEFAULT 0 = unknown
  EXPECT_TRUE(o.classes.empty());
  EXPECT_TRUE(o.sensor_ids.empty());
}

TEST(ViewV1, UnavailableReferencePosition) {
  auto m = v1_message();
  auto& rp = m.cpm.cpmParameters.managementContainer.referencePosition;
  rp.latitude = 900000001;
  rp.longitude = 1800000001;
  rp.positionConfidenceEllipse = {4095, 4095, 3601};
  rp.altitude = {800001, cpm::v1::AltitudeConfidence::unavailable};
  m.cpm.cpmParameters.stationDataContainer = cpm::v1::OriginatingRSUContainer{cpm::v1::IntersectionReferenceID{}};
  auto v = cpm::view(m);
  EXPECT_FALSE(v.reference_position.latitude_deg);
  EXPECT_FALSE(v.reference_position.longitude_deg);
  EXPECT_FALSE(v.reference_position.altitude_m);
  EXPECT_FALSE(v.reference_position.semi_major_m);
  EXPECT_FALSE(v.reference_position.semi_minor_m);
  EXPECT_FALSE(v.reference_position.semi_major_orientation_deg);
  EXPECT_EQ(v.originating_station, cpm::OriginatingStation::rsu);
  EXPECT_FALSE(v.heading_deg);

  rp.altitude = {100, cpm::v1::AltitudeConfidence::unavailable};
  expect_measured(cpm::view(m).reference_position.altitude_m, 1.0, kNoConf);
  rp.altitude = {800000, cpm::v1::AltitudeConfidence::outOfRange};  // v1 names no out-of-range altitude
  expect_measured(cpm::view(m).reference_position.altitude_m, 8000.0, kInf, false);
}

// ------------------------------------------------------------------- v2 --

cpm::v2::CollectivePerceptionMessage v2_message() {
  using namespace cpm::v2;
  CollectivePerceptionMessage m;
  m.header = {2, 14, 42};
  auto& mc = m.payload.managementContainer;
  mc.referenceTime = 600000000123LL;  // ms since 2004
  mc.referencePosition.latitude = -337654321;
  mc.referencePosition.longitude = 1511234567;
  mc.referencePosition.positionConfidenceEllipse = {120, 80, 3600};  // 3600 doNotUse -> nullopt
  mc.referencePosition.altitude = {800000, AltitudeConfidence::alt_200_00};

  OriginatingVehicleContainer ov;
  ov.orientationAngle = {1800, 127};  // 180 deg, confidence unavailable
  m.payload.cpmContainers.push_back({1, ov});

  SensorInformation radial;
  radial.sensorId = 1;
  radial.sensorType = 8;  // v2 inductionLoop(8)
  radial.perceptionRegionShape = Shape{RadialShape{std::nullopt, 1500, 0, 900, std::nullopt, std::nullopt}};
  radial.perceptionRegionConfidence = 95;
  SensorInformation multi;
  multi.sensorId = 2;
  multi.sensorType = 13;
  RadialShapes rs;
  rs.radialShapesList = {{300, 0, 100}, {1200, 100, 200}};
  multi.perceptionRegionShape = Shape{rs};
  multi.perceptionRegionConfidence = 101;
  SensorInformation noshape;
  noshape.sensorId = 3;
  noshape.sensorType = 31;  // no name
  m.payload.cpmContainers.push_back({3, SensorInformationContainer{radial, multi, noshape}});

  PerceivedObject polar;
  polar.objectId = 300;
  polar.measurementDeltaTime = -80;
  polar.position = {{2500, 10}, {-300, 4095}, CartesianCoordinateWithConfidence{131071, 4096}};
  // 10 m/s at 30 deg from x (East), +-0.2 m/s, +-2 deg
  polar.velocity = Velocity3dWithConfidence{VelocityPolarWithZ{{1000, 20}, {300, 20}, VelocityComponent{-16383, 126}}};
  polar.acceleration =
      Acceleration3dWithConfidence{AccelerationPolarWithZ{{20, 102}, {1800, 10}, AccelerationComponent{161, 5}}};
  polar.angles = EulerAnglesWithConfidence{{450, 127}, std::nullopt, std::nullopt};
  polar.zAngularVelocity = CartesianAngularVelocityComponent{-12, AngularSpeedConfidence::degSec_05};
  polar.objectDimensionX = ObjectDimension{45, 10};  // 4.5 m +- 1.0 m (0.1 m unit in v2)
  polar.objectDimensionY = ObjectDimension{255, 31};
  polar.objectDimensionZ = ObjectDimension{256, 1};
  polar.objectAge = 2047;
  polar.objectPerceptionQuality = 12;
  polar.sensorIdList = SequenceOfIdentifier1B{1, 2};
  ObjectClassDescription cls;
  cls.push_back({ObjectClass{std::in_place_index<0>, 5}, 60});
  cls.push_back({ObjectClass{VruProfileAndSubprofile{VruSubProfilePedestrian::unavailable}}, 30});
  cls.push_back({ObjectClass{VruProfileAndSubprofile{VruSubProfileBicyclist::e_scooter}}, 5});
  cls.push_back({ObjectClass{VruClusterInformation{}}, 101});
  cls.push_back({ObjectClass{std::in_place_index<3>, 1}, 100});  // otherSubClass singleObject
  polar.classification = cls;

  PerceivedObject cart;
  cart.measurementDeltaTime = 2047;
  cart.position = {{-131072, 1}, {0, 1}, std::nullopt};
  cart.velocity = Velocity3dWithConfidence{VelocityCartesian{{16382, 3}, {16383, 3}, std::nullopt}};
  cart.acceleration = Acceleration3dWithConfidence{AccelerationCartesian{{-160, 101}, {7, 2}, std::nullopt}};
  cart.zAngularVelocity = CartesianAngularVelocityComponent{256, AngularSpeedConfidence::degSec_01};
  cart.objectPerceptionQuality = 0;
  m.payload.cpmContainers.push_back({5, PerceivedObjectContainer{2, {polar, cart}}});

  PerceivedObject third;
  third.objectId = 9;
  m.payload.cpmContainers.push_back({5, PerceivedObjectContainer{1, {third}}});  // a second object container
  return m;
}

TEST(ViewV2, HeaderManagementAndStation) {
  auto v = cpm::view(v2_message());
  EXPECT_EQ(v.version, 2);
  EXPECT_EQ(v.station_id, 42u);
  EXPECT_FALSE(v.station_type);  // no StationType in the v2 management container
  EXPECT_EQ(v.originating_station, cpm::OriginatingStation::vehicle);
  EXPECT_NEAR(v.reference_time_s, 600000000.123, 1e-6);
  const auto& rp = v.reference_position;
  EXPECT_NEAR(*rp.latitude_deg, -33.7654321, kEps);
  EXPECT_NEAR(*rp.longitude_deg, 151.1234567, kEps);
  expect_measured(rp.altitude_m, 8000.0, 200.0, true);  // v2 postiveOutOfRange(800000)
  EXPECT_NEAR(*rp.semi_major_m, 1.2, kEps);
  EXPECT_NEAR(*rp.semi_minor_m, 0.8, kEps);
  EXPECT_FALSE(rp.semi_major_orientation_deg);
  expect_measured(v.heading_deg, 180.0, kNoConf);
}

TEST(ViewV2, Sensors) {
  auto v = cpm::view(v2_message());
  ASSERT_EQ(v.sensors.size(), 3u);
  EXPECT_EQ(v.sensors[0].type_name, "inductionLoop");  // same number as v1 "fusion"
  EXPECT_EQ(v.sensors[0].area_kind, "radial");
  EXPECT_NEAR(*v.sensors[0].range_m, 150.0, kEps);
  EXPECT_NEAR(*v.sensors[0].region_confidence, 0.95, kEps);
  EXPECT_EQ(v.sensors[1].type_name, "itsAggregation");
  EXPECT_EQ(v.sensors[1].area_kind, "radialShapes");
  EXPECT_NEAR(*v.sensors[1].range_m, 120.0, kEps);
  EXPECT_FALSE(v.sensors[1].region_confidence);
  EXPECT_EQ(v.sensors[2].type_name, "31");
  EXPECT_EQ(v.sensors[2].area_kind, "");
  EXPECT_FALSE(v.sensors[2].range_m);
}

TEST(ViewV2, PolarVelocityBecomesCartesian) {
  auto v = cpm::view(v2_message());
  ASSERT_EQ(v.objects.size(), 3u);
  const auto& o = v.objects[0];
  expect_measured(o.speed_mps, 10.0, 0.2);
  expect_measured(o.velocity_direction_deg, 30.0, 2.0);
  const double th = 30.0 * std::numbers::pi / 180.0, dth = 2.0 * std::numbers::pi / 180.0;
  expect_measured(o.vx_mps, 10.0 * std::cos(th), std::hypot(std::cos(th) * 0.2, 10.0 * std::sin(th) * dth));
  expect_measured(o.vy_mps, 10.0 * std::sin(th), std::hypot(std::sin(th) * 0.2, 10.0 * std::cos(th) * dth));
  expect_measured(o.vz_mps, -163.83, kInf, true);
  // Polar acceleration 2 m/s^2 towards 180 deg, magnitude confidence unavailable.
  expect_measured(o.ax_mps2, -2.0, kNoConf);
  expect_measured(o.ay_mps2, 0.0, kNoConf);
  EXPECT_FALSE(o.az_mps2);
}

TEST(ViewV2, ObjectFields) {
  auto v = cpm::view(v2_message());
  const auto& o = v.objects[0];
  EXPECT_EQ(o.id, 300);
  EXPECT_NEAR(o.measurement_time_offset_s, -0.08, kEps);
  EXPECT_NEAR(*o.age_s, 2.047, kEps);
  expect_measured(o.x_m, 25.0, 0.1);
  expect_measured(o.y_m, -3.0, kInf);
  expect_measured(o.z_m, 1310.71, kNoConf, true);
  expect_measured(o.yaw_deg, 45.0, kNoConf);
  expect_measured(o.yaw_rate_deg_per_s, -12.0, 5.0);
  expect_measured(o.size_x_m, 4.5, 1.0);  // v2 ObjectDimensionConfidence: 0.1 m
  expect_measured(o.size_y_m, 25.5, kInf, true);
  EXPECT_FALSE(o.size_z_m);  // ObjectDimensionValue unavailable(256)
  EXPECT_NEAR(*o.quality, 12.0 / 15.0, kEps);
  EXPECT_EQ(o.sensor_ids, (std::vector<int>{1, 2}));

  const auto& c = o.classes;
  ASSERT_EQ(c.size(), 5u);
  EXPECT_EQ(c[0].name, "vehicle/passengerCar");
  EXPECT_NEAR(*c[0].confidence, 0.6, kEps);
  EXPECT_EQ(c[1].name, "vru/pedestrian");
  EXPECT_EQ(c[2].name, "vru/bicyclistAndLightVruVehicle/e-scooter");
  EXPECT_NEAR(*c[2].confidence, 0.05, kEps);
  EXPECT_EQ(c[3].name, "group");
  EXPECT_FALSE(c[3].confidence);
  EXPECT_EQ(c[4].name, "other/singleObject");
  EXPECT_NEAR(*c[4].confidence, 1.0, kEps);
}

TEST(ViewV2, CartesianAndSaturated) {
  auto v = cpm::view(v2_message());
  const auto& o = v.objects[1];
  EXPECT_FALSE(o.id);
  EXPECT_NEAR(o.measurement_time_offset_s, 2.047, kEps);
  expect_measured(o.x_m, -1310.72, 0.01, true);
  expect_measured(o.y_m, 0.0, 0.01);
  EXPECT_FALSE(o.z_m);
  expect_measured(o.vx_mps, 163.82, 0.03, true);
  EXPECT_FALSE(o.vy_mps);  // unavailable(16383)
  EXPECT_FALSE(o.speed_mps);
  expect_measured(o.ax_mps2, -16.0, kInf, true);
  expect_measured(o.ay_mps2, 0.7, 0.2);
  EXPECT_FALSE(o.yaw_rate_deg_per_s);  // unavailable(256)
  EXPECT_EQ(o.quality, 0.0);           // noConfidence is a value, not "unavailable"
  EXPECT_EQ(v.objects[2].id, 9);       // from the second PerceivedObjectContainer
  // Paths name the container each object came from, not the flattened index.
  EXPECT_EQ(v.objects[1].path, "payload.cpmContainers[2].containerData.perceivedObjects[1]");
  EXPECT_EQ(v.objects[2].path, "payload.cpmContainers[3].containerData.perceivedObjects[0]");
}

TEST(ViewV2, PolarWithUnavailableDirectionGivesNoCartesian) {
  auto m = v2_message();
  auto& o = std::get<cpm::v2::PerceivedObjectContainer>(m.payload.cpmContainers[2].containerData).perceivedObjects[0];
  std::get<cpm::v2::VelocityPolarWithZ>(*o.velocity).velocityDirection = {3601, 10};
  auto v = cpm::view(m);
  expect_measured(v.objects[0].speed_mps, 10.0, 0.2);
  EXPECT_FALSE(v.objects[0].velocity_direction_deg);
  EXPECT_FALSE(v.objects[0].vx_mps);
  EXPECT_FALSE(v.objects[0].vy_mps);
}

// ------------------------------------------------------------- both / misc --

TEST(View, DimensionConfidenceUnitDiffersBetweenVersions) {
  cpm::v1::CPM a;
  cpm::v1::PerceivedObject o1;
  o1.planarObjectDimension1 = cpm::v1::ObjectDimension{20, 20};
  a.cpm.cpmParameters.perceivedObjectContainer = cpm::v1::PerceivedObjectContainer{o1};
  cpm::v2::CollectivePerceptionMessage b;
  cpm::v2::PerceivedObject o2;
  o2.objectDimensionX = cpm::v2::ObjectDimension{20, 20};
  b.payload.cpmContainers.push_back({5, cpm::v2::PerceivedObjectContainer{1, {o2}}});
  expect_measured(cpm::view(cpm::Message{a}).objects.at(0).size_x_m, 2.0, 0.2);
  expect_measured(cpm::view(cpm::Message{b}).objects.at(0).size_x_m, 2.0, 2.0);
}

TEST(View, MessageVariantDispatchesAndDefaultsDoNotThrow) {
  EXPECT_EQ(cpm::view(cpm::Message{cpm::v1::CPM{}}).version, 1);
  EXPECT_EQ(cpm::view(cpm::Message{cpm::v2::CollectivePerceptionMessage{}}).version, 2);
  // Codes no DE defines are reported unavailable, never guessed or thrown on.
  auto m = v2_message();
  m.payload.managementContainer.referencePosition.altitude.altitudeConfidence =
      static_cast<cpm::v2::AltitudeConfidence>(cpm::unknown_enumerator(0));
  auto& o = std::get<cpm::v2::PerceivedObjectContainer>(m.payload.cpmContainers[2].containerData).perceivedObjects[0];
  o.zAngularVelocity->confidence = static_cast<cpm::v2::AngularSpeedConfidence>(99);
  o.classification->push_back({cpm::v2::ObjectClass{cpm::UnknownAlternative{0, {}}}, 50});
  m.payload.cpmContainers.push_back({9, cpm::OpaqueValue{{1, 2, 3}}});
  cpm::PerceptionView v;
  EXPECT_NO_THROW(v = cpm::view(m));
  expect_measured(v.reference_position.altitude_m, 8000.0, kNoConf, true);
  expect_measured(v.objects[0].yaw_rate_deg_per_s, -12.0, kNoConf);
  EXPECT_EQ(v.objects[0].classes.back().name, "unknown");
}

// ------------------------------------------------------- interop vectors --

TEST(ViewInterop, VanetzaV1OneObject) {
  auto v = cpm::view(read_vector("vanetza_cpm_v1_one_object.uper"));
  EXPECT_EQ(v.version, 1);
  EXPECT_EQ(v.station_id, 1337u);
  EXPECT_EQ(v.station_type, 1);
  EXPECT_NEAR(v.reference_time_s, 0.042, kEps);  // generationDeltaTime 42
  EXPECT_NEAR(*v.reference_position.latitude_deg, 48.0, kEps);
  EXPECT_NEAR(*v.reference_position.longitude_deg, 11.0, kEps);
  EXPECT_NEAR(*v.reference_position.semi_major_m, 5.0, kEps);                 // 500
  EXPECT_NEAR(*v.reference_position.semi_minor_m, 2.5, kEps);                 // 250
  EXPECT_NEAR(*v.reference_position.semi_major_orientation_deg, 90.0, kEps);  // 900
  EXPECT_FALSE(v.reference_position.altitude_m);                              // 800001 unavailable
  EXPECT_EQ(v.originating_station, cpm::OriginatingStation::unknown);
  ASSERT_EQ(v.objects.size(), 1u);
  const auto& o = v.objects[0];
  EXPECT_EQ(o.id, 12);
  EXPECT_NEAR(o.measurement_time_offset_s, -0.3, kEps);  // timeOfMeasurement 300
  EXPECT_NEAR(*o.age_s, 0.5, kEps);                      // objectAge 500
  EXPECT_NEAR(*o.quality, 0.2, kEps);                    // objectConfidence 20
  expect_measured(o.x_m, 500.0, 1.0);                    // 50000 / 100
  expect_measured(o.y_m, 250.0, 0.5);                    // 25000 / 50
  EXPECT_FALSE(o.z_m);
  expect_measured(o.vx_mps, 0.15, kNoConf);  // 15 / confidence 127 unavailable
  expect_measured(o.vy_mps, 0.30, kNoConf);  // 30 / 127
}

TEST(ViewInterop, VanetzaV1Plain) {
  auto v = cpm::view(read_vector("vanetza_cpm_v1_plain.uper"));
  EXPECT_EQ(v.station_id, 1337u);
  EXPECT_NEAR(*v.reference_position.latitude_deg, 48.0, kEps);
  EXPECT_TRUE(v.objects.empty());  // numberOfPerceivedObjects 3, but no container
}

TEST(ViewInterop, TsharkV1Empty) {
  auto v = cpm::view(read_vector("tshark-checked-v1-empty.uper"));
  EXPECT_EQ(v.version, 1);
  EXPECT_EQ(v.station_id, 12345u);
  EXPECT_EQ(v.station_type, 5);
  EXPECT_NEAR(*v.reference_position.latitude_deg, 48.1234567, kEps);
  EXPECT_TRUE(v.objects.empty());
}

TEST(ViewInterop, TsharkV2Vehicle) {
  auto v = cpm::view(read_vector("tshark-checked-v2-vehicle.uper"));
  EXPECT_EQ(v.version, 2);
  EXPECT_EQ(v.station_id, 12345u);
  EXPECT_EQ(v.originating_station, cpm::OriginatingStation::vehicle);
  EXPECT_TRUE(v.objects.empty());
}

// The Erlang-checked vectors have no per-field list in SOURCES.md: check that
// the view is the documented scaling of what the decoder produced.
TEST(ViewInterop, ErlangV1MatchesDecodedFields) {
  auto msg = read_vector("erlang-checked-v1-2objects.uper");
  ASSERT_EQ(msg.index(), 0u);
  const auto& p = std::get<cpm::v1::CPM>(msg).cpm.cpmParameters;
  auto v = cpm::view(msg);
  EXPECT_EQ(v.originating_station, cpm::OriginatingStation::vehicle);
  ASSERT_TRUE(p.sensorInformationContainer && p.perceivedObjectContainer);
  ASSERT_EQ(v.sensors.size(), 2u);
  ASSERT_EQ(v.objects.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    const auto& raw = (*p.perceivedObjectContainer)[i];
    const auto& o = v.objects[i];
    EXPECT_EQ(o.id, raw.objectID);
    EXPECT_NEAR(o.x_m->value, raw.xDistance.value * 0.01, kEps);
    EXPECT_NEAR(o.y_m->value, raw.yDistance.value * 0.01, kEps);
    EXPECT_NEAR(o.measurement_time_offset_s, -raw.timeOfMeasurement * 1e-3, kEps);
    EXPECT_EQ(o.vx_mps.has_value(), raw.xSpeed.value != 16383);
    EXPECT_EQ((*p.sensorInformationContainer)[i].sensorID, v.sensors[i].id);
  }
}

TEST(ViewInterop, ErlangV2MatchesDecodedFields) {
  auto msg = read_vector("erlang-checked-v2-3containers.uper");
  ASSERT_EQ(msg.index(), 1u);
  const auto& m = std::get<cpm::v2::CollectivePerceptionMessage>(msg);
  auto v = cpm::view(msg);
  EXPECT_EQ(v.version, 2);
  EXPECT_NEAR(v.reference_time_s, m.payload.managementContainer.referenceTime * 1e-3, 1e-6);
  std::size_t n = 0;
  for (const auto& w : m.payload.cpmContainers)
    if (const auto* po = std::get_if<cpm::v2::PerceivedObjectContainer>(&w.containerData)) {
      for (const auto& raw : po->perceivedObjects) {
        ASSERT_LT(n, v.objects.size());
        const auto& o = v.objects[n++];
        EXPECT_NEAR(o.x_m->value, raw.position.xCoordinate.value * 0.01, kEps);
        EXPECT_NEAR(o.measurement_time_offset_s, raw.measurementDeltaTime * 1e-3, kEps);
      }
    }
  EXPECT_EQ(n, v.objects.size());
  EXPECT_GT(n, 0u);
}

}  // namespace
