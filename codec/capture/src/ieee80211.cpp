// IEEE 802.11 data frames (LLC/SNAP) and the radiotap header in front of them.
#include "layers.hpp"

namespace cpm::capture::detail {

// MAC header (IEEE 802.11-2020 9.3.2.1): frame control 2 | duration 2 |
// address 1 6 | address 2 6 | address 3 6 | sequence control 2 [| address 4 6
// when ToDS and FromDS] [| QoS control 2 for QoS subtypes [| HT control 4 when
// the +HTC/Order flag is set]]. ITS-G5 (OCB) sends QoS data frames.
// Frame control, first octet: protocol version b0-1, type b2-3, subtype b4-7;
// second octet: ToDS 0x01, FromDS 0x02, ..., Protected 0x40, +HTC/Order 0x80.
Step<Slice> parse_ieee80211(Slice frame, bool data_pad) {
  if (frame.size() < 2) return truncated("802.11 header", frame, 2);
  const std::uint8_t fc0 = frame.u8(0), fc1 = frame.u8(1);
  const unsigned version = fc0 & 0x03, type = (fc0 >> 2) & 0x03, subtype = fc0 >> 4;
  if (version != 0)
    return not_decodable("802.11 protocol version " + std::to_string(version) + " at byte " +
                         std::to_string(frame.offset) + " not supported");
  if (type != 2) return not_cpm(type == 0 ? "802.11 management frame" : "802.11 control frame");
  if (subtype & 0x4) return not_cpm("802.11 data frame without payload (null subtype)");
  if (fc1 & 0x40) return not_decodable("802.11 protected frame (encrypted at the link layer)");

  const bool qos = subtype & 0x8;
  std::size_t len = 24;
  if ((fc1 & 0x03) == 0x03) len += 6;  // 4-address frame
  const std::size_t qos_at = len;
  if (qos) {
    len += 2;
    if (fc1 & 0x80) len += 4;  // HT/VHT/HE control
  }
  if (frame.size() < len) return truncated("802.11 header", frame, len);
  if (qos && (frame.u8(qos_at) & 0x80))  // QoS control b7: A-MSDU present
    return not_decodable("802.11 A-MSDU (at byte " + std::to_string(frame.offset + qos_at) + ") not supported");
  if (data_pad) len = (len + 3) & ~std::size_t{3};

  // LLC (DSAP 0xaa, SSAP 0xaa, control 0x03 UI) + SNAP (OUI 3, EtherType 2).
  Slice llc = frame.sub(len);
  if (llc.size() < 8) return truncated("LLC/SNAP header", llc, 8);
  if (llc.u8(0) != 0xaa || llc.u8(1) != 0xaa || llc.u8(2) != 0x03)
    return not_cpm("802.11 payload at byte " + std::to_string(llc.offset) + " is not LLC/SNAP");
  const bool rfc1042 = llc.u8(3) == 0 && llc.u8(4) == 0 && llc.u8(5) == 0;
  const bool bridge_tunnel = llc.u8(3) == 0 && llc.u8(4) == 0 && llc.u8(5) == 0xf8;
  if (!rfc1042 && !bridge_tunnel)
    return not_cpm("SNAP OUI at byte " + std::to_string(llc.offset + 3) + " is not an EtherType OUI");
  return after_ethertype(llc.be16(6), llc.offset + 6, llc.sub(8));
}

// Radiotap (radiotap.org): version 1 (0) | pad 1 | length 2 (LE, whole radiotap
// header) | present 4 (LE; bit 31: another present word follows) | fields, each
// aligned to its natural size from the start of the header. Only the first
// two default fields matter here: TSFT (bit 0, 8 bytes) and Flags (bit 1,
// 1 byte; 0x10 FCS at end, 0x20 data pad, 0x40 bad FCS).
Step<Slice> parse_radiotap(Slice frame) {
  if (frame.size() < 8) return truncated("radiotap header", frame, 8);
  if (frame.u8(0) != 0)
    return not_decodable("radiotap version " + std::to_string(frame.u8(0)) + " at byte " +
                         std::to_string(frame.offset) + " not supported");
  const std::size_t len = frame.le16(2);
  if (len < 8)
    return error("radiotap header: length " + std::to_string(len) + " at byte " + std::to_string(frame.offset + 2) +
                 " is shorter than the header itself (8)");
  if (len > frame.size()) return truncated("radiotap header", frame, len);

  const std::uint32_t present = frame.le32(4);
  std::size_t at = 8;  // after all present words
  for (std::uint32_t word = present; word & 0x80000000u; at += 4) {
    if (at + 4 > len)
      return error("radiotap header: present words at byte " + std::to_string(frame.offset + 4) +
                   " run past its length " + std::to_string(len));
    word = frame.le32(at);
  }
  std::uint8_t flags = 0;
  if (present & 0x1) at = ((at + 7) & ~std::size_t{7}) + 8;  // TSFT
  if (present & 0x2) {
    if (at + 1 > len)
      return error("radiotap header: flags field at byte " + std::to_string(frame.offset + at) + " past its length " +
                   std::to_string(len));
    flags = frame.u8(at);
  }
  if (flags & 0x40) return not_decodable("802.11 frame failed its FCS check (radiotap flags)");
  Slice mac = frame.sub(len);
  if (flags & 0x10) {
    if (mac.size() < 4) return truncated("802.11 frame with FCS", mac, 4);
    mac = mac.sub(0, mac.size() - 4);
  }
  return parse_ieee80211(mac, flags & 0x20);
}

}  // namespace cpm::capture::detail
