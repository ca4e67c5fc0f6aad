// `physical`: a CPM described by its content in SI units (the typed model
// below, one struct per version), converted into a CPM of that version through
// the confidence discretisation of cpm/confidence.hpp. It is the inverse of
// cpm::view and uses its names where the view has the value; the JSON of
// docs/physical-input.md is its front end in cpm-craft (tools/cpm-craft).
//
//   cpm::physical::v2::Cpm c;
//   c.station_id = 7;
//   c.timestamp_ms = 600000000123;
//   c.reference_position = {.latitude_deg = 48.1, .longitude_deg = 11.5};
//   auto& o = c.objects.emplace_back();
//   o.id = 1;
//   o.position = {.x_m = 12.4, .y_m = -7.9, .sigma_m = {0.2, 0.3}};
//   auto r = cpm::physical::to_message(c);
//   if (!r) std::cerr << r.error->to_string();   // "physical input: perceivedObjects[0].position.x_m: ..."
//   cpm::encode(*r.message);
//
// Values outside a DE's range (v1), inconsistent members and broken rules of
// the standard the model does not ask for explicitly are errors. Their paths
// are those of the same member in the JSON form ("perceivedObjects[3].velocity.
// covariance_m2ps2"), so that a program and cpm-craft report alike. The
// message is consistent with the standard's semantic rules (cpm::validate
// gives no warnings) unless the model asks explicitly for a violation
// (number_of_perceived_objects, allow_repeated_ids).
#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "cpm/codec.hpp"

namespace cpm::physical {

struct Error {
  /// JSON path of the offending member: "perceivedObjects[3].velocity.covariance_m2ps2";
  /// empty for the document itself.
  std::string path;
  std::string message;
  /// "physical input: perceivedObjects[3].velocity: ..." ("(document)" for an empty path).
  std::string to_string() const;
};

struct Result {
  std::optional<Message> message;  ///< set exactly when `error` is not
  std::optional<Error> error;
  explicit operator bool() const { return message.has_value(); }
};

// ----------------------------------------------------------------- parts --

/// One standard deviation (1 sigma) of a Gaussian error; nullopt (or NaN):
/// unknown, the DE's unavailable code. Negative: an error.
using Sigma = std::optional<double>;

// A vector of 2 (x, y) or 3 (x, y, z) components in the version's object
// frame (docs/physical-input.md, Frames), with its uncertainty: one sigma per
// given component, or their covariance (row-major n x n in the order x, y, z:
// {xx, xy, yx, yy}), or neither (unknown). Grouped per vector, unlike the
// view's flat x_m / vx_mps, because a covariance belongs to the vector.
struct Position {
  double x_m = 0, y_m = 0;
  std::optional<double> z_m{};
  std::vector<Sigma> sigma_m{};         ///< empty or one per component
  std::vector<double> covariance_m2{};  ///< empty or n x n
};
struct Velocity {
  double x_mps = 0, y_mps = 0;
  std::optional<double> z_mps{};
  std::vector<Sigma> sigma_mps{};
  std::vector<double> covariance_m2ps2{};
};
struct Acceleration {
  double x_mps2 = 0, y_mps2 = 0;
  std::optional<double> z_mps2{};
  std::vector<Sigma> sigma_mps2{};
  std::vector<double> covariance_m2ps4{};
};

/// The 95 % horizontal confidence ellipse as it is sent.
struct Ellipse95 {
  double semi_major_m = 0, semi_minor_m = 0;
  /// Of the major axis, from WGS84 North clockwise; nullopt: unknown (the circle of the semi-major axis is sent).
  std::optional<double> semi_major_orientation_deg{};
};

struct ReferencePosition {
  double latitude_deg = 0, longitude_deg = 0;
  std::optional<double> altitude_m{};  ///< nullopt: unavailable
  Sigma altitude_sigma_m{};
  /// Horizontal covariance, East/North, m^2, row-major {EE, EN, NE, NN}; or `ellipse95`; neither: unavailable.
  std::optional<std::array<double, 4>> covariance_m2{};
  std::optional<Ellipse95> ellipse95{};
};

/// Station data of an RSU: v1 OriginatingRSUContainer (exactly one of the two
/// ids), v2 OriginatingRsuContainer (mapReference: at most one).
struct OriginatingRsu {
  std::optional<std::int64_t> intersection_id{}, road_segment_id{};
  std::optional<std::int64_t> region{};  ///< needs one of the ids
};

/// Sensor position (metres): a vehicle's sensor offset, an RSU's shape reference point / height.
struct Mounting {
  double x = 0, y = 0;
  std::optional<double> z{};
};

struct SensorBase {
  std::int64_t id = 0;  ///< sensorID / sensorId 0..255
  /// SensorType code of the version (the numbering differs from 8 on): sensor_type("lidar", version).
  std::int64_t type = 0;
  /// Radial shape: range and horizontal opening angles [start, end], both or neither (v1: required).
  std::optional<double> range_m{};
  std::optional<std::array<double, 2>> horizontal_opening_angle_deg{};
  std::optional<std::array<double, 2>> vertical_opening_angle_deg{};  ///< needs the radial shape
  std::optional<Mounting> mounting_m{};
  /// v1 freeSpaceConfidence, v2 perceptionRegionConfidence, 0..1; NaN: sent as unavailable(101); nullopt: not sent.
  std::optional<double> region_confidence{};
};

struct Class {
  /// As cpm::view names it ("vehicle/passengerCar", "vru/pedestrian/road-worker",
  /// "other/3"), or the last part of such a name when unique in the version ("pedestrian").
  std::string name{};
  std::optional<double> confidence{};        ///< 0..1; nullopt: unavailable(101)
  std::optional<std::int64_t> group_size{};  ///< v2 "group" only (clusterCardinalitySize), required there
};

struct ObjectBase {
  std::int64_t id = 0;  ///< v1 objectID 0..255, v2 objectId 0..65535
  /// Measurement time - reference time (positive: after it); nullopt: the DE's 0.
  std::optional<double> measurement_time_offset_s{};
  std::optional<double> age_s{};
  Position position{};
  std::optional<Velocity> velocity{};  ///< v1: absent gives x/ySpeed unavailable
  std::optional<Acceleration> acceleration{};
  /// From the frame's x axis, counter-clockwise.
  std::optional<double> yaw_deg{};
  Sigma yaw_sigma_deg{};  ///< needs yaw_deg
  /// v1 planarObjectDimension1/2, verticalObjectDimension; v2 objectDimensionX/Y/Z.
  std::optional<double> size_x_m{}, size_y_m{}, size_z_m{};
  Sigma size_x_sigma_m{}, size_y_sigma_m{}, size_z_sigma_m{};  ///< each needs its size
  std::vector<Class> classes{};                                ///< 0 (no classification) or 1..8
  /// 0..1: v1 objectConfidence (percent), v2 objectPerceptionQuality (0..15).
  std::optional<double> quality{};
  std::vector<std::int64_t> sensor_ids{};  ///< 0 (not sent) or 1..128 ids 0..255
};

/// What both versions carry at the top.
struct CpmBase {
  std::uint32_t station_id = 0;
  /// TimestampIts: ms since 2004-01-01T00:00:00.000 UTC counted in TAI (0..4398046511103).
  /// v1: generationDeltaTime = timestamp mod 65536; v2: referenceTime.
  std::int64_t timestamp_ms = 0;
  ReferencePosition reference_position{};
  std::optional<OriginatingRsu> originating_rsu{};  ///< at most one of it and originating_vehicle
  /// Overrides the count of the objects listed (a violation when smaller).
  std::optional<std::int64_t> number_of_perceived_objects{};
  /// Sends repeated sensor / object ids (the codec warns); otherwise they are an error.
  bool allow_repeated_ids = false;
};

// ---------------------------------------------------------------- v1 ---

namespace v1 {

/// TR 103 562 OriginatingVehicleContainer: heading and speed.
struct OriginatingVehicle {
  std::optional<double> heading_deg{};  ///< from North clockwise; nullopt: unavailable
  Sigma heading_sigma_deg{};
  std::optional<double> speed_mps{};  ///< >= 0; nullopt: unavailable
  Sigma speed_sigma_mps{};
};

struct Sensor : SensorBase {};
struct Object : ObjectBase {};

/// A TR 103 562 V2.1.1 CPM.
struct Cpm : CpmBase {
  std::int64_t station_type = 0;  ///< StationType 0..255: station_type("passengerCar")
  /// Sent instead of timestamp_ms mod 65536 when set (0..65535).
  std::optional<std::int64_t> generation_delta_time_ms{};
  std::optional<OriginatingVehicle> originating_vehicle{};
  std::vector<Sensor> sensors{};  ///< 0..128; empty: no container
  std::vector<Object> objects{};  ///< 0..255; empty: no container (its list is SIZE(1..128))
};

}  // namespace v1

// ---------------------------------------------------------------- v2 ---

namespace v2 {

/// TS 103 324 OriginatingVehicleContainer: the orientation angle (no speed).
struct OriginatingVehicle {
  std::optional<double> heading_deg{};  ///< orientationAngle, from North clockwise
  Sigma heading_sigma_deg{};
};

struct Sensor : SensorBase {
  bool shadowing_applies = true;
};

struct Object : ObjectBase {
  std::optional<double> yaw_rate_deg_per_s{};  ///< zAngularVelocity
  Sigma yaw_rate_sigma_deg_per_s{};            ///< needs yaw_rate_deg_per_s
};

/// A TS 103 324 V2.1.1 CPM. It needs at least one container (WrappedCpmContainers SIZE(1..8)).
struct Cpm : CpmBase {
  std::optional<OriginatingVehicle> originating_vehicle{};
  std::vector<Sensor> sensors{};  ///< 0..128; empty: no container
  std::vector<Object> objects{};  ///< 0..255
  /// A perceived object container is sent when there are objects, or when this is set (then with zero objects).
  bool perceived_object_container = false;
};

}  // namespace v2

// ------------------------------------------------------------ converting --

/// Never throws.
Result to_message(const v1::Cpm& c);
Result to_message(const v2::Cpm& c);

// ------------------------------------------------------------ the names --

/// A name and its code (ITS-Container V1.3.1 StationType; TR 103 562 / CDD SensorType).
struct Named {
  const char* name;
  int code;
};
const std::vector<Named>& station_types();
const std::vector<Named>& sensor_types(int version);
/// Case-insensitive; nullopt for an unknown name.
std::optional<std::int64_t> station_type(std::string_view name);
std::optional<std::int64_t> sensor_type(std::string_view name, int version);

}  // namespace cpm::physical
