// GeoNetworking headers, ETSI EN 302 636-4-1 V1.4.1 clause 9.
#include <cstdio>

#include "layers.hpp"

namespace cpm::capture {

std::array<std::uint8_t, 8> GnAddress::to_bytes() const {
  std::array<std::uint8_t, 8> b{};
  b[0] = static_cast<std::uint8_t>((manual ? 0x80 : 0) | (station_type & 0x1f) << 2 | (reserved >> 8 & 0x03));
  b[1] = static_cast<std::uint8_t>(reserved);
  for (std::size_t i = 0; i < 6; ++i) b[2 + i] = mid[i];
  return b;
}

GnAddress GnAddress::from_bytes(std::span<const std::uint8_t, 8> b) {
  GnAddress a;
  a.manual = b[0] & 0x80;
  a.station_type = (b[0] >> 2) & 0x1f;
  a.reserved = static_cast<std::uint16_t>((b[0] & 0x03) << 8 | b[1]);
  for (std::size_t i = 0; i < 6; ++i) a.mid[i] = b[2 + i];
  return a;
}

std::string GnAddress::to_string() const {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%d.%u.%u.%02x:%02x:%02x:%02x:%02x:%02x", manual ? 1 : 0, unsigned{station_type},
                unsigned{reserved}, mid[0], mid[1], mid[2], mid[3], mid[4], mid[5]);
  return buf;
}

std::string header_type_name(HeaderType type, std::uint8_t subtype) {
  switch (type) {
    case HeaderType::Any: return "Any";
    case HeaderType::Beacon: return "Beacon";
    case HeaderType::GeoUnicast: return "GUC";
    case HeaderType::GeoAnycast: return "GAC";
    case HeaderType::GeoBroadcast: return "GBC";
    case HeaderType::TopologicallyScopedBroadcast: return subtype == 0 ? "SHB" : "TSB";
    case HeaderType::LocationService: return "LS";
  }
  return "HT" + std::to_string(static_cast<unsigned>(type));
}

std::uint32_t GeoNetworking::lifetime_ms() const { return decode_lifetime(lifetime); }

}  // namespace cpm::capture

namespace cpm::capture::detail {

namespace {

constexpr std::size_t basic_header_length = 4;
constexpr std::size_t common_header_length = 8;
constexpr std::size_t long_pv_length = 24;

// Long position vector (9.5.2): GN_ADDR 8 | TST 4 | LAT 4 | LONG 4 |
// PAI 1 bit + speed 15 bits (signed) | heading 2.
LongPositionVector read_long_pv(const Slice& s) {
  LongPositionVector pv;
  pv.address = GnAddress::from_bytes(s.bytes.first<8>());
  pv.timestamp = s.be32(8);
  pv.latitude = static_cast<std::int32_t>(s.be32(12));
  pv.longitude = static_cast<std::int32_t>(s.be32(16));
  const std::uint16_t pai_speed = s.be16(20);
  pv.position_accurate = pai_speed & 0x8000;
  const int speed = pai_speed & 0x7fff;
  pv.speed = static_cast<std::int16_t>(speed >= 0x4000 ? speed - 0x8000 : speed);
  pv.heading = s.be16(22);
  return pv;
}

void put16(Bytes& out, std::uint16_t v) {
  out.push_back(static_cast<std::uint8_t>(v >> 8));
  out.push_back(static_cast<std::uint8_t>(v));
}
void put32(Bytes& out, std::uint32_t v) {
  put16(out, static_cast<std::uint16_t>(v >> 16));
  put16(out, static_cast<std::uint16_t>(v));
}

struct ExtendedLayout {
  std::size_t length = 0;  // bytes after the common header
  bool sequence = false;   // SN 2 + reserved 2 before the source position vector
};

}  // namespace

// Basic header (9.6): version 4 bits | NH 4 bits (0 any, 1 common header,
// 2 secured packet) | reserved 8 | LT 8 | RHL 8.
Step<GnParsed> parse_geonetworking(Slice packet) {
  if (packet.size() < basic_header_length) return truncated("GeoNetworking basic header", packet, basic_header_length);
  GnParsed p;
  p.gn.version = packet.u8(0) >> 4;
  const unsigned nh = packet.u8(0) & 0x0f;
  p.gn.lifetime = packet.u8(2);
  p.gn.remaining_hop_limit = packet.u8(3);
  // (the messages are made only when needed: the packets of a capture go by without them)
  auto at = [&] { return " at byte " + std::to_string(packet.offset); };
  if (p.gn.version > 1)
    return not_decodable("GeoNetworking basic header: version " + std::to_string(p.gn.version) + at() +
                         " not supported (0 and 1 are)");
  Slice rest = packet.sub(basic_header_length);
  switch (nh) {
    case 0: return not_decodable("GeoNetworking basic header: next header Any" + at());
    case 1: return parse_gn_common(rest, std::move(p));
    case 2: {
      Step<Unsecured> u = parse_secured(rest);
      if (!u) return std::move(u.stop());
      p.secured = true;
      p.is_signed = u->is_signed;
      return parse_gn_common(u->data, std::move(p));
    }
    default: break;
  }
  return error("GeoNetworking basic header: undefined next header " + std::to_string(nh) + at());
}

// Common header (9.7): NH 4 bits (0 any, 1 BTP-A, 2 BTP-B, 3 IPv6) | reserved
// 4 | HT 4 | HST 4 | TC 8 | flags 8 | PL 16 | MHL 8 | reserved 8; then the
// extended header of the type (9.8) and PL bytes of payload.
Step<GnParsed> parse_gn_common(Slice c, GnParsed p) {
  if (c.size() < common_header_length) return truncated("GeoNetworking common header", c, common_header_length);
  p.next_header = c.u8(0) >> 4;
  p.common_header_offset = c.offset;
  const unsigned ht = c.u8(1) >> 4, hst = c.u8(1) & 0x0f;
  p.gn.header_type = static_cast<HeaderType>(ht);
  p.gn.header_subtype = static_cast<std::uint8_t>(hst);
  p.gn.traffic_class = c.u8(2);
  p.gn.flags = c.u8(3);
  p.gn.payload_length = c.be16(4);
  p.gn.max_hop_limit = c.u8(6);

  auto ht_at = [&] { return " at byte " + std::to_string(c.offset + 1); };
  ExtendedLayout x;
  unsigned max_hst = 0;
  switch (p.gn.header_type) {
    case HeaderType::Any:
      return not_decodable("GeoNetworking common header: header type Any" + ht_at() +
                           " has no defined extended header");
    case HeaderType::Beacon: x = {long_pv_length, false}; break;                  // 9.8.6
    case HeaderType::GeoUnicast: x = {2 + 2 + long_pv_length + 20, true}; break;  // 9.8.2
    case HeaderType::GeoAnycast:    // 9.8.5: SN, reserved, SO PV, lat 4, long 4,
    case HeaderType::GeoBroadcast:  // distance a 2, distance b 2, angle 2, reserved 2
      x = {2 + 2 + long_pv_length + 4 + 4 + 2 + 2 + 2 + 2, true};
      max_hst = 2;  // 0 circle, 1 rectangle, 2 ellipse
      break;
    case HeaderType::TopologicallyScopedBroadcast:
      max_hst = 1;
      if (hst == 0)
        x = {long_pv_length + 4, false};  // SHB 9.8.4: SO PV, media-dependent 4
      else
        x = {2 + 2 + long_pv_length, true};  // TSB 9.8.3
      break;
    case HeaderType::LocationService:
      max_hst = 1;
      if (hst == 0)
        x = {2 + 2 + long_pv_length + 8, true};  // request 9.8.7: + request GN_ADDR
      else
        x = {2 + 2 + long_pv_length + 20, true};  // reply 9.8.8: + DE short PV
      break;
    default: return not_decodable("GeoNetworking common header: undefined header type " + std::to_string(ht) + ht_at());
  }
  if (hst > max_hst)
    return error("GeoNetworking common header: header subtype " + std::to_string(hst) + " undefined for header type " +
                 std::to_string(ht) + ht_at());

  Slice ext = c.sub(common_header_length);
  if (ext.size() < x.length)
    return truncated("GeoNetworking " + p.gn.header_name() + " extended header", ext, x.length);
  std::size_t pv_at = 0;
  if (x.sequence) {
    p.gn.sequence_number = ext.be16(0);
    pv_at = 4;
  }
  p.gn.source = read_long_pv(ext.sub(pv_at, long_pv_length));

  Slice after = ext.sub(x.length);
  if (p.gn.payload_length > after.size())
    return error("GeoNetworking common header: payload length " + std::to_string(p.gn.payload_length) + " at byte " +
                 std::to_string(c.offset + 4) + " runs past the end of the " +
                 (p.secured ? "unsecured data" : "frame") + " (payload at byte " + std::to_string(after.offset) + ", " +
                 std::to_string(after.size()) + " bytes left)");
  p.payload = after.sub(0, p.gn.payload_length);
  return p;
}

void append_gn_shb(Bytes& out, const FrameSpec& spec, std::uint16_t payload_length) {
  // Basic header: version 1, NH 1 (common header) | reserved | LT | RHL 1.
  out.push_back(0x11);
  out.push_back(0x00);
  out.push_back(encode_lifetime(spec.lifetime_ms));
  out.push_back(0x01);
  // Common header: NH 2 (BTP-B), reserved | HT 5, HST 0 (SHB) | TC | flags 0 |
  // PL | MHL 1 | reserved.
  out.push_back(0x20);
  out.push_back(0x50);
  out.push_back(spec.traffic_class);
  out.push_back(0x00);
  put16(out, payload_length);
  out.push_back(0x01);
  out.push_back(0x00);
  // SHB: source long position vector + 4 media-dependent bytes (zero).
  const auto addr = spec.source.to_bytes();
  out.insert(out.end(), addr.begin(), addr.end());
  put32(out, spec.gn_timestamp);
  put32(out, static_cast<std::uint32_t>(spec.latitude));
  put32(out, static_cast<std::uint32_t>(spec.longitude));
  put16(out, static_cast<std::uint16_t>((spec.position_accurate ? 0x8000 : 0) |
                                        (static_cast<std::uint16_t>(spec.speed) & 0x7fff)));
  put16(out, spec.heading);
  put32(out, 0);
}

}  // namespace cpm::capture::detail
