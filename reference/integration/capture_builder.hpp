// Test support: captures made of CPMs (frames as a station sends them) fed to the judge,
// and the reference generation service run over a small scene.
#pragma once
#include <cmath>
#include <string>
#include <vector>

#include "cpm/capture/its_frame.hpp"
#include "cpm/capture/types.hpp"
#include "cpm/codec.hpp"
#include "cpm/conform/judge.hpp"

namespace cpm::conform::test {

inline constexpr std::int64_t kLeapSeconds = 5;  // inserted since 2004, the last at the end of 2016
inline constexpr std::int64_t kItsEpochUnix = 1072915200;

/// TimestampIts of a Unix time after 2017 (TAI: the leap seconds counted).
inline std::int64_t its_ms(double unix_s) {
  return std::llround((unix_s - static_cast<double>(kItsEpochUnix) + static_cast<double>(kLeapSeconds)) * 1000.0);
}
inline double unix_s(std::int64_t its) {
  return static_cast<double>(its) / 1000.0 + static_cast<double>(kItsEpochUnix - kLeapSeconds);
}

/// The radio frame of a roadside unit's CPM (the generation service plays one by default).
inline capture::FrameSpec rsu_frame() {
  capture::FrameSpec spec;
  spec.source.station_type = 15;
  return spec;
}

/// One transmitted CPM: capture time and the BTP payload, with its radio frame's headers.
struct Tx {
  double time_s = 0;  ///< Unix time of capture
  Bytes payload;
  capture::FrameSpec spec = rsu_frame();
  bool bare = false;  ///< LINKTYPE_USER0: the payload alone
};

inline capture::Timestamp timestamp(double unix) {
  capture::Timestamp t;
  t.seconds = static_cast<std::int64_t>(std::floor(unix));
  t.nanoseconds = static_cast<std::uint32_t>(std::llround((unix - std::floor(unix)) * 1e9));
  if (t.nanoseconds >= 1'000'000'000u) t.seconds += 1, t.nanoseconds -= 1'000'000'000u;
  return t;
}

inline Report judge(const std::vector<Tx>& txs, Options options = {}) {
  Judge j(std::move(options));
  std::uint64_t n = 0;
  for (auto& tx : txs) {
    Bytes frame;
    int linktype = capture::linktype::user0;
    if (tx.bare) {
      frame = tx.payload;
    } else {
      auto spec = tx.spec;
      spec.payload = tx.payload;
      frame = capture::its_frame(spec);
      linktype = capture::linktype::ethernet;
    }
    capture::Frame f;
    f.number = ++n;
    f.time = timestamp(tx.time_s);
    f.linktype = linktype;
    f.caplen = f.len = static_cast<std::uint32_t>(frame.size());
    f.bytes = frame;
    j.add(f);
  }
  return j.finish();
}

inline const VerdictLine* line(const Report& r, const std::string& id, std::uint32_t station = 0) {
  for (auto& v : r.verdicts)
    if (v.id == id && (station == 0 || v.station == station)) return &v;
  return nullptr;
}

inline std::string dump(const Report& r) { return to_text(r); }

}  // namespace cpm::conform::test
