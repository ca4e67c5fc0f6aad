// its_frame(): Ethernet + GeoNetworking SHB + BTP-B around a payload, and the
// GeoNetworking lifetime and timestamp encodings.
#include <array>

#include "layers.hpp"

namespace cpm::capture {

namespace {
// LT base (2 bits) in milliseconds: 50 ms, 1 s, 10 s, 100 s (9.6.4).
constexpr std::array<std::uint32_t, 4> lifetime_base_ms{50, 1'000, 10'000, 100'000};
}  // namespace

std::uint8_t encode_lifetime(std::uint32_t ms) {
  for (std::uint8_t base = 0; base < lifetime_base_ms.size(); ++base) {
    const std::uint64_t multiplier = (std::uint64_t{ms} + lifetime_base_ms[base] - 1) / lifetime_base_ms[base];
    if (multiplier <= 63) return static_cast<std::uint8_t>(multiplier << 2 | base);
  }
  return 63 << 2 | 3;
}

std::uint32_t decode_lifetime(std::uint8_t lt) {
  return static_cast<std::uint32_t>(lt >> 2) * lifetime_base_ms[lt & 0x03];
}

std::int64_t its_time_ms(Timestamp utc) {
  // Unix times at which a leap second had just been inserted (the next day's 00:00 UTC).
  constexpr std::array<std::int64_t, 5> after_leap{1136073600, 1230768000, 1341100800, 1435708800, 1483228800};
  constexpr std::int64_t its_epoch = 1072915200;  // 2004-01-01T00:00:00Z
  std::int64_t leap = 0;
  for (std::int64_t t : after_leap) leap += utc.seconds >= t ? 1 : 0;
  return (utc.seconds - its_epoch + leap) * 1000 + static_cast<std::int64_t>(utc.nanoseconds / 1'000'000);
}

std::uint32_t its_timestamp_ms(Timestamp utc) {
  return static_cast<std::uint32_t>(its_time_ms(utc));  // mod 2^32 (two's complement for times before 2004)
}

Bytes its_frame(const FrameSpec& spec) {
  if (spec.payload.size() > max_its_payload) return {};
  Bytes out;
  out.reserve(14 + 4 + 8 + 28 + 4 + spec.payload.size());
  detail::append_ethernet(out, spec.destination_mac, spec.source.mid, ethertype_geonetworking);
  detail::append_gn_shb(out, spec, static_cast<std::uint16_t>(4 + spec.payload.size()));
  detail::append_btp_b(out, spec.btp_port, spec.btp_port_info);
  out.insert(out.end(), spec.payload.begin(), spec.payload.end());
  return out;
}

}  // namespace cpm::capture
