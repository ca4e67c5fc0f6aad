// Internal: one function per protocol layer, reading from and writing to bytes.
// Every layer sees a Slice (its bytes plus where they sit in the frame) so that
// messages can name absolute byte offsets.
#pragma once
#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>

#include "cpm/capture/its_frame.hpp"
#include "cpm/capture/its_packet.hpp"
#include "cpm/capture/types.hpp"

namespace cpm::capture::detail {

using Status = ItsPacketResult::Status;

/// A part of the frame: its bytes and the offset of bytes[0] in the frame.
struct Slice {
  std::span<const std::uint8_t> bytes;
  std::size_t offset = 0;

  std::size_t size() const { return bytes.size(); }
  /// Bytes [from, from + n) (clamped to the end); offsets stay absolute.
  Slice sub(std::size_t from, std::size_t n = static_cast<std::size_t>(-1)) const {
    if (from > bytes.size()) from = bytes.size();
    n = std::min(n, bytes.size() - from);
    return {bytes.subspan(from, n), offset + from};
  }
  std::uint8_t u8(std::size_t i) const { return bytes[i]; }
  std::uint16_t be16(std::size_t i) const { return static_cast<std::uint16_t>(bytes[i] << 8 | bytes[i + 1]); }
  std::uint32_t be32(std::size_t i) const {
    return std::uint32_t{bytes[i]} << 24 | std::uint32_t{bytes[i + 1]} << 16 | std::uint32_t{bytes[i + 2]} << 8 |
           bytes[i + 3];
  }
  std::uint16_t le16(std::size_t i) const { return static_cast<std::uint16_t>(bytes[i] | bytes[i + 1] << 8); }
  std::uint32_t le32(std::size_t i) const {
    return bytes[i] | std::uint32_t{bytes[i + 1]} << 8 | std::uint32_t{bytes[i + 2]} << 16 |
           std::uint32_t{bytes[i + 3]} << 24;
  }
};

/// Why a layer stopped: NotCpm, NotDecodable or Error, with the message.
struct Stop {
  Status status;
  std::string message;
};

/// What a layer hands on: a value, or why it stopped.
template <class T>
class Step {
 public:
  Step(T value) : value_(std::move(value)) {}  // NOLINT: implicit on purpose
  Step(Stop stop) : stop_(std::move(stop)) {}  // NOLINT
  explicit operator bool() const { return value_.has_value(); }
  T& operator*() { return *value_; }
  T* operator->() { return &*value_; }
  Stop& stop() { return stop_; }

 private:
  std::optional<T> value_;
  Stop stop_{Status::Error, {}};
};

inline Stop error(std::string message) { return {Status::Error, std::move(message)}; }
inline Stop not_cpm(std::string message) { return {Status::NotCpm, std::move(message)}; }
inline Stop not_decodable(std::string message) { return {Status::NotDecodable, std::move(message)}; }
/// "<layer>: truncated at byte <s.offset> (needs <needed> bytes, <s.size()> left)"
Stop truncated(std::string_view layer, const Slice& s, std::size_t needed);
std::string hex16(std::uint16_t v);  ///< "0x8947"
std::string hex8(std::uint8_t v);    ///< "0x80"

// ---- link layers (link.cpp, ethernet.cpp, ieee80211.cpp) -------------------
// Each returns the GeoNetworking packet (what follows EtherType 0x8947), or
// NotCpm for another EtherType.

Step<Slice> parse_link(int linktype, Slice frame);
Step<Slice> parse_ethernet(Slice frame);
/// What follows an EtherType field: GN for 0x8947, up to two VLAN tags
/// (0x8100, 0x88a8, 0x9100) first; `at` is where the EtherType field was.
Step<Slice> after_ethertype(std::uint16_t ethertype, std::size_t at, Slice rest, int tags_seen = 0);
Step<Slice> parse_linux_sll(Slice frame);
Step<Slice> parse_linux_sll2(Slice frame);
/// `data_pad`: radiotap's flag that the 802.11 header is padded to 4 bytes.
Step<Slice> parse_ieee80211(Slice frame, bool data_pad = false);
Step<Slice> parse_radiotap(Slice frame);

void append_ethernet(Bytes& out, const std::array<std::uint8_t, 6>& destination,
                     const std::array<std::uint8_t, 6>& source, std::uint16_t ethertype);

// ---- GeoNetworking (geonetworking.cpp) --------------------------------------

struct GnParsed {
  GeoNetworking gn;
  bool secured = false;
  bool is_signed = false;
  std::uint8_t next_header = 0;  ///< common header NH: 0 any, 1 BTP-A, 2 BTP-B, 3 IPv6
  std::size_t common_header_offset = 0;
  Slice payload;  ///< PL bytes after the extended header
};

/// A GN packet from its basic header on. NotCpm for basic header NH "any";
/// NotDecodable for versions > 1, header type Any / undefined, encrypted data.
Step<GnParsed> parse_geonetworking(Slice packet);
/// Common header + extended header + payload (after the basic header, or the
/// unsecured data of a secured packet).
Step<GnParsed> parse_gn_common(Slice rest, GnParsed partial);

/// Basic + common + SHB extended header for a payload of `payload_length`
/// bytes (BTP header included), next header BTP-B.
void append_gn_shb(Bytes& out, const FrameSpec& spec, std::uint16_t payload_length);

// ---- security envelope (security.cpp) ---------------------------------------

struct Unsecured {
  Slice data;  ///< the unsecured inner data (GN common header on)
  bool is_signed = false;
};

/// An EtsiTs103097Data (Ieee1609Dot2Data, COER) from its first byte: the
/// unsecuredData, directly or inside signedData's tbsData.payload.data.
Step<Unsecured> parse_secured(Slice data);

// ---- BTP (btp.cpp) -----------------------------------------------------------

struct BtpParsed {
  Btp btp;
  Slice payload;
};

Step<BtpParsed> parse_btp(BtpType type, Slice packet);
void append_btp_b(Bytes& out, std::uint16_t port, std::uint16_t port_info);

}  // namespace cpm::capture::detail
