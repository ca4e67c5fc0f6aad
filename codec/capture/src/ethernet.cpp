// Ethernet II and 802.1Q / 802.1ad VLAN tags.
#include "layers.hpp"

namespace cpm::capture::detail {

namespace {
bool is_vlan_tpid(std::uint16_t t) { return t == 0x8100 || t == 0x88a8 || t == 0x9100; }
}  // namespace

// Destination 6 | source 6 | EtherType 2.
Step<Slice> parse_ethernet(Slice frame) {
  constexpr std::size_t len = 14;
  if (frame.size() < len) return truncated("Ethernet header", frame, len);
  return after_ethertype(frame.be16(12), frame.offset + 12, frame.sub(len));
}

Step<Slice> after_ethertype(std::uint16_t ethertype, std::size_t at, Slice rest, int tags_seen) {
  if (ethertype == ethertype_geonetworking) return rest;
  if (is_vlan_tpid(ethertype)) {
    if (tags_seen == 2) return not_decodable("more than two VLAN tags (third at byte " + std::to_string(at) + ")");
    // Tag control information 2 (PCP 3, DEI 1, VID 12) | inner EtherType 2.
    if (rest.size() < 4) return truncated("802.1Q tag", rest, 4);
    return after_ethertype(rest.be16(2), rest.offset + 2, rest.sub(4), tags_seen + 1);
  }
  if (ethertype <= 1500)
    return not_cpm("802.3 length field " + std::to_string(ethertype) + " at byte " + std::to_string(at) +
                   " (no EtherType): not GeoNetworking");
  return not_cpm("EtherType " + hex16(ethertype) + " at byte " + std::to_string(at) + " is not GeoNetworking");
}

void append_ethernet(Bytes& out, const std::array<std::uint8_t, 6>& destination,
                     const std::array<std::uint8_t, 6>& source, std::uint16_t ethertype) {
  out.insert(out.end(), destination.begin(), destination.end());
  out.insert(out.end(), source.begin(), source.end());
  out.push_back(static_cast<std::uint8_t>(ethertype >> 8));
  out.push_back(static_cast<std::uint8_t>(ethertype));
}

}  // namespace cpm::capture::detail
