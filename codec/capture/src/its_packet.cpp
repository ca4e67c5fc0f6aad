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
