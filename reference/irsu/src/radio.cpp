#include "cpm/reference/irsu/radio.hpp"

#include <cmath>

#include "cpm/capture/its_frame.hpp"

namespace cpm::reference::irsu {

capture::Bytes radio_frame(const SentCpm& c, const IrsuOptions& o) {
  capture::FrameSpec spec;
  spec.source.station_type = 15;
  for (int i = 0; i < 4; ++i) spec.source.mid[2 + i] = static_cast<std::uint8_t>(o.station_id >> (8 * (3 - i)));
  spec.source.mid[0] = 0x02;  // locally administered
  spec.gn_timestamp = static_cast<std::uint32_t>(c.reference_its_ms & 0xffffffff);
  spec.latitude = static_cast<std::int32_t>(std::llround(o.latitude_deg * 1e7));
  spec.longitude = static_cast<std::int32_t>(std::llround(o.longitude_deg * 1e7));
  spec.position_accurate = true;
  spec.payload = c.uper;
  return capture::its_frame(spec);
}

capture::Timestamp capture_timestamp(double unix_s) {
  capture::Timestamp t;
  t.seconds = static_cast<std::int64_t>(std::floor(unix_s));
  auto ns = std::llround((unix_s - std::floor(unix_s)) * 1e9);
  if (ns >= 1'000'000'000) t.seconds += 1, ns -= 1'000'000'000;
  t.nanoseconds = static_cast<std::uint32_t>(ns);
  return t;
}

}  // namespace cpm::reference::irsu
