// v1 <-> v2 translation of a CPM (TR 103 562 V2.1.1 <-> TS 103 324 V2.1.1)
// through the SI model: the message is read in SI units (cpm::view and the
// members the view does not hold), written into the other version's
// cpm::physical model and converted with cpm::physical::to_message, so every
// value is re-quantised by the target's own DE.
//
// Nothing is lost silently. Both messages are read back into one
// version-neutral list of values (object coordinates in East/North: a v1
// vehicle's are rotated by its heading), and every value of the source that
// the target does not hold within the resolution of the two DEs (one unit of
// each), or does not hold at all, is a Loss with the source's field path.
// Every member of the source that the translation does not read is a Loss too.
//
//   auto r = cpm::translate::translate(message, {.to_version = 2, .timestamp_ms = t});
//   for (auto& l : r.losses) std::cerr << l.to_string() << '\n';
//   if (r.message && r.losses.empty()) cpm::encode(*r.message);
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "cpm/codec.hpp"

namespace cpm::translate {

struct Options {
  int to_version = 2;  ///< 1 or 2
  /// An absolute TimestampIts (ms since 2004, TAI) within 32.768 s of the
  /// generation time, e.g. a capture's frame time. v1 carries only
  /// generationDeltaTime = TimestampIts mod 65536, so v1 -> v2 needs it for
  /// referenceTime; v2 -> v1 uses it to tell whether the absolute time can be
  /// recovered (else that is a loss).
  std::optional<std::int64_t> timestamp_ms{};
  /// The station type the GeoNetworking header carries (capture input), which
  /// keeps a v1 stationType that v2 has no member for; nullopt: none.
  std::optional<int> gn_station_type{};
};

struct Loss {
  enum class Kind {
    dropped,  ///< the target version (or the translation) has no counterpart
    changed,  ///< the target holds it, but not within range or resolution
  };
  Kind kind = Kind::dropped;
  std::string
      path;  ///< of the source message: "payload.cpmContainers[2].containerData.perceivedObjects[0].zAngularVelocity"
  std::string message;
  std::string to_string() const;  ///< "<path>: dropped: ..." / "<path>: changed: ..."
};

struct Result {
  /// The translated message (it decodes, encodes and validates), when one could
  /// be made: values that do not fit are left out of it and listed in `losses`.
  std::optional<Message> message;
  std::vector<Loss> losses;
  /// Set when no message can be made (e.g. v1 -> v2 without a time).
  std::optional<Diagnostic> error;
};

/// Never throws. A message already of `to_version` is returned unchanged.
Result translate(const Message& m, const Options& options);

}  // namespace cpm::translate
