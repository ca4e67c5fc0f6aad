// Link-layer dispatch by LINKTYPE_, and the Linux cooked headers.
#include <cstdio>

#include "layers.hpp"

namespace cpm::capture::detail {

Stop truncated(std::string_view layer, const Slice& s, std::size_t needed) {
  return error(std::string(layer) + ": truncated at byte " + std::to_string(s.offset) + " (needs " +
               std::to_string(needed) + " bytes, " + std::to_string(s.size()) + " left)");
}

std::string hex16(std::uint16_t v) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "0x%04x", v);
  return buf;
}

std::string hex8(std::uint8_t v) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "0x%02x", v);
  return buf;
}

Step<Slice> parse_link(int linktype, Slice frame) {
  switch (linktype) {
    case linktype::ethernet: return parse_ethernet(frame);
    case linktype::linux_sll: return parse_linux_sll(frame);
    case linktype::linux_sll2: return parse_linux_sll2(frame);
    case linktype::ieee802_11: return parse_ieee80211(frame);
    case linktype::ieee802_11_radiotap: return parse_radiotap(frame);
    default: break;
  }
  return not_decodable("link type " + std::to_string(linktype) + " not supported");
}

// LINKTYPE_LINUX_SLL (16 bytes): packet type 2 | ARPHRD type 2 | address
// length 2 | address 8 | protocol 2 (the EtherType for Ethernet-like devices).
Step<Slice> parse_linux_sll(Slice frame) {
  constexpr std::size_t len = 16;
  if (frame.size() < len) return truncated("Linux cooked header", frame, len);
  return after_ethertype(frame.be16(14), frame.offset + 14, frame.sub(len));
}

// LINKTYPE_LINUX_SLL2 (20 bytes): protocol 2 | reserved 2 | interface index 4 |
// ARPHRD type 2 | packet type 1 | address length 1 | address 8.
Step<Slice> parse_linux_sll2(Slice frame) {
  constexpr std::size_t len = 20;
  if (frame.size() < len) return truncated("Linux cooked v2 header", frame, len);
  return after_ethertype(frame.be16(0), frame.offset, frame.sub(len));
}

}  // namespace cpm::capture::detail
