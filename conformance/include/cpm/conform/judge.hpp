// Judging a capture of CPMs against the catalogue (catalogue.hpp), station by
// station. Streaming: frames are fed one at a time; memory grows with the
// stations and the objects they track, not with the frames.
#pragma once
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cpm/capture/capture_reader.hpp"
#include "cpm/codec.hpp"
#include "cpm/conform/catalogue.hpp"

namespace cpm::conform {

struct Options {
  /// The capture may miss frames (over the air): verdicts a lost frame could
  /// explain become INCONC.
  bool lossy = false;
  /// 0: the version from header.protocolVersion; 1 or 2: judge every CPM as
  /// that version (a different protocolVersion is then a CPMn-FMT-001 finding).
  int version = 0;
  /// Shell-style patterns on test purpose ids ("CPM2-TIM-*"); empty: all.
  std::vector<std::string> only;
  /// MTU_CPM in octets as the user states it (CPMn-SEG-003 then FAILs above
  /// it); nullopt: the default limit, and only a WARN.
  std::optional<std::size_t> max_size;
  /// v2: the CDD dialect to read every CPM in (CPM2-FMT-012 is then not observed); nullopt:
  /// each station's, worked out from its frames (Judge).
  std::optional<Cdd> cdd;
};

/// One line of the verdict table: a test purpose for a station.
struct VerdictLine {
  std::string id;
  std::string clause;
  std::uint32_t station = 0;
  Verdict verdict = Verdict::Inconc;
  /// Observations that gave this verdict (for PASS: the observations checked).
  std::uint64_t count = 0;
  /// The first frame that gave this verdict (0: none, e.g. INCONC for lack of data).
  std::uint64_t first_frame = 0;
  std::string evidence;  ///< what the first such observation saw
};

struct StationSummary {
  std::uint32_t station = 0;
  int version = 0;
  std::uint64_t messages = 0;     ///< CPMs attributed to the station (decodable or not)
  std::uint64_t undecodable = 0;  ///< of which the decoder rejected
  std::uint64_t events = 0;       ///< generation events (segments of one event count once)
  std::uint64_t segmented_events = 0;
  std::uint64_t first_frame = 0, last_frame = 0;
  double duration_s = 0;  ///< first to last message, capture time
  /// Capture-time intervals between consecutive generation events, ms.
  std::optional<double> interval_min_ms, interval_mean_ms, interval_max_ms;
  std::uint64_t objects = 0;          ///< perceived objects listed, over all messages
  std::uint64_t max_size = 0;         ///< largest message, octets
  std::string cpm_containers_length;  ///< v2: the length form(s) used; empty for v1
  /// v2: the CDD dialect of the station's messages: "3.1", "4.x", "either" (no value whose bits
  /// the dialects read differently), "mixed" (messages of both), "undetermined" (only messages
  /// that decode in both to different values besides "either" ones); empty for v1 or when
  /// nothing decoded. With Options::cdd: the given dialect.
  std::string cdd;
  /// v2: messages that decode completely in both dialects to different values, of which
  /// `cdd_undetermined` were judged in the CDD 3.1 reading because nothing decided the dialect.
  std::uint64_t cdd_ambiguous = 0, cdd_undetermined = 0;
};

struct CaptureSummary {
  std::uint64_t frames = 0;
  std::uint64_t cpm_frames = 0;          ///< frames judged as carrying a CPM
  std::uint64_t other_frames = 0;        ///< other ITS traffic, beacons, non-ITS frames
  std::uint64_t undecodable_frames = 0;  ///< encrypted, unknown link type, ...
  std::uint64_t damaged_frames = 0;      ///< truncated or inconsistent headers
  std::uint64_t unattributed = 0;        ///< CPM payloads too short to name a station
  std::vector<std::string> notes;        ///< damaged captures, frames out of time order, ...
};

struct Report {
  CaptureSummary capture;
  std::vector<StationSummary> stations;  ///< by station id
  std::vector<VerdictLine> verdicts;     ///< by station, then catalogue order
  bool any_fail() const;
};

/// CPM v2 dialects (CPM2-FMT-012): a station's dialect is that of its first message that decodes
/// completely in only one of CDD 3.1 and CDD 4.x; its messages that decode in both to different
/// values (ambiguous) are read in it. An ambiguous message that arrives before the station's
/// dialect is known is held, with the station's messages after it (their order is kept), until
/// a message decides the dialect; at most kMaxHeldPerStation messages, or to the end of the
/// capture: then the held ambiguous ones are judged in the CDD 3.1 reading (what TS 103 324
/// imports) and CPM2-FMT-012 is INCONC naming the first. Memory stays bounded per station.
inline constexpr std::size_t kMaxHeldPerStation = 64;

class Judge {
 public:
  explicit Judge(Options options = {});
  Judge(Judge&&) noexcept;
  Judge& operator=(Judge&&) noexcept;
  ~Judge();

  /// Judges one captured frame (any link type the capture reader knows; a
  /// LINKTYPE_USER0 frame is a bare CPM). Frames are expected in capture order.
  void add(const capture::Frame& frame);
  /// Records that the capture was damaged (the reader's error()).
  void note(std::string message);
  /// Closes open events and computes the verdicts. The judge is spent afterwards.
  Report finish();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Per-station summary and one line per test purpose.
std::string to_text(const Report& report);
/// {"capture": {...}, "stations": [...], "verdicts": [{"id", "clause", "station",
/// "verdict", "count", "first_frame", "evidence"}]}
std::string to_json(const Report& report);

/// Shell-style match (`*`, `?`), for Options::only.
bool matches(std::string_view pattern, std::string_view id);

}  // namespace cpm::conform
