// DE -> SI conversion of both CPM versions. Every scale and sentinel below is
// the one of the version's own ASN.1 (v1: TR 103 562 + ITS-Container; v2:
// ETSI-ITS-CDD); where the versions differ the constant says so.
#include "cpm/view.hpp"

#include "cpm/confidence.hpp"
#include "cpm/de.hpp"
#include "cpm/v2/schema.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <type_traits>

namespace cpm {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

namespace cf = cpm::confidence;
using Conf = std::optional<double>;

/// A linear confidence DE: its bin's upper bound; outOfRange -> +inf; unavailable and codes
/// outside the DE -> nullopt (not guessed).
Conf linear_conf(std::int64_t c, const cf::Scale& s) {
  if (c == s.unavailable) return std::nullopt;
  if (c == s.out_of_range) return kInf;
  if (c < 0 || c > s.out_of_range) return std::nullopt;
  return static_cast<double>(c) * s.unit;
}

/// An ENUMERATED confidence DE (AltitudeConfidence, AngularSpeedConfidence): the upper bound of its bin.
Conf binned_conf(std::int64_t i, const cf::Scale& s) {
  if (i >= s.min_code && i <= s.max_code) return s.bins[i - s.min_code];
  if (i == s.out_of_range) return kInf;
  return std::nullopt;
}

using de::percent;

/// A value DE with its confidence; nullopt for the DE's unavailable code.
std::optional<Measured> measured(std::int64_t v, const de::Value& d, Conf conf) {
  if (v == d.unavailable) return std::nullopt;
  return Measured{d.si_of(v), conf, d.out_of_range(v)};
}

using de::angle_deg;

/// An angle and its HeadingConfidence / AngleConfidence / Wgs84AngleConfidence.
std::optional<Measured> angle(std::int64_t v, std::int64_t c, const cf::Scale& s) {
  auto a = angle_deg(v);
  if (!a) return std::nullopt;
  return Measured{*a, linear_conf(c, s), false};
}

/// AltitudeValue: 0.01 m, 800001 unavailable; v2 adds -100000 / 800000 as
/// out-of-range codes (v1 names neither).
template <class Alt>
std::optional<Measured> altitude(const Alt& a, int version) {
  const auto& d = version == 1 ? de::v1::kAltitude : de::v2::kAltitude;
  const auto& c = version == 1 ? cf::v1::kAltitudeConfidence : cf::v2::kAltitudeConfidence;
  return measured(a.altitudeValue, d, binned_conf(static_cast<std::int64_t>(a.altitudeConfidence), c));
}

template <class RP>
PerceptionView::ReferencePosition reference_position(const RP& rp, int version) {
  PerceptionView::ReferencePosition out;
  const auto& axis = version == 1 ? cf::v1::kSemiAxisLength : cf::v2::kSemiAxisLength;
  out.latitude_deg = de::latitude_deg(rp.latitude);
  out.longitude_deg = de::longitude_deg(rp.longitude);
  out.altitude_m = altitude(rp.altitude, version);
  out.semi_major_m = linear_conf(rp.positionConfidenceEllipse.semiMajorConfidence, axis);
  out.semi_minor_m = linear_conf(rp.positionConfidenceEllipse.semiMinorConfidence, axis);
  out.semi_major_orientation_deg = angle_deg(rp.positionConfidenceEllipse.semiMajorOrientation);
  return out;
}

std::string name_or_number(const char* const* names, std::size_t n, std::int64_t v) {
  if (v >= 0 && static_cast<std::size_t>(v) < n && names[v]) return names[v];
  return std::to_string(v);
}
template <std::size_t N>
std::string name_or_number(const char* const (&names)[N], std::int64_t v) {
  return name_or_number(names, N, v);
}

/// Polar (magnitude, direction from the x axis) -> Cartesian, with the 95 %
/// half-widths propagated to first order (linear, so they scale like sigmas).
/// An unavailable input confidence leaves the output's unavailable; an infinite
/// one makes it infinite.
std::pair<Measured, Measured> polar_to_xy(const Measured& mag, const Measured& dir_deg) {
  double th = dir_deg.value * std::numbers::pi / 180.0;
  double c = std::cos(th), s = std::sin(th), r = mag.value;
  Measured x{r * c, std::nullopt, mag.value_out_of_range};
  Measured y{r * s, std::nullopt, mag.value_out_of_range};
  if (mag.conf95 && dir_deg.conf95) {
    double cr = *mag.conf95, ct = *dir_deg.conf95 * std::numbers::pi / 180.0;
    if (std::isinf(cr) || std::isinf(ct)) {
      x.conf95 = y.conf95 = kInf;
    } else {
      x.conf95 = std::hypot(c * cr, r * s * ct);
      y.conf95 = std::hypot(s * cr, r * c * ct);
    }
  }
  return {x, y};
}

// ------------------------------------------------------------------ v1 --

namespace v1n {
// SensorType (TR 103 562)
const char* const kSensorType[] = {"undefined",    "radar",         "lidar",           "monovideo",
                                   "stereovision", "nightvision",   "ultrasonic",      "pmd",
                                   "fusion",       "inductionloop", "sphericalCamera", "itssaggregation"};
const char* const kVehicle[] = {"unknown",          "moped",       "motorcycle", "passengerCar",    "bus",
                                "lightTruck",       "heavyTruck",  "trailer",    "specialVehicles", "tram",
                                "emergencyVehicle", "agricultural"};
const char* const kPerson[] = {"unknown",        "pedestrian", "personInWheelchair", "cyclist", "personWithStroller",
                               "personOnSkates", "personGroup"};
const char* const kAnimal[] = {"unknown"};
const char* const kOther[] = {"unknown", "roadSideUnit"};
const char* const kArea[] = {"vehicleSensor",           "stationarySensorRadial",
                             "stationarySensorPolygon", "stationarySensorCircular",
                             "stationarySensorEllipse", "stationarySensorRectangle"};
}  // namespace v1n

/// DistanceValue 0.01 m (no sentinel); DistanceConfidence 0.01 m, 101 outOfRange, 102 unavailable.
Measured v1_distance(const v1::ObjectDistanceWithConfidence& d) {
  return *measured(d.value, de::v1::kDistance, linear_conf(d.confidence, cf::v1::kDistanceConfidence));
}

/// SpeedValueExtended 0.01 m/s, 16383 unavailable (no out-of-range code in v1).
std::optional<Measured> v1_speed(const v1::SpeedExtended& s) {
  return measured(s.value, de::v1::kSpeedExtended, linear_conf(s.confidence, cf::v1::kSpeedConfidence));
}

/// Longitudinal/Lateral/VerticalAccelerationValue 0.1 m/s^2, 161 unavailable (no out-of-range code in v1).
std::optional<Measured> v1_accel(std::int64_t v, std::int64_t c) {
  return measured(v, de::v1::kAccel, linear_conf(c, cf::v1::kAccelerationConfidence));
}

/// ObjectDimensionValue 0.1 m (no sentinel); ObjectDimensionConfidence
/// 0.01 m (!= v2's 0.1 m), 101 outOfRange, 102 unavailable.
Measured v1_dimension(const v1::ObjectDimension& d) {
  return *measured(d.value, de::v1::kDimension, linear_conf(d.confidence, cf::v1::kObjectDimensionConfidence));
}

template <class Sub>
PerceptionView::Class v1_class(const char* stem, const char* const* names, std::size_t n, const Sub& sub,
                               std::int64_t class_confidence) {
  PerceptionView::Class c;
  c.name = std::string(stem) + "/" + name_or_number(names, n, sub.type.value_or(0));
  c.confidence = percent(class_confidence);
  return c;
}

PerceptionView::Object v1_object(const v1::PerceivedObject& o) {
  PerceptionView::Object out;
  out.id = static_cast<int>(o.objectID);
  // TimeOfMeasurement: 1 ms, positive = before generationDeltaTime.
  out.measurement_time_offset_s = -static_cast<double>(o.timeOfMeasurement) * 1e-3;
  if (o.objectAge) out.age_s = static_cast<double>(*o.objectAge) * 1e-3;  // ObjectAge: 1 ms
  out.x_m = v1_distance(o.xDistance);
  out.y_m = v1_distance(o.yDistance);
  if (o.zDistance) out.z_m = v1_distance(*o.zDistance);
  out.vx_mps = v1_speed(o.xSpeed);
  out.vy_mps = v1_speed(o.ySpeed);
  if (o.zSpeed) out.vz_mps = v1_speed(*o.zSpeed);
  if (o.xAcceleration)
    out.ax_mps2 =
        v1_accel(o.xAcceleration->longitudinalAccelerationValue, o.xAcceleration->longitudinalAccelerationConfidence);
  if (o.yAcceleration)
    out.ay_mps2 = v1_accel(o.yAcceleration->lateralAccelerationValue, o.yAcceleration->lateralAccelerationConfidence);
  if (o.zAcceleration)
    out.az_mps2 = v1_accel(o.zAcceleration->verticalAccelerationValue, o.zAcceleration->verticalAccelerationConfidence);
  if (o.yawAngle) out.yaw_deg = angle(o.yawAngle->value, o.yawAngle->confidence, cf::v1::kAngleConfidence);
  if (o.planarObjectDimension1) out.size_x_m = v1_dimension(*o.planarObjectDimension1);
  if (o.planarObjectDimension2) out.size_y_m = v1_dimension(*o.planarObjectDimension2);
  if (o.verticalObjectDimension) out.size_z_m = v1_dimension(*o.verticalObjectDimension);
  if (o.classification) {
    for (const auto& c : *o.classification) {
      switch (c.class_.index()) {
        case 0:
          out.classes.push_back(
              v1_class("vehicle", v1n::kVehicle, std::size(v1n::kVehicle), std::get<0>(c.class_), c.confidence));
          break;
        case 1:
          out.classes.push_back(
              v1_class("person", v1n::kPerson, std::size(v1n::kPerson), std::get<1>(c.class_), c.confidence));
          break;
        case 2:
          out.classes.push_back(
              v1_class("animal", v1n::kAnimal, std::size(v1n::kAnimal), std::get<2>(c.class_), c.confidence));
          break;
        case 3:
          out.classes.push_back(
              v1_class("other", v1n::kOther, std::size(v1n::kOther), std::get<3>(c.class_), c.confidence));
          break;
        default: break;
      }
    }
  }
  // ObjectConfidence: percent, 0 unknown, 101 unavailable (DEFAULT 0).
  out.quality = percent(o.objectConfidence.value_or(0));
  if (o.sensorIDList)
    for (auto id : *o.sensorIDList) out.sensor_ids.push_back(static_cast<int>(id));
  return out;
}

PerceptionView::Sensor v1_sensor(const v1::SensorInformation& s) {
  PerceptionView::Sensor out;
  out.id = static_cast<int>(s.sensorID);
  out.type = static_cast<int>(s.type);
  out.type_name = name_or_number(v1n::kSensorType, s.type);
  auto i = s.detectionArea.index();
  out.area_kind = i < std::size(v1n::kArea) ? v1n::kArea[i] : "unknown";
  // Range: 0.1 m.
  if (const auto* vs = std::get_if<v1::VehicleSensor>(&s.detectionArea)) {
    for (const auto& p : vs->vehicleSensorPropertyList)
      out.range_m = std::max(out.range_m.value_or(0.0), de::v1::kRange.si_of(p.range));
  } else if (const auto* r = std::get_if<v1::AreaRadial>(&s.detectionArea)) {
    out.range_m = de::v1::kRange.si_of(r->range);
  }
  if (s.freeSpaceConfidence) out.region_confidence = percent(*s.freeSpaceConfidence);
  return out;
}

PerceptionView view_v1(const v1::CPM& m) {
  PerceptionView out;
  out.version = 1;
  out.station_id = static_cast<std::uint32_t>(m.header.stationID);
  const auto& p = m.cpm.cpmParameters;
  out.station_type = static_cast<int>(p.managementContainer.stationType);
  out.reference_time_s = static_cast<double>(m.cpm.generationDeltaTime) * 1e-3;  // GenerationDeltaTime: 1 ms
  out.reference_position = reference_position(p.managementContainer.referencePosition, 1);
  if (p.stationDataContainer) {
    if (const auto* v = std::get_if<v1::OriginatingVehicleContainer>(&*p.stationDataContainer)) {
      out.originating_station = OriginatingStation::vehicle;
      out.heading_deg = angle(v->heading.headingValue, v->heading.headingConfidence, cf::v1::kHeadingConfidence);
    } else if (std::holds_alternative<v1::OriginatingRSUContainer>(*p.stationDataContainer)) {
      out.originating_station = OriginatingStation::rsu;
    }
  }
  if (p.sensorInformationContainer)
    for (const auto& s : *p.sensorInformationContainer) out.sensors.push_back(v1_sensor(s));
  if (p.perceivedObjectContainer)
    for (std::size_t i = 0; i < p.perceivedObjectContainer->size(); ++i) {
      out.objects.push_back(v1_object((*p.perceivedObjectContainer)[i]));
      out.objects.back().path = path_element("cpm.cpmParameters.perceivedObjectContainer", i);
    }
  return out;
}

// ------------------------------------------------------------------ v2 --

namespace v2n {
// SensorType (ETSI-ITS-CDD): renumbered from 8 on compared with v1.
const char* const kSensorType[] = {
    "undefined", "radar",         "lidar",           "monovideo", "stereovision", "nightvision",      "ultrasonic",
    "pmd",       "inductionLoop", "sphericalCamera", "uwb",       "acoustic",     "localAggregation", "itsAggregation"};
// TrafficParticipantType
const char* const kParticipant[] = {"unknown",        "pedestrian", "cyclist",         "moped",      "motorcycle",
                                    "passengerCar",   "bus",        "lightTruck",      "heavyTruck", "trailer",
                                    "specialVehicle", "tram",       "lightVruVehicle", "animal",     "agricultural",
                                    "roadSideUnit"};
const char* const kOther[] = {"unknown", "singleObject", "multipleObjects", "bulkMaterial"};
const char* const kShape[] = {"rectangular", "circular", "polygonal", "elliptical", "radial", "radialShapes"};
}  // namespace v2n

/// CartesianCoordinateLarge 0.01 m, -131072 / 131071 out of range;
/// CoordinateConfidence 0.01 m, 4095 outOfRange, 4096 unavailable.
Measured v2_coordinate(const v2::CartesianCoordinateWithConfidence& c) {
  return *measured(c.value, de::v2::kCoordinateLarge, linear_conf(c.confidence, cf::v2::kCoordinateConfidence));
}

/// VelocityComponentValue 0.01 m/s: -16383 / 16382 out of range, 16383 unavailable.
std::optional<Measured> v2_velocity_component(const v2::VelocityComponent& c) {
  return measured(c.value, de::v2::kVelocity, linear_conf(c.confidence, cf::v2::kSpeedConfidence));
}

/// AccelerationValue 0.1 m/s^2: -160 / 160 out of range, 161 unavailable.
std::optional<Measured> v2_accel_component(const v2::AccelerationComponent& c) {
  return measured(c.value, de::v2::kAccel, linear_conf(c.confidence, cf::v2::kAccelerationConfidence));
}

/// ObjectDimensionValue 0.1 m (255 out of range, 256 unavailable);
/// ObjectDimensionConfidence 0.1 m (!= v1's 0.01 m), 31 outOfRange, 32 unavailable.
std::optional<Measured> v2_dimension(const v2::ObjectDimension& d) {
  return measured(d.value, de::v2::kDimension, linear_conf(d.confidence, cf::v2::kObjectDimensionConfidence));
}

void v2_velocity(const v2::Velocity3dWithConfidence& v, PerceptionView::Object& out) {
  if (const auto* c = std::get_if<v2::VelocityCartesian>(&v)) {
    out.vx_mps = v2_velocity_component(c->xVelocity);
    out.vy_mps = v2_velocity_component(c->yVelocity);
    if (c->zVelocity) out.vz_mps = v2_velocity_component(*c->zVelocity);
  } else if (const auto* p = std::get_if<v2::VelocityPolarWithZ>(&v)) {
    // SpeedValue 0.01 m/s: 16382 out of range, 16383 unavailable.
    const auto& m = p->velocityMagnitude;
    out.speed_mps = measured(m.speedValue, de::v2::kSpeed, linear_conf(m.speedConfidence, cf::v2::kSpeedConfidence));
    out.velocity_direction_deg =
        angle(p->velocityDirection.value, p->velocityDirection.confidence, cf::v2::kAngleConfidence);
    if (out.speed_mps && out.velocity_direction_deg) {
      auto [x, y] = polar_to_xy(*out.speed_mps, *out.velocity_direction_deg);
      out.vx_mps = x;
      out.vy_mps = y;
    }
    if (p->zVelocity) out.vz_mps = v2_velocity_component(*p->zVelocity);
  }
}

void v2_acceleration(const v2::Acceleration3dWithConfidence& a, PerceptionView::Object& out) {
  if (const auto* c = std::get_if<v2::AccelerationCartesian>(&a)) {
    out.ax_mps2 = v2_accel_component(c->xAcceleration);
    out.ay_mps2 = v2_accel_component(c->yAcceleration);
    if (c->zAcceleration) out.az_mps2 = v2_accel_component(*c->zAcceleration);
  } else if (const auto* p = std::get_if<v2::AccelerationPolarWithZ>(&a)) {
    // AccelerationMagnitudeValue 0.1 m/s^2: 160 out of range, 161 unavailable.
    const auto& m = p->accelerationMagnitude;
    auto dir = angle(p->accelerationDirection.value, p->accelerationDirection.confidence, cf::v2::kAngleConfidence);
    auto mag = measured(m.accelerationMagnitudeValue, de::v2::kAccelMagnitude,
                        linear_conf(m.accelerationConfidence, cf::v2::kAccelerationConfidence));
    if (mag && dir) {
      auto [x, y] = polar_to_xy(*mag, *dir);
      out.ax_mps2 = x;
      out.ay_mps2 = y;
    }
    if (p->zAcceleration) out.az_mps2 = v2_accel_component(*p->zAcceleration);
  }
}

// The sub-profile's name from the schema, in whichever CDD dialect it came: 3.1's
// enumerators (`max`) and the codes only 4.x names (`roadbike`); else its number.
template <class D>
std::string vru_sub(const char* profile, typename D::value_type e) {
  auto i = static_cast<std::int64_t>(e);
  std::string s = std::string("vru/") + profile;
  if (i == 0) return s;  // subprofile unavailable
  const char* n = schema::enumerator_or_cdd4_name<D>(i);
  return s + "/" + (n ? std::string(n) : std::to_string(i));
}

std::string vru_name(const v2::VruProfileAndSubprofile& v) {
  namespace s = v2::schema;
  switch (v.index()) {
    case 0: return vru_sub<s::VruSubProfilePedestrian>("pedestrian", std::get<0>(v));
    case 1: return vru_sub<s::VruSubProfileBicyclist>("bicyclistAndLightVruVehicle", std::get<1>(v));
    case 2: return vru_sub<s::VruSubProfileMotorcyclist>("motorcyclist", std::get<2>(v));
    case 3: return vru_sub<s::VruSubProfileAnimal>("animal", std::get<3>(v));
    default: return "vru/unknown";
  }
}

PerceptionView::Class v2_class(const v2::ObjectClassWithConfidence& c) {
  PerceptionView::Class out;
  const auto& k = c.objectClass;
  switch (k.index()) {
    case 0: out.name = "vehicle/" + name_or_number(v2n::kParticipant, std::get<0>(k)); break;
    case 1: out.name = vru_name(std::get<1>(k)); break;
    case 2: out.name = "group"; break;
    case 3: out.name = "other/" + name_or_number(v2n::kOther, std::get<3>(k)); break;
    default: out.name = "unknown"; break;
  }
  out.confidence = percent(c.confidence);  // ConfidenceLevel: percent, 101 unavailable
  return out;
}

PerceptionView::Object v2_object(const v2::PerceivedObject& o) {
  PerceptionView::Object out;
  if (o.objectId) out.id = static_cast<int>(*o.objectId);
  // DeltaTimeMilliSecondSigned: 1 ms, positive = after the reference time.
  out.measurement_time_offset_s = static_cast<double>(o.measurementDeltaTime) * 1e-3;
  if (o.objectAge) out.age_s = static_cast<double>(*o.objectAge) * 1e-3;
  out.x_m = v2_coordinate(o.position.xCoordinate);
  out.y_m = v2_coordinate(o.position.yCoordinate);
  if (o.position.zCoordinate) out.z_m = v2_coordinate(*o.position.zCoordinate);
  if (o.velocity) v2_velocity(*o.velocity, out);
  if (o.acceleration) v2_acceleration(*o.acceleration, out);
  if (o.angles) out.yaw_deg = angle(o.angles->zAngle.value, o.angles->zAngle.confidence, cf::v2::kAngleConfidence);
  if (o.zAngularVelocity) {
    // CartesianAngularVelocityComponentValue: 1 deg/s, -255 / 255 out of range, 256 unavailable.
    out.yaw_rate_deg_per_s = measured(
        o.zAngularVelocity->value, de::v2::kAngularVelocity,
        binned_conf(static_cast<std::int64_t>(o.zAngularVelocity->confidence), cf::v2::kAngularSpeedConfidence));
  }
  if (o.objectDimensionX) out.size_x_m = v2_dimension(*o.objectDimensionX);
  if (o.objectDimensionY) out.size_y_m = v2_dimension(*o.objectDimensionY);
  if (o.objectDimensionZ) out.size_z_m = v2_dimension(*o.objectDimensionZ);
  if (o.classification)
    for (const auto& c : *o.classification) out.classes.push_back(v2_class(c));
  // ObjectPerceptionQuality: 0 (no confidence) .. 15 (full confidence).
  if (o.objectPerceptionQuality && *o.objectPerceptionQuality >= 0 && *o.objectPerceptionQuality <= 15)
    out.quality = static_cast<double>(*o.objectPerceptionQuality) / 15.0;
  if (o.sensorIdList)
    for (auto id : *o.sensorIdList) out.sensor_ids.push_back(static_cast<int>(id));
  return out;
}

PerceptionView::Sensor v2_sensor(const v2::SensorInformation& s) {
  PerceptionView::Sensor out;
  out.id = static_cast<int>(s.sensorId);
  out.type = static_cast<int>(s.sensorType);
  out.type_name = name_or_number(v2n::kSensorType, s.sensorType);
  if (s.perceptionRegionShape) {
    const auto& shape = *s.perceptionRegionShape;
    auto i = shape.index();
    out.area_kind = i < std::size(v2n::kShape) ? v2n::kShape[i] : "unknown";
    // StandardLength12b: 0.1 m.
    if (const auto* r = std::get_if<v2::RadialShape>(&shape)) {
      out.range_m = de::v2::kStandardLength12b.si_of(r->range);
    } else if (const auto* rs = std::get_if<v2::RadialShapes>(&shape)) {
      for (const auto& d : rs->radialShapesList)
        out.range_m = std::max(out.range_m.value_or(0.0), de::v2::kStandardLength12b.si_of(d.range));
    }
  }
  if (s.perceptionRegionConfidence) out.region_confidence = percent(*s.perceptionRegionConfidence);
  return out;
}

PerceptionView view_v2(const v2::CollectivePerceptionMessage& m) {
  PerceptionView out;
  out.version = 2;
  out.station_id = static_cast<std::uint32_t>(m.header.stationId);
  const auto& mc = m.payload.managementContainer;
  out.reference_time_s = static_cast<double>(mc.referenceTime) * 1e-3;  // TimestampIts: 1 ms
  out.reference_position = reference_position(mc.referencePosition, 2);
  for (std::size_t k = 0; k < m.payload.cpmContainers.size(); ++k) {
    const auto& d = m.payload.cpmContainers[k].containerData;
    if (const auto* v = std::get_if<v2::OriginatingVehicleContainer>(&d)) {
      out.originating_station = OriginatingStation::vehicle;
      out.heading_deg = angle(v->orientationAngle.value, v->orientationAngle.confidence, cf::v2::kWgs84AngleConfidence);
    } else if (std::holds_alternative<v2::OriginatingRsuContainer>(d)) {
      out.originating_station = OriginatingStation::rsu;
    } else if (const auto* si = std::get_if<v2::SensorInformationContainer>(&d)) {
      for (const auto& s : *si) out.sensors.push_back(v2_sensor(s));
    } else if (const auto* po = std::get_if<v2::PerceivedObjectContainer>(&d)) {
      // (the container's part of the paths once, not per object)
      const std::string list = path_member(path_element("payload.cpmContainers", k), "containerData.perceivedObjects");
      for (std::size_t i = 0; i < po->perceivedObjects.size(); ++i) {
        out.objects.push_back(v2_object(po->perceivedObjects[i]));
        out.objects.back().path = path_element(list, i);
      }
    }
  }
  return out;
}

}  // namespace

PerceptionView view(const v1::CPM& m) { return view_v1(m); }
PerceptionView view(const v2::CollectivePerceptionMessage& m) { return view_v2(m); }
PerceptionView view(const Message& m) {
  return std::visit([](const auto& x) { return cpm::view(x); }, m);
}

}  // namespace cpm
