// The reference CPM generation service (TS 103 324 clause 6.1; the TR 103 562
// rules are the same in substance): at each generation event it selects the
// perceived objects to include (the Type-A / Type-B inclusion rules), adds the
// sensor information container when due (first CPM, then every
// T_AddSensorInformation), and segments the result to a size limit. The
// sender is a roadside unit at the configured position or a vehicle moving
// through the same local frame; cpm-conform judges the output of either
// without FAIL or WARN.
//
// Frames. All input is East/North metres in one local frame fixed at the
// configured origin (StationConfig::latitude_deg / longitude_deg), velocities
// over ground. The service converts into the message's frame:
//   - RSU: the reference position is the origin, objects are sent as given.
//   - vehicle, v2: the reference position is the ego position; objects x East,
//     y North relative to it, velocities over ground (TS 103 324).
//   - vehicle, v1: the reference position is the ego position; objects in the
//     vehicle frame (ISO 8855: x forward, y left) relative to it, velocities
//     relative to the vehicle (ground velocity minus the ego velocity), both
//     rotated by the heading (TR 103 562). Forward is (sin h, cos h) in
//     East/North, as cpm::view's readers rotate it back.
// The inclusion rules compare the input, so they see absolute positions and
// ground velocities whatever the sender does.
#pragma once
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <unordered_map>
#include <vector>

#include "cpm/codec.hpp"

namespace cpm::reference {

/// A road user as the station's tracker sees it at a generation event: SI
/// units, East/North of the configured origin (for an RSU its reference
/// position), velocity over ground.
struct PerceivedObject {
  std::int64_t id = 0;            ///< v1: 0..255, v2: 0..65535
  double x_m = 0, y_m = 0;        ///< East, North
  double vx_mps = 0, vy_mps = 0;  ///< over ground, East, North
  double sigma_position_m = 0.3, sigma_velocity_mps = 0.3;
  /// cpm::view class name ("vehicle/passengerCar", "vru/pedestrian"; v1 "person/pedestrian"), or
  /// any short form the physical input takes ("pedestrian"); the inclusion rule reads the class
  /// the message carries (cpm::rules::type_a).
  std::string class_name = "vehicle/passengerCar";
  double class_confidence = 0.9;
  double age_s = 0;  ///< since first detection
};

struct Sensor {
  int id = 1;
  std::string type = "lidar";  ///< physical input names (docs/physical-input.md)
  double range_m = 80;
};

enum class StationKind {
  rsu,      ///< originating RSU container; v1 stationType 15 (roadSideUnit)
  vehicle,  ///< originating vehicle container (v1 heading and speed, v2 orientationAngle); v1 stationType 5
};

/// A vehicle sender's own state at a generation event, in the objects' frame.
struct EgoState {
  double east_m = 0, north_m = 0;  ///< of the configured origin
  double heading_deg = 0;          ///< from North, clockwise; the vehicle moves along it
  double speed_mps = 0;            ///< over ground, >= 0
  double sigma_heading_deg = 0.5, sigma_speed_mps = 0.1;
};

struct StationConfig {
  int version = 2;  ///< 1: TR 103 562, 2: TS 103 324
  StationKind kind = StationKind::rsu;
  std::uint32_t station_id = 1;
  /// The origin of the input's East/North frame: an RSU's reference position. A vehicle's
  /// position is converted from it on a local flat Earth (WGS84 equatorial radius), good
  /// for a few kilometres.
  double latitude_deg = 0, longitude_deg = 0;
  /// The reference position's standard deviation per axis (m): an RSU's survey, a vehicle's
  /// localisation. The CPM carries it as its 95 % ellipse, rounded up to the DE's resolution.
  double sigma_position_m = 0.1;
  std::vector<Sensor> sensors{Sensor{}};
  /// MTU_CPM: the largest UPER message; larger content is segmented.
  std::size_t max_size = 1100;
  int sensor_id_of_objects = 1;  ///< sensorIdList of every object
};

class GenerationService {
 public:
  explicit GenerationService(StationConfig config);

  /// One generation event at `now_ms` (TimestampIts: TAI ms since 2004). Returns the
  /// CPMs to send now, in order: none when nothing is due, several segments
  /// when the content exceeds max_size. `ego`: a vehicle's own state now (required for a
  /// vehicle, nullptr for an RSU). Throws std::runtime_error when the input cannot be encoded
  /// (e.g. an object id out of range for the version) or `ego` does not fit the kind.
  std::vector<Bytes> generate(std::int64_t now_ms, std::span<const PerceivedObject> objects,
                              const EgoState* ego = nullptr);

 private:
  struct Last {
    std::int64_t t_ms = 0;
    double x = 0, y = 0, speed = 0, direction_deg = 0;
  };
  bool type_a(const PerceivedObject& o);
  bool due(const PerceivedObject& o, const Last* last, std::int64_t now_ms) const;
  Message build(std::int64_t now_ms, bool with_sensors, std::span<const PerceivedObject* const> objects,
                const EgoState* ego) const;

  StationConfig cfg_;
  std::optional<std::int64_t> last_sensor_ms_;
  std::unordered_map<std::int64_t, Last> last_;
  std::unordered_map<std::string, bool> type_a_;  ///< by class_name
};

}  // namespace cpm::reference
