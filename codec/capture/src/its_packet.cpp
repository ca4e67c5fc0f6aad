// parse_its_packet: the layers in order, and the decision what to skip.
#include "layers.hpp"

namespace cpm::capture {

const char* to_string(ItsPacketResult::Status status) {
  switch (status) {
    case ItsPacketResult::Status::Packet: return "packet";
    case ItsPacketResult::Status::NotCpm: return "not-cpm";
    case ItsPacketResult::Status::NotDecodable: return "not-decodable";
    case ItsPacketResult::Status::Error: return "error";
  }
  return "unknown";
}

namespace {

ItsPacketResult stopped(detail::Stop stop, std::optional<ItsPacket> packet = std::nullopt) {
  ItsPacketResult r;
  r.status = stop.status;
  r.message = std::move(stop.message);
  r.packet = std::move(packet);
  return r;
}

}  // namespace

ItsPacketResult parse_its_packet(int linktype, std::span<const std::uint8_t> bytes, const Filter& filter) {
  using namespace detail;
  ItsPacketResult result;
  if (linktype == linktype::user0) {  // a bare ITS PDU
    result.status = Status::Packet;
    result.packet.emplace();
    result.packet->payload = bytes;
    return result;
  }
  Step<Slice> gn_packet = parse_link(linktype, Slice{bytes, 0});
  if (!gn_packet) return stopped(std::move(gn_packet.stop()));
  Step<GnParsed> gn = parse_geonetworking(*gn_packet);
  if (!gn) return stopped(std::move(gn.stop()));

  ItsPacket packet;
  packet.gn = gn->gn;
  packet.secured = gn->secured;
  packet.is_signed = gn->is_signed;
  packet.payload = gn->payload.bytes;
  packet.payload_offset = gn->payload.offset;

  switch (gn->gn.header_type) {
    case HeaderType::Beacon: return stopped(not_cpm("GeoNetworking beacon (no payload)"), packet);
    case HeaderType::LocationService:
      return stopped(not_cpm(std::string("GeoNetworking location service ") +
                             (gn->gn.header_subtype == 0 ? "request" : "reply") + " (no payload)"),
                     packet);
    default: break;
  }
  BtpType type;
  switch (gn->next_header) {
    case 1: type = BtpType::A; break;
    case 2: type = BtpType::B; break;
    case 0: return stopped(not_cpm("GeoNetworking next header Any (not BTP)"), packet);
    case 3: return stopped(not_cpm("IPv6 over GeoNetworking"), packet);
    default:
      return stopped(error("GeoNetworking common header: undefined next header " + std::to_string(gn->next_header) +
                           " at byte " + std::to_string(gn->common_header_offset)),
                     packet);
  }
  Step<BtpParsed> btp = parse_btp(type, gn->payload);
  if (!btp) return stopped(std::move(btp.stop()), packet);
  packet.btp = btp->btp;
  packet.payload = btp->payload.bytes;
  packet.payload_offset = btp->payload.offset;
  if (filter.btp_port && btp->btp.destination_port != *filter.btp_port)
    return stopped(not_cpm(std::string(type == BtpType::A ? "BTP-A" : "BTP-B") + " destination port " +
                           std::to_string(btp->btp.destination_port) + ", not " + std::to_string(*filter.btp_port)),
                   packet);
  result.status = Status::Packet;
  result.packet = packet;
  return result;
}

}  // namespace cpm::capture

namespace cpm::capture {

std::optional<Bytes> replace_payload(int linktype, std::span<const std::uint8_t> frame,
                                     std::span<const std::uint8_t> payload, std::string& error) {
  using namespace detail;
  if (linktype == linktype::user0) return Bytes(payload.begin(), payload.end());
  auto p = parse_its_packet(linktype, frame, Filter{.btp_port = std::nullopt});
  if (p.status != ItsPacketResult::Status::Packet || !p.packet->btp) {
    error = p.message.empty() ? "no BTP packet in the frame" : p.message;
    return std::nullopt;
  }
  if (p.packet->secured) {
    error = "a secured packet: its signature covers the CPM, which cannot be replaced without re-signing";
    return std::nullopt;
  }
  Step<Slice> gn_packet = parse_link(linktype, Slice{frame, 0});
  Step<GnParsed> gn = gn_packet ? parse_geonetworking(*gn_packet) : Step<GnParsed>(gn_packet.stop());
  if (!gn) {
    error = gn.stop().message;
    return std::nullopt;
  }
  const std::size_t old_len = p.packet->payload.size(), at = p.packet->payload_offset;
  const std::size_t pl_at = gn->common_header_offset + 4;  // common header PL (9.7)
  const std::size_t new_pl = gn->gn.payload_length - old_len + payload.size();
  if (new_pl > 0xffff) {
    error = "the new payload is too long for one GeoNetworking packet";
    return std::nullopt;
  }
  Bytes out(frame.begin(), frame.begin() + static_cast<std::ptrdiff_t>(at));
  out.insert(out.end(), payload.begin(), payload.end());
  out.insert(out.end(), frame.begin() + static_cast<std::ptrdiff_t>(at + old_len), frame.end());
  out[pl_at] = static_cast<std::uint8_t>(new_pl >> 8);
  out[pl_at + 1] = static_cast<std::uint8_t>(new_pl);
  return out;
}

}  // namespace cpm::capture
