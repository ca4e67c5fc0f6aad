// Benchmark scenario: a roadside unit (RSU) with one lidar reporting N
// perceived objects (passenger cars and pedestrians), each with a position,
// a velocity and a classification, and the confidence of each.
// The same scene is built for both CPM versions:
//   v1 (TR 103 562): management container (stationType 15 = roadSideUnit),
//      originatingRSUContainer (intersection 42), one sensor (lidar, radial
//      detection area), perceivedObjectContainer with N objects.
//   v2 (TS 103 324): management container, originating RSU container (id 2),
//      sensor information container (id 3) with one lidar, perceived object
//      container (id 5) with N objects (cartesian velocity).
// Values are deterministic (no random numbers) so that the wire size and the
// instruction counts do not change from run to run.
#pragma once
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "cpm/codec.hpp"

namespace cpm::testkit::bench {

// Munich, Marienplatz: latitude/longitude in 0.1 microdegree.
inline constexpr std::int64_t kLatitude = 481372600;
inline constexpr std::int64_t kLongitude = 115754700;
inline constexpr std::int64_t kStationId = 100042;
inline constexpr std::int64_t kIntersectionId = 42;
// TimestampIts: milliseconds since 2004-01-01T00:00:00Z (about 2024-06-01).
inline constexpr std::int64_t kReferenceTime = 643852800000;

// Deterministic scene for object i of n: every fourth object is a pedestrian.
struct SceneObject {
  bool pedestrian;
  std::int64_t x_cm, y_cm;      // position relative to the RSU reference position
  std::int64_t vx_cms, vy_cms;  // velocity
  std::int64_t pos_conf_cm;     // position confidence
  std::int64_t speed_conf_cms;  // velocity confidence
  std::int64_t class_conf;      // classification confidence, percent
  std::int64_t delta_ms;        // measurement time relative to the reference time
};

inline SceneObject scene_object(std::size_t i) {
  SceneObject o{};
  auto k = static_cast<std::int64_t>(i);
  o.pedestrian = (i % 4) == 3;
  // Spread over +-80 m around the lidar, on a coarse grid with some jitter.
  o.x_cm = ((k * 37) % 160 - 80) * 100 + (k * 13) % 97;
  o.y_cm = ((k * 53) % 120 - 60) * 100 - (k * 29) % 89;
  if (o.pedestrian) {
    o.vx_cms = 90 + (k * 7) % 60;  // about 1.2 m/s
    o.vy_cms = -40 + (k * 11) % 80;
    o.pos_conf_cm = 15 + k % 10;
    o.speed_conf_cms = 20 + k % 15;
    o.class_conf = 80 + k % 15;
  } else {
    o.vx_cms = ((k % 2) ? 1 : -1) * (800 + (k * 17) % 700);  // 8..15 m/s along the road
    o.vy_cms = -60 + (k * 23) % 120;
    o.pos_conf_cm = 25 + k % 20;
    o.speed_conf_cms = 30 + k % 25;
    o.class_conf = 90 + k % 10;
  }
  o.delta_ms = -(10 + (k * 3) % 40);
  return o;
}

// ------------------------------------------------------------------ v1
inline cpm::v1::CPM make_v1(std::size_t n) {
  using namespace cpm::v1;
  CPM m;
  m.header.protocolVersion = 1;
  m.header.messageID = 14;  // cpm
  m.header.stationID = kStationId;
  m.cpm.generationDeltaTime = kReferenceTime % 65536;

  CpmParameters& p = m.cpm.cpmParameters;
  p.managementContainer.stationType = 15;  // roadSideUnit
  ReferencePosition& rp = p.managementContainer.referencePosition;
  rp.latitude = kLatitude;
  rp.longitude = kLongitude;
  rp.positionConfidenceEllipse = {50, 40, 900};           // 0.5 m x 0.4 m, 90 degrees
  rp.altitude = {52000, AltitudeConfidence::alt_001_00};  // 520 m

  p.stationDataContainer =
      StationDataContainer{OriginatingRSUContainer{IntersectionReferenceID{std::nullopt, kIntersectionId}}};

  SensorInformation lidar;
  lidar.sensorID = 1;
  lidar.type = 2;  // lidar
  AreaRadial area;
  area.range = 800;  // 80 m
  area.stationaryHorizontalOpeningAngleStart = 0;
  area.stationaryHorizontalOpeningAngleEnd = 3600;
  area.verticalOpeningAngleStart = 3450;  // -15 degrees
  area.verticalOpeningAngleEnd = 150;     // +15 degrees
  area.sensorHeight = 500;                // 5 m
  lidar.detectionArea = area;
  lidar.freeSpaceConfidence = 95;
  p.sensorInformationContainer = SensorInformationContainer{lidar};

  PerceivedObjectContainer objects;
  objects.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    SceneObject s = scene_object(i);
    PerceivedObject o;
    o.objectID = static_cast<std::int64_t>(i % 256);
    o.timeOfMeasurement = s.delta_ms;
    o.xDistance = {s.x_cm, std::min<std::int64_t>(s.pos_conf_cm, 100)};
    o.yDistance = {s.y_cm, std::min<std::int64_t>(s.pos_conf_cm, 100)};
    o.xSpeed = {s.vx_cms, s.speed_conf_cms};
    o.ySpeed = {s.vy_cms, s.speed_conf_cms};
    ObjectClass c;
    c.confidence = s.class_conf;
    if (s.pedestrian)
      c.class_ = PersonSubclass{1, s.class_conf};  // pedestrian
    else
      c.class_ = VehicleSubclass{3, s.class_conf};  // passengerCar
    o.classification = ObjectClassDescription{c};
    objects.push_back(std::move(o));
  }
  if (n > 0) p.perceivedObjectContainer = std::move(objects);
  p.numberOfPerceivedObjects = static_cast<std::int64_t>(n);
  return m;
}

// ------------------------------------------------------------------ v2
inline cpm::v2::CollectivePerceptionMessage make_v2(std::size_t n) {
  using namespace cpm::v2;
  CollectivePerceptionMessage m;
  m.header.protocolVersion = 2;
  m.header.messageId = 14;  // cpm
  m.header.stationId = kStationId;

  ManagementContainer& mc = m.payload.managementContainer;
  mc.referenceTime = kReferenceTime;
  mc.referencePosition.latitude = kLatitude;
  mc.referencePosition.longitude = kLongitude;
  mc.referencePosition.positionConfidenceEllipse = {50, 40, 900};
  mc.referencePosition.altitude = {52000, AltitudeConfidence::alt_001_00};

  WrappedCpmContainers& cs = m.payload.cpmContainers;

  OriginatingRsuContainer rsu;
  rsu.mapReference = MapReference{IntersectionReferenceId{std::nullopt, kIntersectionId}};
  cs.push_back(WrappedCpmContainer{2, rsu});

  SensorInformation lidar;
  lidar.sensorId = 1;
  lidar.sensorType = 2;  // lidar
  RadialShape radial;
  radial.range = 800;  // 80 m
  radial.stationaryHorizontalOpeningAngleStart = 0;
  radial.stationaryHorizontalOpeningAngleEnd = 3600;
  radial.verticalOpeningAngleStart = 3450;
  radial.verticalOpeningAngleEnd = 150;
  lidar.perceptionRegionShape = Shape{radial};
  lidar.perceptionRegionConfidence = 95;
  lidar.shadowingApplies = true;
  cs.push_back(WrappedCpmContainer{3, SensorInformationContainer{lidar}});

  PerceivedObjectContainer poc;
  poc.numberOfPerceivedObjects = static_cast<std::int64_t>(n);
  poc.perceivedObjects.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    SceneObject s = scene_object(i);
    PerceivedObject o;
    o.objectId = static_cast<std::int64_t>(i);
    o.measurementDeltaTime = s.delta_ms;
    o.position.xCoordinate = {s.x_cm, s.pos_conf_cm};
    o.position.yCoordinate = {s.y_cm, s.pos_conf_cm};
    VelocityCartesian v;
    v.xVelocity = {s.vx_cms, s.speed_conf_cms};
    v.yVelocity = {s.vy_cms, s.speed_conf_cms};
    o.velocity = Velocity3dWithConfidence{v};
    ObjectClassWithConfidence c;
    if (s.pedestrian)
      c.objectClass =
          ObjectClass{std::in_place_index<1>, VruProfileAndSubprofile{VruSubProfilePedestrian::ordinary_pedestrian}};
    else
      c.objectClass = ObjectClass{std::in_place_index<0>, TrafficParticipantType{5}};  // passengerCar
    c.confidence = s.class_conf;
    o.classification = ObjectClassDescription{c};
    poc.perceivedObjects.push_back(std::move(o));
  }
  cs.push_back(WrappedCpmContainer{5, std::move(poc)});
  return m;
}

inline cpm::Message make_message(int version, std::size_t n) {
  if (version == 1) return cpm::Message{make_v1(n)};
  if (version == 2) return cpm::Message{make_v2(n)};
  throw std::invalid_argument("version must be 1 or 2");
}

// Encodes the scenario and checks it is clean: no encode warning, and it
// decodes back, without warnings, to the same value. Throws otherwise.
inline cpm::Bytes encode_checked(const cpm::Message& m) {
  cpm::EncodeResult e = cpm::encode(m);
  if (!e) throw std::runtime_error("encode failed: " + e.error->to_string());
  if (!e.warnings.empty()) throw std::runtime_error("encode warning: " + e.warnings.front().to_string());
  cpm::DecodeResult d = cpm::decode(*e.bytes);
  if (!d) throw std::runtime_error("decode failed: " + d.error->to_string());
  if (!d.warnings.empty()) throw std::runtime_error("decode warning: " + d.warnings.front().to_string());
  if (!(*d.message == m)) throw std::runtime_error("round trip changed the message");
  return *e.bytes;
}

}  // namespace cpm::testkit::bench
