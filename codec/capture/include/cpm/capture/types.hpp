// Vocabulary shared by the capture library: byte buffers, capture timestamps,
// the link types it understands.
#pragma once
#include <compare>
#include <cstdint>
#include <vector>

namespace cpm::capture {

using Bytes = std::vector<std::uint8_t>;

/// A point in time as captures store it: seconds since the Unix epoch (UTC,
/// POSIX time, i.e. without leap seconds) plus nanoseconds (0..999'999'999).
struct Timestamp {
  std::int64_t seconds = 0;
  std::uint32_t nanoseconds = 0;
  auto operator<=>(const Timestamp&) const = default;
};

/// The tcpdump.org LINKTYPE_ values parse_its_packet() understands
/// (the same numbers as libpcap's DLT_ values on Linux).
namespace linktype {
inline constexpr int ethernet = 1;               ///< LINKTYPE_ETHERNET (DLT_EN10MB)
inline constexpr int ieee802_11 = 105;           ///< LINKTYPE_IEEE802_11, no radio header
inline constexpr int linux_sll = 113;            ///< LINKTYPE_LINUX_SLL (cooked v1)
inline constexpr int ieee802_11_radiotap = 127;  ///< LINKTYPE_IEEE802_11_RADIOTAP
inline constexpr int user0 = 147;                ///< LINKTYPE_USER0: a bare ITS PDU (see its_packet.hpp)
inline constexpr int linux_sll2 = 276;           ///< LINKTYPE_LINUX_SLL2 (cooked v2)
}  // namespace linktype

/// EtherType of GeoNetworking (IEEE registry, EN 302 636-4-1).
inline constexpr std::uint16_t ethertype_geonetworking = 0x8947;

}  // namespace cpm::capture
