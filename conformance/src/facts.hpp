// What the test purposes need to know about one decoded CPM, the same for both
// versions (times in ms, distances in m, angles in degrees).
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "areas.hpp"
#include "cpm/codec.hpp"

namespace cpm::conform {

struct ObjectFacts {
  std::optional<std::int64_t> id;
  /// Position relative to the reference position, East / North (a v1 vehicle's
  /// frame is rotated by its heading).
  std::optional<double> east_m, north_m;
  std::optional<double> x_m, y_m;  ///< as sent: the station's frame (v1 vehicle: x forward, y left)
  /// Ground speed and velocity direction (East = 0, CCW); a v1 vehicle's relative velocity has
  /// its own added (nullopt when the sender's speed or heading is unavailable).
  std::optional<double> speed_mps, direction_deg;
  bool type_a = false;  ///< VRU-like (TS 103 324 Type-A; v1 person / animal)
  std::optional<double> age_ms;
  bool age_at_cap = false;           ///< objectAge at its "or more" value
  std::int64_t measurement_raw = 0;  ///< v2 measurementDeltaTime / v1 timeOfMeasurement
  std::optional<std::int64_t> age_raw;
  std::optional<std::int64_t> quality_raw;  ///< v2 objectPerceptionQuality (0..15)
  std::vector<std::int64_t> sensor_ids;
};

struct RegionFacts {
  std::int64_t measurement_raw = 0;
  std::vector<std::int64_t> sensor_ids;
  std::optional<std::int64_t> number_of_objects;
  std::vector<std::int64_t> object_ids;
  bool lists_objects = false;  ///< perceivedObjectIds present
  std::optional<Area> area;    ///< nullopt: a radial shape or an unknown alternative
};

struct FreeSpaceFacts {
  std::optional<Area> area;
  std::int64_t confidence = 0;  ///< freeSpaceConfidence: 0 unknown, 1..100 %, 101 unavailable
};

// (facts.cpp's clear_but_objects resets every member: a new one is reset there too)
struct MessageFacts {
  int version = 0;
  std::uint32_t station = 0;
  std::int64_t protocol_version = 0, message_id = 0;
  /// v2 referenceTime (TimestampIts, ms); v1 generationDeltaTime (mod 65 536).
  std::int64_t reference = 0;
  std::optional<std::int64_t> segment, segments;  ///< thisMsgNo / totalMsgNo (v1: thisSegmentNum / totalMsgSegments)
  std::optional<double> latitude_deg, longitude_deg;

  bool has_sensor_information = false;
  std::vector<std::int64_t> sensor_ids;
  std::uint64_t sensor_fingerprint = 0;  ///< changes when the sensor information does
  bool has_regions = false;
  std::vector<RegionFacts> regions;
  std::vector<std::int64_t> container_ids;  ///< v2
  /// The originating station as the message says (v1 stationType / station data container, v2
  /// originating container): 0 unknown, 1 vehicle, 2 RSU.
  int originating = 0;
  std::optional<double> rate_min_hz, rate_max_hz;  ///< v2 messageRateRange
  /// (numberOfPerceivedObjects, objects listed) per perceived object container.
  std::vector<std::pair<std::int64_t, std::size_t>> object_counts;
  std::vector<ObjectFacts> objects;

  // v1 only
  std::optional<std::int64_t> station_type;
  int station_data = 0;  ///< 0 none, 1 originating vehicle, 2 originating RSU, 3 unknown alternative
  bool has_free_space = false;
  std::vector<std::vector<std::int64_t>> free_space_sensor_ids;
  std::vector<FreeSpaceFacts> free_space;

  /// facts_of's: the elements an earlier message had beyond this one's counts, kept with their
  /// vectors' storage for the next message that has more.
  struct Storage {
    std::vector<ObjectFacts> objects;
    std::vector<RegionFacts> regions;
    std::vector<std::vector<std::int64_t>> free_space_sensor_ids;
  } storage;
};

MessageFacts facts_of(const Message& m);
/// Empties `f` (the facts of no message) but keeps its storage.
void clear_facts(MessageFacts& f);
/// The same into `into`, whatever it held, reusing its vectors' storage (the judge keeps one for
/// every frame: no allocation per frame once it has seen the largest message).
void facts_of(const Message& m, MessageFacts& into);

}  // namespace cpm::conform
