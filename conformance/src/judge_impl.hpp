// Internal to cpm_conform: the judge's state per station and Judge::Impl. Frames come in
// through judge.cpp; the checks are split by catalogue group over judge_<group>.cpp.
#pragma once
#include "cpm/conform/judge.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <deque>
#include <map>
#include <numbers>
#include <set>
#include <unordered_map>
#include <unordered_set>

#include "cpm/capture/its_frame.hpp"
#include "cpm/capture/its_packet.hpp"
#include "cpm/rules.hpp"
#include "facts.hpp"
#include "limits.hpp"

namespace cpm::conform {
namespace judging {

using namespace limits;

// The test purposes by their version-independent part; the catalogue says which versions have each.
enum Tp {
  FMT001,
  FMT002,
  FMT003,
  FMT004,
  FMT005,
  FMT006,
  FMT007,
  FMT008,
  FMT009,
  FMT010,
  FMT011,
  FMT012,
  FMT013,
  FMT014,
  FMT015,
  TIM001,
  TIM002,
  TIM003,
  TIM004,
  TIM005,
  CAD001,
  CAD002,
  CAD003,
  OBJ001,
  OBJ002,
  OBJ003,
  OBJ004,
  OBJ005,
  OBJ006,
  SEG001,
  SEG002,
  SEG003,
  SEG004,
  SEG005,
  TRN001,
  TRN002,
  TRN003,
  kTpCount
};
// The judge's tallies by catalogue key (TestPurpose::key).
inline constexpr std::array<std::string_view, kTpCount> kTpName = {
    "FMT-001", "FMT-002", "FMT-003", "FMT-004", "FMT-005", "FMT-006", "FMT-007", "FMT-008", "FMT-009", "FMT-010",
    "FMT-011", "FMT-012", "FMT-013", "FMT-014", "FMT-015", "TIM-001", "TIM-002", "TIM-003", "TIM-004", "TIM-005",
    "CAD-001", "CAD-002", "CAD-003", "OBJ-001", "OBJ-002", "OBJ-003", "OBJ-004", "OBJ-005", "OBJ-006", "SEG-001",
    "SEG-002", "SEG-003", "SEG-004", "SEG-005", "TRN-001", "TRN-002", "TRN-003"};

std::string fmt(const char* f, auto... a) {
  char buf[512];
  std::snprintf(buf, sizeof buf, f, a...);
  return buf;
}

struct Tally {
  std::array<std::uint64_t, 4> n{};
  std::array<std::uint64_t, 4> first{};
  std::array<std::string, 4> evidence;
  // `ev` is only called for the first observation of each verdict.
  template <class F>
  void see(Verdict v, std::uint64_t frame, F&& ev) {
    auto i = static_cast<std::size_t>(v);
    if (n[i]++ == 0) {
      first[i] = frame;
      evidence[i] = ev();
    }
  }
};

struct ObjectState {
  double last_ms = 0;  // time (Event::gen_ms) of the event that last included it
  bool last_on_reference = false;
  std::uint64_t last_frame = 0;
  std::optional<double> east, north, speed, direction;
};

struct Event {
  double t_ms = 0;  // capture time of its first message
  // Its generation time on the capture clock: the reference time, when that is on the
  // TimestampIts clock (within kTimeOffset of the capture time); else t_ms.
  double gen_ms = 0;
  bool on_reference = false;
  std::uint64_t frame = 0;
  std::int64_t reference = 0;
  std::uint64_t messages = 0;
  Bytes first_payload;  // of an unsegmented event: told apart from a repetition (SEG-005)
  bool segmented = false;
  std::int64_t total = 0;
  std::uint64_t seen = 0;  // bit i: segment i+1 seen (segments 1..8 in v2, 1..127 in v1: only 64 tracked)
  std::int64_t first_segment = 0;
  bool sensor_information = false, sensor_information_in_first = false;
  bool regions = false, regions_in_first = false;
  std::uint64_t sensor_fingerprint = 0;
  bool type_a_due = false;
  std::uint64_t sensor_frame = 0;
};

// What the judge knows of one decoded CPM: what the decoder said, and the message when it
// decoded (the judge's one reused Message, or a held frame's own).
struct Decoded : DecodeStatus {
  const Message* message = nullptr;  // set exactly when `error` is not
};

// A frame held until its station's CDD dialect is known (kMaxHeldPerStation).
struct Held {
  capture::ItsPacket pkt;  // its payload points into `payload`
  Bytes payload;
  DecodeStatus status;
  std::optional<Message> message;  // a copy of what it decoded to
  std::uint64_t frame = 0;
  double t_ms = 0;
  bool mislabelled = false;
};

struct Station {
  std::uint32_t id = 0;
  int version = 0;
  StationSummary summary;
  std::array<Tally, kTpCount> tally;

  bool open = false;
  Event cur;
  std::optional<Event> prev;       // the last closed event
  std::deque<double> event_times;  // recent events' times (Event::gen_ms), ascending
  std::optional<double> first_event_ms;
  std::optional<double> last_sensor_ms;  // event with sensor information (Event::gen_ms)
  bool last_sensor_on_reference = false;
  bool rsu = false;                                // a message or the GN address says roadside unit
  std::optional<double> rate_min_hz, rate_max_hz;  // widest messageRateRange announced
  std::uint64_t rate_frame = 0;
  std::optional<double> first_gen_ms, last_gen_ms;
  std::uint64_t gen_events = 0;
  std::uint64_t last_sensor_frame = 0;
  std::uint64_t last_sensor_fingerprint = 0;
  std::vector<std::int64_t> sensor_ids;  // latest sensor information
  bool sensor_seen = false;
  std::unordered_map<std::int64_t, ObjectState> objects;
  // The objects of the open event so far, when it is segmented (SEG-004). Here, not in Event:
  // an event is moved twice, and only the open one's are asked.
  std::unordered_set<std::int64_t> event_object_ids;
  std::uint64_t events_since_prune = 0;

  bool origin_set = false;
  double lat0 = 0, lon0 = 0, coslat0 = 1;
  std::optional<std::int64_t> first_offset;
  double interval_sum = 0;
  std::uint64_t intervals = 0;
  double first_ms = 0, last_ms = 0;
  bool form_without = false, form_with = false;

  // CDD dialect (v2)
  std::optional<CddReading> dialect;             // Cdd3 / Cdd4: the first unambiguous message's
  std::uint64_t first_cdd3 = 0, first_cdd4 = 0;  // first message that reads only in 3.1 / 4.x
  bool any_v2 = false;
  std::deque<Held> held;
  Bytes spare_payload;  // the storage of a forgotten event's first_payload, for the next event's
};

inline DecodeOptions decode_options(std::optional<CpmContainersLength> form, std::optional<Cdd> cdd) {
  DecodeOptions o;
  o.cpm_containers_length = form;
  o.cdd = cdd;
  return o;
}

inline double ms_of(capture::Timestamp t) { return static_cast<double>(t.seconds) * 1000.0 + t.nanoseconds / 1e6; }

/// A reference time's offset (ms) from the capture time `t_ms` converted to TimestampIts; v1's
/// generationDeltaTime (mod 65 536) is taken into -32 768..32 767.
std::int64_t reference_offset(int version, std::int64_t reference, double t_ms);

/// The tolerance between two event times (Event::gen_ms): kJitter when both are reference
/// times, kQueueing when one is a capture time.
inline double tolerance(bool a_on_reference, bool b_on_reference) {
  return static_cast<double>(a_on_reference && b_on_reference ? kJitter : kQueueing);
}

inline double wrap_deg(double d) {
  while (d > 180) d -= 360;
  while (d <= -180) d += 360;
  return d;
}

}  // namespace judging

using namespace judging;

struct Judge::Impl {
  Options opt;
  CaptureSummary capture;
  std::optional<double> capture_start_ms;  // the first frame's time, whatever it carries
  std::map<std::pair<std::uint32_t, int>, Station> stations;
  // The frames' CPMs are decoded into this one message (decode() reuses its storage), and a
  // payload decoded as another version than it says is copied into `relabelled`.
  Message message;
  Bytes relabelled;
  MessageFacts facts;  // of the frame being judged (facts_of reuses its storage)
  // Decodes `bytes` into `message`.
  Decoded decode(std::span<const std::uint8_t> bytes, const DecodeOptions& options) {
    Decoded d;
    decode(d, bytes, options);
    return d;
  }
  // The same into `d` (one move of the status fewer).
  void decode(Decoded& d, std::span<const std::uint8_t> bytes, const DecodeOptions& options) {
    static_cast<DecodeStatus&>(d) = cpm::decode(bytes, message, options);
    d.message = d ? &message : nullptr;
  }

  // The stations last looked up, by a hash of (id, version): a frame of a known station finds
  // it with one comparison instead of the map's walk (whose branches the stations' interleaving
  // defeats). The map's nodes stay where they are, and no station is erased.
  struct StationSlot {
    std::uint64_t key = 0;
    Station* station = nullptr;  // (none: an empty slot)
  };
  std::array<StationSlot, 64> station_slots{};
  Station& station(std::uint32_t id, int version) {
    const std::uint64_t key = std::uint64_t{id} << 32 | static_cast<std::uint32_t>(version);
    StationSlot& slot = station_slots[(key * 0x9e3779b97f4a7c15ull) >> 58];
    if (slot.station && slot.key == key) return *slot.station;
    auto [it, fresh] = stations.try_emplace({id, version});
    if (fresh) {
      it->second.id = id;
      it->second.version = version;
      it->second.summary.station = id;
      it->second.summary.version = version;
    }
    slot = {key, &it->second};
    return it->second;
  }

  void add(const capture::Frame& frame);
  void release(Station& s);
  void dialect(Station& s, const Decoded& d, std::uint64_t frame, bool undetermined);
  void judge(Station& s, const MessageFacts& f, const Decoded& d, const capture::ItsPacket& pkt, std::uint64_t frame,
             double t_ms, std::size_t size, bool mislabelled);
  // `offset`: reference_offset() of the message
  void begin_event(Station& s, const MessageFacts& f, std::uint64_t frame, double t_ms, std::int64_t offset,
                   std::span<const std::uint8_t> payload);
  void close_event(Station& s);
  bool event_between(const Station& s, double from_ms, double before_ms) const;

  // The checks, by catalogue group (judge_<group>.cpp), in the order judge() calls them.
  void transport(Station& s, const capture::ItsPacket& pkt, std::uint64_t frame);
  void format(Station& s, const MessageFacts& f, const Decoded& d, std::uint64_t frame, bool mislabelled);
  void sensor_references(Station& s, const MessageFacts& f, std::uint64_t frame);                   // FMT-009, FMT-011
  void perception_regions(Station& s, const MessageFacts& f, std::uint64_t frame);                  // FMT-010
  void message_size(Station& s, std::uint64_t frame, std::size_t size);                             // SEG-003
  void segment_numbering(Station& s, const MessageFacts& f, std::uint64_t frame, bool same_event);  // SEG-001
  void event_segments(Station& s);                                                                  // SEG-002
  void event_timing(Station& s, const MessageFacts& f, std::uint64_t frame, double t_ms, const Event& now,
                    std::span<const std::uint8_t> payload);  // TIM-001..003, SEG-005
  void reference_time(Station& s, const MessageFacts& f, std::uint64_t frame, double t_ms,
                      std::int64_t offset);                                        // TIM-004
  void measurement_times(Station& s, const MessageFacts& f, std::uint64_t frame);  // TIM-005
  void event_cadence(Station& s);                                                  // CAD-*
  void objects(Station& s, const MessageFacts& f, std::uint64_t frame);            // OBJ-*, SEG-004
  void station_type(Station& s, const MessageFacts& f, const capture::ItsPacket& pkt, std::uint64_t frame);  // FMT-014
  void message_rate(Station& s, const MessageFacts& f, std::uint64_t frame);                                 // FMT-013
  void message_rate_at_end(Station& s);                                                                      // FMT-013
  void areas(Station& s, const MessageFacts& f, std::uint64_t frame);                                        // FMT-015
};

}  // namespace cpm::conform
