// A version-independent reading of a CPM in SI units: what a consumer of
// perceived objects needs, without knowing which of the two standards (and
// which DE scalings and sentinel codes) the sender used.
//
// Conventions (the same for v1 and v2):
//  * lengths m, speeds m/s, accelerations m/s^2, times s, angles deg (the one
//    non-SI unit; every angle field ends in _deg or _deg_per_s).
//  * A DE's "unavailable" code gives std::nullopt: for a value, the whole
//    field; for a confidence, only its `conf95`.
//  * A confidence's "outOfRange" code gives conf95 = +infinity: the standard
//    says the value then "cannot be trusted", and an infinite half-width makes
//    any gating/weighting code do the right thing without a special case.
//  * A value's out-of-range code (e.g. v2 VelocityComponentValue 16382) keeps
//    the bound as `value` and sets `value_out_of_range`: the true value lies at
//    or beyond it.
//  * Confidences are the standards' 95 % half-widths, taken as the upper bound
//    of the DE's bin (AltitudeConfidence alt-000-50 -> 0.5 m).
//  * Object coordinates keep the sender's frame; the view does not rotate or
//    georeference them. v1: the frame TR 103 562 gives the originating
//    station (for a vehicle ISO 8855: x forward, y left); v2: x East, y North,
//    z up, relative to the reference position.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "cpm/codec.hpp"

namespace cpm {

/// A measured value and its 95 % confidence half-width, in the unit the field
/// name carries.
struct Measured {
  double value = 0.0;
  /// nullopt: confidence unavailable (the value may still be used);
  /// +infinity: confidence out of range (do not trust the value).
  std::optional<double> conf95;
  /// The DE held its out-of-range code; `value` is the bound.
  bool value_out_of_range = false;
  bool operator==(const Measured&) const = default;
};

enum class OriginatingStation { unknown, vehicle, rsu };

struct PerceptionView {
  int version = 0;  ///< 1 (TR 103 562) or 2 (TS 103 324)
  std::uint32_t station_id = 0;
  /// StationType DE; v1 only (the v2 management container has none).
  std::optional<int> station_type;
  /// From the station data container (v1) / originating containers (v2).
  OriginatingStation originating_station = OriginatingStation::unknown;
  /// v1: generationDeltaTime, i.e. TimestampIts mod 65.536 s (not an absolute
  /// time). v2: referenceTime, s since 2004-01-01T00:00:00 UTC counted in TAI
  /// (no leap seconds).
  double reference_time_s = 0.0;

  struct ReferencePosition {
    std::optional<double> latitude_deg, longitude_deg;
    std::optional<Measured> altitude_m;
    /// Horizontal 95 % confidence ellipse (nullopt unavailable, +inf out of range).
    std::optional<double> semi_major_m, semi_minor_m;
    std::optional<double> semi_major_orientation_deg;  ///< from WGS84 North, clockwise
  } reference_position;

  /// Originating vehicle's heading, clockwise from WGS84 North: v1 heading, v2 orientationAngle.
  std::optional<Measured> heading_deg;

  struct Sensor {
    int id = 0;
    /// SensorType DE. The numbering differs between versions from 8 on, so
    /// compare `type_name`, not `type`.
    int type = 0;
    std::string type_name;  ///< ASN.1 identifier ("radar", "lidar", ...); the number if unnamed
    /// The ASN.1 alternative of v1 detectionArea ("vehicleSensor",
    /// "stationarySensorRadial", ...) or v2 perceptionRegionShape ("radial",
    /// "radialShapes", ...); empty when v2 sends no shape, "unknown" for an
    /// extension alternative.
    std::string area_kind;
    /// Largest range of the radial alternatives; nullopt for other shapes.
    std::optional<double> range_m;
    /// v1 freeSpaceConfidence / v2 perceptionRegionConfidence, 0..1.
    std::optional<double> region_confidence;
  };
  std::vector<Sensor> sensors;

  struct Class {
    /// "<class>/<subclass>" from the ASN.1 identifiers: v1 "vehicle/passengerCar",
    /// "person/pedestrian", "animal/unknown", "other/roadSideUnit"; v2
    /// "vehicle/passengerCar", "vru/pedestrian[/road-worker]", "group",
    /// "other/singleObject". Unnamed codes appear as numbers, extension
    /// alternatives as "unknown".
    std::string name;
    std::optional<double> confidence;  ///< 0..1; nullopt for "unknown"/"unavailable"
    bool operator==(const Class&) const = default;
  };

  struct Object {
    /// Where the object is in the message, in the field-path form of cpm::Diagnostic:
    /// v1 "cpm.cpmParameters.perceivedObjectContainer[3]",
    /// v2 "payload.cpmContainers[2].containerData.perceivedObjects[3]".
    std::string path;
    std::optional<int> id;  ///< v1 objectID, v2 objectId
    /// Measurement time minus reference time (positive: after it). v1
    /// timeOfMeasurement counts the other way (positive: before generation),
    /// so its sign is flipped here.
    double measurement_time_offset_s = 0.0;
    std::optional<double> age_s;
    std::optional<Measured> x_m, y_m, z_m;
    /// Cartesian velocity; a v2 polar velocity is converted (confidences by
    /// first-order propagation).
    std::optional<Measured> vx_mps, vy_mps, vz_mps;
    /// Only when the sender used the v2 polar form (as sent).
    std::optional<Measured> speed_mps, velocity_direction_deg;
    std::optional<Measured> ax_mps2, ay_mps2, az_mps2;  ///< polar acceleration converted as velocity
    /// v1 yawAngle, v2 angles.zAngle: from the frame's x axis, counter-clockwise.
    std::optional<Measured> yaw_deg;
    std::optional<Measured> yaw_rate_deg_per_s;  ///< v2 zAngularVelocity only
    /// v2 objectDimensionX/Y/Z; v1 planarObjectDimension1/2 and verticalObjectDimension.
    std::optional<Measured> size_x_m, size_y_m, size_z_m;
    std::vector<Class> classes;
    /// 0..1: v1 objectConfidence / 100 (0 "unknown" -> nullopt); v2
    /// objectPerceptionQuality / 15 (0 "noConfidence" -> 0).
    std::optional<double> quality;
    std::vector<int> sensor_ids;
  };
  /// All perceived objects (v2: of every PerceivedObjectContainer, in order).
  std::vector<Object> objects;
};

/// Never throws for a decodable message; codes outside a DE's documented
/// meaning are reported as unavailable rather than guessed.
PerceptionView view(const Message& m);
PerceptionView view(const v1::CPM& m);
PerceptionView view(const v2::CollectivePerceptionMessage& m);

}  // namespace cpm
