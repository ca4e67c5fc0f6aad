// Basic Transport Protocol, ETSI EN 302 636-5-1 clause 7: a 4-byte header.
#include "layers.hpp"

namespace cpm::capture::detail {

// BTP-A: destination port 2 | source port 2.
// BTP-B: destination port 2 | destination port info 2.
Step<BtpParsed> parse_btp(BtpType type, Slice packet) {
  if (packet.size() < 4) return truncated(type == BtpType::A ? "BTP-A header" : "BTP-B header", packet, 4);
  BtpParsed p;
  p.btp.type = type;
  p.btp.destination_port = packet.be16(0);
  p.btp.source_port_or_info = packet.be16(2);
  p.payload = packet.sub(4);
  return p;
}

void append_btp_b(Bytes& out, std::uint16_t port, std::uint16_t port_info) {
  for (std::uint16_t v : {port, port_info}) {
    out.push_back(static_cast<std::uint8_t>(v >> 8));
    out.push_back(static_cast<std::uint8_t>(v));
  }
}

}  // namespace cpm::capture::detail
