// Building ITS radio frames around a payload: Ethernet II + GeoNetworking
// single-hop broadcast (SHB) + BTP-B, as a station sending CPMs does.
#pragma once
#include <array>
#include <cstdint>
#include <span>

#include "cpm/capture/its_packet.hpp"
#include "cpm/capture/types.hpp"

namespace cpm::capture {

struct FrameSpec {
  /// Source GN address; its MID is also the Ethernet source address.
  GnAddress source{false, 5, 0, {0x02, 0x00, 0x00, 0x00, 0x00, 0x01}};
  std::uint32_t gn_timestamp = 0;  ///< ms TAI mod 2^32, see its_timestamp_ms()
  std::int32_t latitude = 0;       ///< 1/10 micro degree
  std::int32_t longitude = 0;      ///< 1/10 micro degree
  bool position_accurate = false;  ///< PAI
  std::int16_t speed = 0;          ///< 0.01 m/s, -16384..16383
  std::uint16_t heading = 0;       ///< 0.1 degree, 0..3600
  /// Rounded up to what LT can express; 1 s and DP2 are what open stacks send a CPM with.
  std::uint32_t lifetime_ms = 1000;
  std::uint8_t traffic_class = 2;
  std::uint16_t btp_port = 2009;    ///< BTP-B destination port (2009: CPM)
  std::uint16_t btp_port_info = 0;  ///< BTP-B destination port info
  std::array<std::uint8_t, 6> destination_mac{0xff, 0xff, 0xff, 0xff, 0xff, 0xff};
  std::span<const std::uint8_t> payload;
};

/// Largest payload a frame can carry: GN PL is 16 bits and counts BTP's 4 bytes.
inline constexpr std::size_t max_its_payload = 65535 - 4;

/// Ethernet II (EtherType 0x8947) + GN basic header (version 1, NH common
/// header, LT, RHL 1) + common header (NH BTP-B, HT 5 / HST 0 = SHB, flags 0,
/// PL, MHL 1) + SHB extended header (source long position vector, 4 zero
/// media-dependent bytes) + BTP-B + payload. LINKTYPE_ETHERNET.
/// Returns an empty vector when the payload is longer than max_its_payload.
Bytes its_frame(const FrameSpec& spec);

/// The GN basic header LT octet for a lifetime: the smallest base (50 ms, 1 s,
/// 10 s, 100 s) whose multiplier (<= 63) reaches `ms`, rounded up; at most
/// 63 x 100 s. 60 s gives 60 x 1 s = 0xf1.
std::uint8_t encode_lifetime(std::uint32_t ms);
/// LT octet to milliseconds.
std::uint32_t decode_lifetime(std::uint8_t lt);

/// GN timestamp for a UTC time: TAI milliseconds since 2004-01-01T00:00:00Z
/// (Unix 1072915200) mod 2^32, with the leap seconds inserted since 2004
/// (2005-12-31, 2008-12-31, 2012-06-30, 2015-06-30, 2016-12-31).
std::uint32_t its_timestamp_ms(Timestamp utc);

/// The same without the wrap: TimestampIts (CPM v2 referenceTime), negative before 2004.
std::int64_t its_time_ms(Timestamp utc);

}  // namespace cpm::capture
