// Taking an ITS radio frame apart down to the BTP payload (for CPMs: the UPER
// message), layer by layer:
//   link:   Ethernet II (+ up to two 802.1Q/802.1ad tags), Linux cooked SLL and
//           SLL2, IEEE 802.11 data frames (LLC/SNAP), radiotap + 802.11;
//   GeoNetworking (ETSI EN 302 636-4-1 V1.4.1): basic, common, extended header;
//   security (ETSI TS 103 097 V1.3.1 / IEEE 1609.2 COER): the envelope of a
//           secured packet, down to the unsecured inner data (no signature check);
//   BTP (ETSI EN 302 636-5-1): BTP-A and BTP-B.
// LINKTYPE_USER0 (147) frames are taken as a bare ITS PDU: the whole frame is
// the payload, without GeoNetworking or BTP (Wireshark users map a user DLT to
// its "its" dissector the same way).
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>

#include "cpm/capture/types.hpp"

namespace cpm::capture {

/// GeoNetworking address (EN 302 636-4-1 V1.4.1 clause 6.3, 8 octets):
/// M (1 bit, manually configured) | ST (5 bits, ITS-S type) |
/// reserved (10 bits; the ITS-S country code in V1.2.1) | MID (48 bits).
struct GnAddress {
  bool manual = false;
  std::uint8_t station_type = 0;  ///< 0..31 (CDD StationType: 5 passenger car, 15 RSU, ...)
  std::uint16_t reserved = 0;     ///< 0..1023, zero in V1.4.1
  std::array<std::uint8_t, 6> mid{};

  /// Wireshark's notation of a GeoNetworking address, so that our output and
  /// Wireshark's "Source" column can be compared as text:
  ///   "<M>.<ST>.<reserved>.<MID>", e.g. "0.5.0.a1:b2:c3:d4:e5:f6".
  std::string to_string() const;
  /// The 8 octets as on the wire.
  std::array<std::uint8_t, 8> to_bytes() const;
  static GnAddress from_bytes(std::span<const std::uint8_t, 8> bytes);
  bool operator==(const GnAddress&) const = default;
};

/// GeoNetworking header type (common header HT).
enum class HeaderType : std::uint8_t {
  Any = 0,
  Beacon = 1,
  GeoUnicast = 2,
  GeoAnycast = 3,
  GeoBroadcast = 4,
  TopologicallyScopedBroadcast = 5,  ///< HST 0: single-hop (SHB), HST 1: multi-hop (TSB)
  LocationService = 6,
};

/// "SHB", "TSB", "GUC", "GAC", "GBC", "Beacon", "LS", "Any" (the subtype picks
/// SHB/TSB); "HT<n>" for undefined values.
std::string header_type_name(HeaderType type, std::uint8_t subtype);

/// Long position vector (clause 9.5.2), the source of every packet.
struct LongPositionVector {
  GnAddress address;
  std::uint32_t timestamp = 0;     ///< ms, TAI since 2004-01-01T00:00:00Z, mod 2^32
  std::int32_t latitude = 0;       ///< 1/10 micro degree
  std::int32_t longitude = 0;      ///< 1/10 micro degree
  bool position_accurate = false;  ///< PAI
  std::int16_t speed = 0;          ///< 0.01 m/s, 15-bit signed
  std::uint16_t heading = 0;       ///< 0.1 degree
};

struct GeoNetworking {
  std::uint8_t version = 0;              ///< basic header: 0 or 1
  std::uint8_t lifetime = 0;             ///< basic header LT, raw (see lifetime_ms())
  std::uint8_t remaining_hop_limit = 0;  ///< basic header RHL
  HeaderType header_type = HeaderType::Any;
  std::uint8_t header_subtype = 0;  ///< HST
  std::uint8_t traffic_class = 0;
  std::uint8_t flags = 0;                        ///< bit 7: mobile
  std::uint16_t payload_length = 0;              ///< common header PL
  std::uint8_t max_hop_limit = 0;                ///< common header MHL
  std::optional<std::uint16_t> sequence_number;  ///< GUC, GAC, GBC, TSB, LS
  LongPositionVector source;

  /// LT decoded: multiplier (6 bits) x base (2 bits: 50 ms, 1 s, 10 s, 100 s).
  std::uint32_t lifetime_ms() const;
  /// "SHB", "GBC", ...
  std::string header_name() const { return header_type_name(header_type, header_subtype); }
};

enum class BtpType : std::uint8_t { A = 1, B = 2 };

struct Btp {
  BtpType type = BtpType::B;
  std::uint16_t destination_port = 0;
  /// BTP-A: the source port; BTP-B: the destination port info.
  std::uint16_t source_port_or_info = 0;
};

struct ItsPacket {
  std::optional<GeoNetworking> gn;  ///< absent for bare ITS PDUs (LINKTYPE_USER0)
  std::optional<Btp> btp;           ///< absent for bare ITS PDUs
  /// The secured-packet envelope (basic header NH = 2) was present.
  bool secured = false;
  /// The envelope was signedData (signature not checked). A secured packet
  /// with unsecuredData content has secured = true, is_signed = false.
  bool is_signed = false;
  /// The BTP payload (or the bare PDU): a view into the frame passed in.
  std::span<const std::uint8_t> payload;
  std::size_t payload_offset = 0;  ///< of payload[0] in the frame
};

/// Which packets count as the ones wanted.
struct Filter {
  /// BTP destination port to accept; nullopt: any port.
  /// 2009 is the CPM port (ETSI TS 103 248).
  std::optional<std::uint16_t> btp_port = 2009;
};

struct ItsPacketResult {
  enum class Status {
    Packet,        ///< `packet` holds the payload
    NotCpm,        ///< well-formed, but nothing for us: other EtherType or BTP
                   ///< port, beacon, location service, IPv6, ... (skip silently)
    NotDecodable,  ///< cannot be looked into: encrypted, unknown link type or
                   ///< GN version, unsupported 802.11 forms, ...
    Error,         ///< truncated or inconsistent headers
  };
  Status status = Status::Error;
  /// Packet: the packet. NotCpm: whatever was parsed before the packet was
  /// found uninteresting (GN/BTP of a beacon or of another port), if anything.
  std::optional<ItsPacket> packet;
  /// NotCpm/NotDecodable: the reason; Error: the layer, byte offset in the
  /// frame and problem, e.g. "GeoNetworking common header: truncated at byte 36
  /// (needs 8 bytes, 5 left)". Empty for Packet.
  std::string message;
  explicit operator bool() const { return status == Status::Packet; }
};

const char* to_string(ItsPacketResult::Status status);  ///< "packet", "not-cpm", ...

/// Parses one captured frame of the given LINKTYPE_. `bytes` must outlive the
/// spans in the result. Never throws.
ItsPacketResult parse_its_packet(int linktype, std::span<const std::uint8_t> bytes, const Filter& filter = {});

}  // namespace cpm::capture

namespace cpm::capture {

/// The frame with its BTP payload (the ITS PDU) replaced by `payload`: every other byte is kept
/// (link layer, GeoNetworking headers, BTP ports, anything after the packet) and the common
/// header's payload length is set for the new size. A bare ITS PDU (LINKTYPE_USER0) becomes
/// `payload`. nullopt with `error` when the frame holds no unsecured BTP packet: a secured
/// packet's signature covers the payload it carries, so it is refused rather than re-signed.
std::optional<Bytes> replace_payload(int linktype, std::span<const std::uint8_t> frame,
                                     std::span<const std::uint8_t> payload, std::string& error);

}  // namespace cpm::capture
