// The reference CPM generation service (TS 103 324 clause 6.1; the TR 103 562
// rules are the same in substance): at each generation event it selects the
// perceived objects to include (the Type-A / Type-B inclusion rules), adds the
// sensor information container when due (first CPM, then every
// T_AddSensorInformation), and segments the result to a size limit. The
// reference IRSU sends its output; cpm-conform judges it without FAIL or WARN.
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
/// units, East/North relative to the station's reference position.
struct PerceivedObject {
  std::int64_t id = 0;      ///< v1: 0..255, v2: 0..65535
  double x_m = 0, y_m = 0;  ///< East, North
  double vx_mps = 0, vy_mps = 0;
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

struct StationConfig {
  int version = 2;  ///< 1: TR 103 562, 2: TS 103 324
  std::uint32_t station_id = 1;
  double latitude_deg = 0, longitude_deg = 0;  ///< an RSU: fixed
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
  /// when the content exceeds max_size. Throws std::runtime_error when the
  /// input cannot be encoded (e.g. an object id out of range for the version).
  std::vector<Bytes> generate(std::int64_t now_ms, std::span<const PerceivedObject> objects);

 private:
  struct Last {
    std::int64_t t_ms = 0;
    double x = 0, y = 0, speed = 0, direction_deg = 0;
  };
  bool type_a(const PerceivedObject& o);
  bool due(const PerceivedObject& o, const Last* last, std::int64_t now_ms) const;
  Message build(std::int64_t now_ms, bool with_sensors, std::span<const PerceivedObject* const> objects) const;

  StationConfig cfg_;
  std::optional<std::int64_t> last_sensor_ms_;
  std::unordered_map<std::int64_t, Last> last_;
  std::unordered_map<std::string, bool> type_a_;  ///< by class_name
};

}  // namespace cpm::reference
