// parse_its_packet() layer by layer: link layers, GeoNetworking header types,
// BTP, the skip/error decisions; its_frame() against the hand-written frame.
#include <gtest/gtest.h>

#include "cpm/capture/its_frame.hpp"
#include "cpm/capture/its_packet.hpp"
#include "vectors.hpp"

namespace cpm::capture {
namespace {

using test::cat;
using Status = ItsPacketResult::Status;

Bytes payload_of(const ItsPacketResult& r) {
  if (!r.packet) return {};
  return Bytes(r.packet->payload.begin(), r.packet->payload.end());
}

// Everything kSourcePv, kBasicHeader, kCommonShb and kBtpB2009 say.
void expect_reference_shb(const ItsPacketResult& r, std::size_t payload_offset) {
  ASSERT_EQ(r.status, Status::Packet) << r.message;
  EXPECT_TRUE(r.message.empty());
  ASSERT_TRUE(r.packet && r.packet->gn && r.packet->btp);
  const GeoNetworking& gn = *r.packet->gn;
  EXPECT_EQ(gn.version, 1);
  EXPECT_EQ(gn.lifetime, 0xf1);
  EXPECT_EQ(gn.lifetime_ms(), 60'000u);
  EXPECT_EQ(gn.remaining_hop_limit, 1);
  EXPECT_EQ(gn.header_type, HeaderType::TopologicallyScopedBroadcast);
  EXPECT_EQ(gn.header_subtype, 0);
  EXPECT_EQ(gn.header_name(), "SHB");
  EXPECT_EQ(gn.traffic_class, 0);
  EXPECT_EQ(gn.flags, 0);
  EXPECT_EQ(gn.payload_length, 9);
  EXPECT_EQ(gn.max_hop_limit, 1);
  EXPECT_FALSE(gn.sequence_number.has_value());
  EXPECT_TRUE(gn.source.address.manual);
  EXPECT_EQ(gn.source.address.station_type, 5);
  EXPECT_EQ(gn.source.address.reserved, 0);
  EXPECT_EQ(gn.source.address.mid, (std::array<std::uint8_t, 6>{0x02, 0x11, 0x22, 0x33, 0x44, 0x55}));
  EXPECT_EQ(gn.source.address.to_string(), "1.5.0.02:11:22:33:44:55");
  EXPECT_EQ(gn.source.timestamp, 0x12345678u);
  EXPECT_EQ(gn.source.latitude, 481234567);
  EXPECT_EQ(gn.source.longitude, -11234567);
  EXPECT_TRUE(gn.source.position_accurate);
  EXPECT_EQ(gn.source.speed, -100);
  EXPECT_EQ(gn.source.heading, 1800);
  EXPECT_EQ(r.packet->btp->type, BtpType::B);
  EXPECT_EQ(r.packet->btp->destination_port, 2009);
  EXPECT_EQ(r.packet->btp->source_port_or_info, 0);
  EXPECT_EQ(payload_of(r), test::kPayload);
  EXPECT_EQ(r.packet->payload_offset, payload_offset);
}

// ---- Ethernet ---------------------------------------------------------------

TEST(Ethernet, ParsesTheReferenceShbFrame) {
  const ItsPacketResult r = parse_its_packet(linktype::ethernet, test::kShbFrame);
  expect_reference_shb(r, test::kShbFramePayloadOffset);
  EXPECT_FALSE(r.packet->secured);
  EXPECT_FALSE(r.packet->is_signed);
  // The payload span points into the frame.
  EXPECT_EQ(r.packet->payload.data(), test::kShbFrame.data() + test::kShbFramePayloadOffset);
}

TEST(Ethernet, ItsFrameBuildsTheReferenceBytes) {
  FrameSpec spec;
  spec.source = {true, 5, 0, {0x02, 0x11, 0x22, 0x33, 0x44, 0x55}};
  spec.gn_timestamp = 0x12345678;
  spec.latitude = 481234567;
  spec.longitude = -11234567;
  spec.position_accurate = true;
  spec.speed = -100;
  spec.heading = 1800;
  spec.lifetime_ms = 60'000;  // the reference frame's LT 0xf1 and traffic class 0, not a CPM's defaults
  spec.traffic_class = 0;
  spec.payload = test::kPayload;
  EXPECT_EQ(its_frame(spec), test::kShbFrame);
}

TEST(Ethernet, ItsFrameRefusesAPayloadLongerThanThePayloadLengthField) {
  const Bytes big(max_its_payload + 1, 0x55);
  FrameSpec spec;
  spec.payload = big;
  EXPECT_TRUE(its_frame(spec).empty());
  const Bytes fits(max_its_payload, 0x55);
  spec.payload = fits;
  const Bytes frame = its_frame(spec);
  ASSERT_EQ(frame.size(), 14 + 4 + 8 + 28 + 4 + max_its_payload);
  EXPECT_EQ(frame[22], 0xff);  // PL = 65535
  EXPECT_EQ(frame[23], 0xff);
}

TEST(Ethernet, TrailingPaddingAfterTheGnPayloadIsIgnored) {
  // Ethernet pads short frames; here 3 zero bytes after the 5-byte payload.
  const Bytes frame = cat({test::kShbFrame, {0x00, 0x00, 0x00}});
  expect_reference_shb(parse_its_packet(linktype::ethernet, frame), test::kShbFramePayloadOffset);
}

TEST(Ethernet, OneVlanTag) {
  const Bytes frame = cat({
      {0xff, 0xff, 0xff, 0xff, 0xff, 0xff},  // destination
      {0x02, 0x11, 0x22, 0x33, 0x44, 0x55},  // source
      {0x81, 0x00},                          // [12] TPID 802.1Q
      {0x60, 0x05},                          // [14] TCI: PCP 3, DEI 0, VID 5
      {0x89, 0x47},                          // [16] EtherType GeoNetworking
      test::kShbPacket,                      // [18]
  });
  expect_reference_shb(parse_its_packet(linktype::ethernet, frame), test::kShbFramePayloadOffset + 4);
}

TEST(Ethernet, TwoVlanTags) {
  const Bytes frame = cat({
      {0xff, 0xff, 0xff, 0xff, 0xff, 0xff},  // destination
      {0x02, 0x11, 0x22, 0x33, 0x44, 0x55},  // source
      {0x88, 0xa8, 0x00, 0x64},              // [12] 802.1ad service tag, VID 100
      {0x81, 0x00, 0x00, 0x05},              // [16] 802.1Q customer tag, VID 5
      {0x89, 0x47},                          // [20] EtherType GeoNetworking
      test::kShbPacket,                      // [22]
  });
  expect_reference_shb(parse_its_packet(linktype::ethernet, frame), test::kShbFramePayloadOffset + 8);
}

TEST(Ethernet, ThreeVlanTagsAreNotDecodable) {
  const Bytes frame = cat({
      {0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0x02, 0x11, 0x22, 0x33, 0x44, 0x55},
      {0x88, 0xa8, 0x00, 0x64},  // [12] tag 1
      {0x81, 0x00, 0x00, 0x05},  // [16] tag 2
      {0x81, 0x00, 0x00, 0x06},  // [20] tag 3
      {0x89, 0x47},
      test::kShbPacket,
  });
  const ItsPacketResult r = parse_its_packet(linktype::ethernet, frame);
  EXPECT_EQ(r.status, Status::NotDecodable);
  EXPECT_EQ(r.message, "more than two VLAN tags (third at byte 20)");
}

TEST(Ethernet, OtherEtherTypeIsNotCpm) {
  Bytes frame = test::kShbFrame;
  frame[12] = 0x08;  // EtherType 0x0800 IPv4
  frame[13] = 0x00;
  const ItsPacketResult r = parse_its_packet(linktype::ethernet, frame);
  EXPECT_EQ(r.status, Status::NotCpm);
  EXPECT_EQ(r.message, "EtherType 0x0800 at byte 12 is not GeoNetworking");
  EXPECT_FALSE(r.packet.has_value());
}

TEST(Ethernet, TruncatedHeaderIsAnError) {
  const Bytes frame(test::kShbFrame.begin(), test::kShbFrame.begin() + 10);
  const ItsPacketResult r = parse_its_packet(linktype::ethernet, frame);
  EXPECT_EQ(r.status, Status::Error);
  EXPECT_EQ(r.message, "Ethernet header: truncated at byte 0 (needs 14 bytes, 10 left)");
}

// ---- GeoNetworking basic and common header ------------------------------------

TEST(GeoNetworking, TruncatedBasicHeader) {
  const Bytes frame = cat({test::kEthernet, {0x11, 0x00}});
  const ItsPacketResult r = parse_its_packet(linktype::ethernet, frame);
  EXPECT_EQ(r.status, Status::Error);
  EXPECT_EQ(r.message, "GeoNetworking basic header: truncated at byte 14 (needs 4 bytes, 2 left)");
}

TEST(GeoNetworking, TruncatedCommonHeader) {
  // Basic header, then only the first 5 of the common header's 8 bytes.
  const Bytes frame = cat({test::kEthernet, test::kBasicHeader, {0x20, 0x50, 0x00, 0x00, 0x00}});
  const ItsPacketResult r = parse_its_packet(linktype::ethernet, frame);
  EXPECT_EQ(r.status, Status::Error);
  EXPECT_EQ(r.message, "GeoNetworking common header: truncated at byte 18 (needs 8 bytes, 5 left)");
}

TEST(GeoNetworking, TruncatedExtendedHeader) {
  const Bytes frame = cat({test::kEthernet, test::kBasicHeader, test::kCommonShb,
                           Bytes(test::kSourcePv.begin(), test::kSourcePv.begin() + 10)});
  const ItsPacketResult r = parse_its_packet(linktype::ethernet, frame);
  EXPECT_EQ(r.status, Status::Error);
  EXPECT_EQ(r.message, "GeoNetworking SHB extended header: truncated at byte 26 (needs 28 bytes, 10 left)");
}

TEST(GeoNetworking, PayloadLengthPastTheFrameIsAnError) {
  Bytes frame = test::kShbFrame;
  frame[22] = 0x01;  // PL = 0x0100 = 256, but only 9 bytes follow the SHB header
  frame[23] = 0x00;
  const ItsPacketResult r = parse_its_packet(linktype::ethernet, frame);
  EXPECT_EQ(r.status, Status::Error);
  EXPECT_EQ(r.message,
            "GeoNetworking common header: payload length 256 at byte 22 runs past the end of the "
            "frame (payload at byte 54, 9 bytes left)");
}

TEST(GeoNetworking, PayloadLengthShorterThanBtpIsAnError) {
  Bytes frame = test::kShbFrame;
  frame[23] = 0x03;  // PL 3: the GN payload cannot hold the 4-byte BTP-B header
  const ItsPacketResult r = parse_its_packet(linktype::ethernet, frame);
  EXPECT_EQ(r.status, Status::Error);
  EXPECT_EQ(r.message, "BTP-B header: truncated at byte 54 (needs 4 bytes, 3 left)");
}

TEST(GeoNetworking, PayloadLengthCutsThePayload) {
  Bytes frame = test::kShbFrame;
  frame[23] = 0x06;  // PL 6 = BTP 4 + 2 payload bytes; the other 3 count as padding
  const ItsPacketResult r = parse_its_packet(linktype::ethernet, frame);
  ASSERT_EQ(r.status, Status::Packet) << r.message;
  EXPECT_EQ(payload_of(r), (Bytes{0xde, 0xad}));
}

TEST(GeoNetworking, Version0IsAccepted) {
  Bytes frame = test::kShbFrame;
  frame[14] = 0x01;  // version 0 (EN 302 636-4-1 V1.2.1), NH 1
  const ItsPacketResult r = parse_its_packet(linktype::ethernet, frame);
  ASSERT_EQ(r.status, Status::Packet) << r.message;
  EXPECT_EQ(r.packet->gn->version, 0);
}

TEST(GeoNetworking, Version2IsNotDecodable) {
  Bytes frame = test::kShbFrame;
  frame[14] = 0x21;  // version 2, NH 1
  const ItsPacketResult r = parse_its_packet(linktype::ethernet, frame);
  EXPECT_EQ(r.status, Status::NotDecodable);
  EXPECT_EQ(r.message, "GeoNetworking basic header: version 2 at byte 14 not supported (0 and 1 are)");
}

TEST(GeoNetworking, BasicNextHeaderAnyIsNotDecodable) {
  Bytes frame = test::kShbFrame;
  frame[14] = 0x10;  // version 1, NH 0 = any
  EXPECT_EQ(parse_its_packet(linktype::ethernet, frame).status, Status::NotDecodable);
}

TEST(GeoNetworking, UndefinedBasicNextHeaderIsAnError) {
  Bytes frame = test::kShbFrame;
  frame[14] = 0x15;  // version 1, NH 5 (undefined)
  const ItsPacketResult r = parse_its_packet(linktype::ethernet, frame);
  EXPECT_EQ(r.status, Status::Error);
  EXPECT_EQ(r.message, "GeoNetworking basic header: undefined next header 5 at byte 14");
}

TEST(GeoNetworking, CommonNextHeaderIpv6IsNotCpm) {
  Bytes frame = test::kShbFrame;
  frame[18] = 0x30;  // common header NH 3 = IPv6
  const ItsPacketResult r = parse_its_packet(linktype::ethernet, frame);
  EXPECT_EQ(r.status, Status::NotCpm);
  EXPECT_EQ(r.message, "IPv6 over GeoNetworking");
  ASSERT_TRUE(r.packet && r.packet->gn);  // the GN headers were read
  EXPECT_EQ(r.packet->gn->header_name(), "SHB");
}

TEST(GeoNetworking, HeaderTypeAnyIsNotDecodable) {
  Bytes frame = test::kShbFrame;
  frame[19] = 0x00;  // HT 0 any
  const ItsPacketResult r = parse_its_packet(linktype::ethernet, frame);
  EXPECT_EQ(r.status, Status::NotDecodable);
  EXPECT_EQ(r.message, "GeoNetworking common header: header type Any at byte 19 has no defined extended header");
}

TEST(GeoNetworking, UndefinedHeaderTypeIsNotDecodable) {
  Bytes frame = test::kShbFrame;
  frame[19] = 0x90;  // HT 9
  const ItsPacketResult r = parse_its_packet(linktype::ethernet, frame);
  EXPECT_EQ(r.status, Status::NotDecodable);
  EXPECT_EQ(r.message, "GeoNetworking common header: undefined header type 9 at byte 19");
}

TEST(GeoNetworking, UndefinedSubtypeIsAnError) {
  Bytes frame = test::kShbFrame;
  frame[19] = 0x52;  // HT 5, HST 2: TSB has only 0 (single hop) and 1 (multi hop)
  const ItsPacketResult r = parse_its_packet(linktype::ethernet, frame);
  EXPECT_EQ(r.status, Status::Error);
  EXPECT_EQ(r.message, "GeoNetworking common header: header subtype 2 undefined for header type 5 at byte 19");
}

// ---- extended header types ------------------------------------------------------

// Ethernet + basic header + `common` + `extended` + BTP-B 2009 + 5-byte payload.
Bytes gn_frame(const Bytes& common, const Bytes& extended) {
  return cat({test::kEthernet, test::kBasicHeader, common, extended, test::kBtpB2009, test::kPayload});
}

void expect_payload_and_source(const ItsPacketResult& r, std::size_t extended_length) {
  ASSERT_EQ(r.status, Status::Packet) << r.message;
  EXPECT_EQ(payload_of(r), test::kPayload);
  EXPECT_EQ(r.packet->payload_offset, 14 + 4 + 8 + extended_length + 4);
  EXPECT_EQ(r.packet->gn->source.address.to_string(), "1.5.0.02:11:22:33:44:55");
  EXPECT_EQ(r.packet->gn->source.timestamp, 0x12345678u);
  EXPECT_EQ(r.packet->gn->source.heading, 1800);
}

TEST(GeoNetworkingHeaderTypes, MultiHopTsb) {
  const Bytes common = {0x20, 0x51, 0x00, 0x00, 0x00, 0x09, 0x0a, 0x00};  // BTP-B, HT 5 HST 1
  const Bytes extended = cat({
      {0x01, 0x02},  // SN 258
      {0x00, 0x00},  // reserved
      test::kSourcePv,
  });  // 28 bytes
  const Bytes frame = gn_frame(common, extended);
  const ItsPacketResult r = parse_its_packet(linktype::ethernet, frame);
  expect_payload_and_source(r, 28);
  EXPECT_EQ(r.packet->gn->header_name(), "TSB");
  EXPECT_EQ(r.packet->gn->sequence_number, 258);
  EXPECT_EQ(r.packet->gn->max_hop_limit, 10);
}

TEST(GeoNetworkingHeaderTypes, GeoUnicast) {
  const Bytes common = {0x20, 0x20, 0x00, 0x00, 0x00, 0x09, 0x0a, 0x00};  // BTP-B, HT 2
  const Bytes extended = cat({
      {0x00, 0x2a},  // SN 42
      {0x00, 0x00},  // reserved
      test::kSourcePv,
      // destination short position vector (9.5.3), 20 bytes:
      {0x3c, 0x00},                          // GN_ADDR: M 0, ST 15 (RSU), reserved 0
      {0xaa, 0xbb, 0xcc, 0xdd, 0xee, 0xff},  // MID
      {0x00, 0x00, 0x00, 0x01},              // TST
      {0x1c, 0xaf, 0x0e, 0x00},              // LAT
      {0x00, 0x10, 0x00, 0x00},              // LONG
  });                                        // 48 bytes
  const Bytes frame = gn_frame(common, extended);
  const ItsPacketResult r = parse_its_packet(linktype::ethernet, frame);
  expect_payload_and_source(r, 48);
  EXPECT_EQ(r.packet->gn->header_name(), "GUC");
  EXPECT_EQ(r.packet->gn->sequence_number, 42);
}

// GeoBroadcast / GeoAnycast extended header (9.8.5), 44 bytes.
Bytes area_extended() {
  return cat({
      {0x00, 0x07},  // SN 7
      {0x00, 0x00},  // reserved
      test::kSourcePv,
      {0x1c, 0xaf, 0x00, 0x00},  // GeoAreaPos latitude
      {0x00, 0x10, 0x00, 0x00},  // GeoAreaPos longitude
      {0x01, 0xf4},              // distance a 500 m
      {0x00, 0xc8},              // distance b 200 m
      {0x00, 0x2d},              // angle 45 deg
      {0x00, 0x00},              // reserved
  });
}

TEST(GeoNetworkingHeaderTypes, GeoBroadcastCircle) {
  const Bytes common = {0x20, 0x40, 0x00, 0x00, 0x00, 0x09, 0x0a, 0x00};  // HT 4 HST 0
  const Bytes frame = gn_frame(common, area_extended());
  const ItsPacketResult r = parse_its_packet(linktype::ethernet, frame);
  expect_payload_and_source(r, 44);
  EXPECT_EQ(r.packet->gn->header_name(), "GBC");
  EXPECT_EQ(r.packet->gn->header_subtype, 0);
  EXPECT_EQ(r.packet->gn->sequence_number, 7);
}

TEST(GeoNetworkingHeaderTypes, GeoAnycastEllipse) {
  const Bytes common = {0x20, 0x32, 0x00, 0x00, 0x00, 0x09, 0x0a, 0x00};  // HT 3 HST 2
  const Bytes frame = gn_frame(common, area_extended());
  const ItsPacketResult r = parse_its_packet(linktype::ethernet, frame);
  expect_payload_and_source(r, 44);
  EXPECT_EQ(r.packet->gn->header_name(), "GAC");
  EXPECT_EQ(r.packet->gn->header_subtype, 2);
}

TEST(GeoNetworkingHeaderTypes, BeaconIsNotCpm) {
  const Bytes frame = cat({
      test::kEthernet,
      test::kBasicHeader,
      {0x00, 0x10, 0x00, 0x00, 0x00, 0x00, 0x01, 0x00},  // NH any, HT 1, PL 0
      test::kSourcePv,                                   // beacon: the source PV only (24)
  });
  const ItsPacketResult r = parse_its_packet(linktype::ethernet, frame);
  EXPECT_EQ(r.status, Status::NotCpm);
  EXPECT_EQ(r.message, "GeoNetworking beacon (no payload)");
  ASSERT_TRUE(r.packet && r.packet->gn);
  EXPECT_EQ(r.packet->gn->header_name(), "Beacon");
  EXPECT_EQ(r.packet->gn->source.address.to_string(), "1.5.0.02:11:22:33:44:55");
}

TEST(GeoNetworkingHeaderTypes, LocationServiceRequestIsNotCpm) {
  const Bytes frame = cat({
      test::kEthernet,
      test::kBasicHeader,
      {0x00, 0x60, 0x00, 0x00, 0x00, 0x00, 0x0a, 0x00},  // NH any, HT 6 HST 0, PL 0
      {0x00, 0x03, 0x00, 0x00},                          // SN 3, reserved
      test::kSourcePv,
      {0x3c, 0x00, 0xaa, 0xbb, 0xcc, 0xdd, 0xee, 0xff},  // request GN_ADDR
  });                                                    // 36-byte extended header
  const ItsPacketResult r = parse_its_packet(linktype::ethernet, frame);
  EXPECT_EQ(r.status, Status::NotCpm);
  EXPECT_EQ(r.message, "GeoNetworking location service request (no payload)");
  EXPECT_EQ(r.packet->gn->header_name(), "LS");
  // One byte less is a truncated LS request.
  const Bytes cut(frame.begin(), frame.end() - 1);
  EXPECT_EQ(parse_its_packet(linktype::ethernet, cut).message,
            "GeoNetworking LS extended header: truncated at byte 26 (needs 36 bytes, 35 left)");
}

TEST(GeoNetworkingHeaderTypes, LocationServiceReplyNeeds48Bytes) {
  const Bytes frame = cat({
      test::kEthernet,
      test::kBasicHeader,
      {0x00, 0x61, 0x00, 0x00, 0x00, 0x00, 0x0a, 0x00},  // HT 6 HST 1, PL 0
      {0x00, 0x03, 0x00, 0x00},                          // SN, reserved
      test::kSourcePv,
      Bytes(20, 0x00),  // destination short position vector
  });
  EXPECT_EQ(parse_its_packet(linktype::ethernet, frame).message, "GeoNetworking location service reply (no payload)");
  const Bytes cut(frame.begin(), frame.end() - 1);
  EXPECT_EQ(parse_its_packet(linktype::ethernet, cut).status, Status::Error);
}

// ---- BTP ------------------------------------------------------------------------

TEST(Btp, BtpAPorts) {
  Bytes frame = test::kShbFrame;
  frame[18] = 0x10;  // common header NH 1 = BTP-A
  frame[56] = 0x04;  // BTP-A source port 0x04d2 = 1234 (bytes 56..57)
  frame[57] = 0xd2;
  const ItsPacketResult r = parse_its_packet(linktype::ethernet, frame);
  ASSERT_EQ(r.status, Status::Packet) << r.message;
  EXPECT_EQ(r.packet->btp->type, BtpType::A);
  EXPECT_EQ(r.packet->btp->destination_port, 2009);
  EXPECT_EQ(r.packet->btp->source_port_or_info, 1234);
}

TEST(Btp, OtherPortIsNotCpmButParsed) {
  Bytes frame = test::kShbFrame;
  frame[54] = 0x07;  // BTP-B destination port 0x07d1 = 2001 (CAM)
  frame[55] = 0xd1;
  const ItsPacketResult r = parse_its_packet(linktype::ethernet, frame);
  EXPECT_EQ(r.status, Status::NotCpm);
  EXPECT_EQ(r.message, "BTP-B destination port 2001, not 2009");
  ASSERT_TRUE(r.packet && r.packet->btp);
  EXPECT_EQ(r.packet->btp->destination_port, 2001);
  EXPECT_EQ(payload_of(r), test::kPayload);

  EXPECT_EQ(parse_its_packet(linktype::ethernet, frame, Filter{std::nullopt}).status, Status::Packet);
  EXPECT_EQ(parse_its_packet(linktype::ethernet, frame, Filter{2001}).status, Status::Packet);
  EXPECT_EQ(parse_its_packet(linktype::ethernet, test::kShbFrame, Filter{2001}).status, Status::NotCpm);
}

// ---- other link layers ---------------------------------------------------------

TEST(LinkLayers, LinuxCooked) {
  const Bytes frame = cat({test::kLinuxSll, test::kShbPacket});  // packet at 16
  expect_reference_shb(parse_its_packet(linktype::linux_sll, frame), 16 + 44);
  const Bytes cut(frame.begin(), frame.begin() + 15);
  EXPECT_EQ(parse_its_packet(linktype::linux_sll, cut).message,
            "Linux cooked header: truncated at byte 0 (needs 16 bytes, 15 left)");
}

TEST(LinkLayers, LinuxCookedV2) {
  const Bytes frame = cat({test::kLinuxSll2, test::kShbPacket});  // packet at 20
  expect_reference_shb(parse_its_packet(linktype::linux_sll2, frame), 20 + 44);
}

TEST(LinkLayers, Ieee80211QosData) {
  const Bytes frame = cat({test::kQosDataHeader, test::kLlcSnap, test::kShbPacket});
  expect_reference_shb(parse_its_packet(linktype::ieee802_11, frame), 26 + 8 + 44);
}

TEST(LinkLayers, Ieee80211FourAddressDataWithoutQos) {
  const Bytes frame = cat({
      {0x08, 0x03},                          // type 2 data, subtype 0 (plain data); flags ToDS | FromDS
      {0x00, 0x00},                          // duration
      {0xff, 0xff, 0xff, 0xff, 0xff, 0xff},  // address 1
      {0x02, 0x11, 0x22, 0x33, 0x44, 0x55},  // address 2
      {0xff, 0xff, 0xff, 0xff, 0xff, 0xff},  // address 3
      {0x20, 0x00},                          // sequence control
      {0x02, 0x11, 0x22, 0x33, 0x44, 0x55},  // address 4 (both DS flags)
      test::kLlcSnap,                        // [30]
      test::kShbPacket,                      // [38]
  });
  expect_reference_shb(parse_its_packet(linktype::ieee802_11, frame), 30 + 8 + 44);
}

TEST(LinkLayers, Ieee80211QosDataWithHtControl) {
  Bytes header = test::kQosDataHeader;
  header[1] = 0x80;  // flags: +HTC/Order -> 4-byte HT control after QoS control
  const Bytes frame = cat({header, {0x00, 0x00, 0x00, 0x00}, test::kLlcSnap, test::kShbPacket});
  expect_reference_shb(parse_its_packet(linktype::ieee802_11, frame), 30 + 8 + 44);
}

TEST(LinkLayers, Ieee80211FramesThatCarryNoCpm) {
  Bytes header = test::kQosDataHeader;
  header[0] = 0x80;  // type 0 management, subtype 8 (beacon)
  EXPECT_EQ(parse_its_packet(linktype::ieee802_11, cat({header, test::kLlcSnap, test::kShbPacket})).message,
            "802.11 management frame");
  header[0] = 0xc8;  // type 2 data, subtype 12: QoS null (no payload)
  EXPECT_EQ(parse_its_packet(linktype::ieee802_11, cat({header, test::kLlcSnap})).status, Status::NotCpm);
  header[0] = 0x88;
  Bytes llc = test::kLlcSnap;
  llc[0] = llc[1] = 0x42;  // LLC DSAP/SSAP 0x42 (spanning tree), not SNAP
  EXPECT_EQ(parse_its_packet(linktype::ieee802_11, cat({header, llc, test::kShbPacket})).message,
            "802.11 payload at byte 26 is not LLC/SNAP");
}

TEST(LinkLayers, Ieee80211ProtectedAndAmsduAreNotDecodable) {
  Bytes header = test::kQosDataHeader;
  header[1] = 0x40;  // Protected frame
  EXPECT_EQ(parse_its_packet(linktype::ieee802_11, cat({header, test::kLlcSnap, test::kShbPacket})).status,
            Status::NotDecodable);
  header = test::kQosDataHeader;
  header[24] = 0x83;  // QoS control b7: A-MSDU present
  const ItsPacketResult r = parse_its_packet(linktype::ieee802_11, cat({header, test::kLlcSnap, test::kShbPacket}));
  EXPECT_EQ(r.status, Status::NotDecodable);
  EXPECT_EQ(r.message, "802.11 A-MSDU (at byte 24) not supported");
}

TEST(LinkLayers, RadiotapWithoutFcs) {
  const Bytes frame = cat({test::radiotap_tsft_flags(0x00), test::kQosDataHeader, test::kLlcSnap, test::kShbPacket});
  expect_reference_shb(parse_its_packet(linktype::ieee802_11_radiotap, frame), 17 + 26 + 8 + 44);
}

TEST(LinkLayers, RadiotapFcsFlagDropsTheLastFourBytes) {
  // GN PL 13 claims the 4 FCS bytes as payload. With the FCS flag (0x10) they
  // are not part of the 802.11 frame, so PL runs past its end; without the
  // flag they are payload.
  Bytes packet = test::kShbPacket;
  packet[4 + 5] = 13;  // common header PL low byte (PL at packet bytes 8..9)
  const Bytes fcs = {0x9a, 0xbc, 0xde, 0xf0};
  const Bytes with_fcs = cat({test::radiotap_tsft_flags(0x10), test::kQosDataHeader, test::kLlcSnap, packet, fcs});
  const ItsPacketResult r = parse_its_packet(linktype::ieee802_11_radiotap, with_fcs);
  EXPECT_EQ(r.status, Status::Error);
  EXPECT_EQ(r.message,
            "GeoNetworking common header: payload length 13 at byte 59 runs past the end of the "
            "frame (payload at byte 91, 9 bytes left)");

  const Bytes no_fcs = cat({test::radiotap_tsft_flags(0x00), test::kQosDataHeader, test::kLlcSnap, packet, fcs});
  const ItsPacketResult r2 = parse_its_packet(linktype::ieee802_11_radiotap, no_fcs);
  ASSERT_EQ(r2.status, Status::Packet) << r2.message;
  EXPECT_EQ(payload_of(r2), cat({test::kPayload, fcs}));

  // The untouched packet plus FCS: the FCS is dropped and the payload is right.
  const Bytes good =
      cat({test::radiotap_tsft_flags(0x10), test::kQosDataHeader, test::kLlcSnap, test::kShbPacket, fcs});
  expect_reference_shb(parse_its_packet(linktype::ieee802_11_radiotap, good), 17 + 26 + 8 + 44);
}

TEST(LinkLayers, RadiotapExtendedPresentWordsAndDataPad) {
  const Bytes radiotap = {
      0x00, 0x00,              // version, pad
      0x0d, 0x00,              // length 13
      0x02, 0x00, 0x00, 0x80,  // present word 1: bit 1 Flags, bit 31 another word follows
      0x00, 0x00, 0x00, 0x00,  // present word 2: nothing
      0x20,                    // [12] flags: data pad (802.11 header padded to 4 bytes)
  };
  // The 26-byte QoS header is followed by 2 pad bytes (to 28).
  const Bytes frame = cat({radiotap, test::kQosDataHeader, {0x00, 0x00}, test::kLlcSnap, test::kShbPacket});
  expect_reference_shb(parse_its_packet(linktype::ieee802_11_radiotap, frame), 13 + 28 + 8 + 44);
}

TEST(LinkLayers, RadiotapErrors) {
  const Bytes bad_fcs = cat({test::radiotap_tsft_flags(0x40), test::kQosDataHeader, test::kLlcSnap, test::kShbPacket});
  EXPECT_EQ(parse_its_packet(linktype::ieee802_11_radiotap, bad_fcs).status, Status::NotDecodable);
  Bytes too_long = test::radiotap_tsft_flags(0x00);
  too_long[2] = 0x40;  // length 64 > the 17 bytes there are
  const ItsPacketResult r = parse_its_packet(linktype::ieee802_11_radiotap, too_long);
  EXPECT_EQ(r.status, Status::Error);
  EXPECT_EQ(r.message, "radiotap header: truncated at byte 0 (needs 64 bytes, 17 left)");
}

TEST(LinkLayers, User0IsABareItsPdu) {
  const ItsPacketResult r = parse_its_packet(linktype::user0, test::kPayload);
  ASSERT_EQ(r.status, Status::Packet);
  EXPECT_FALSE(r.packet->gn.has_value());
  EXPECT_FALSE(r.packet->btp.has_value());
  EXPECT_EQ(payload_of(r), test::kPayload);
  EXPECT_EQ(r.packet->payload_offset, 0u);
}

TEST(LinkLayers, UnknownLinkTypeIsNotDecodable) {
  const ItsPacketResult r = parse_its_packet(228, test::kShbPacket);  // LINKTYPE_IPV4
  EXPECT_EQ(r.status, Status::NotDecodable);
  EXPECT_EQ(r.message, "link type 228 not supported");
}

// ---- encodings -------------------------------------------------------------------

TEST(Encodings, GnAddressBytesAndText) {
  const std::array<std::uint8_t, 8> wire = {0xbc, 0x2a, 0xa1, 0xb2, 0xc3, 0xd4, 0xe5, 0xf6};
  // 0xbc = 1 01111 00: M 1, ST 15; reserved = 0b00 << 8 | 0x2a = 42.
  const GnAddress a = GnAddress::from_bytes(wire);
  EXPECT_TRUE(a.manual);
  EXPECT_EQ(a.station_type, 15);
  EXPECT_EQ(a.reserved, 42);
  EXPECT_EQ(a.to_string(), "1.15.42.a1:b2:c3:d4:e5:f6");
  EXPECT_EQ(a.to_bytes(), wire);
}

TEST(Encodings, Lifetime) {
  EXPECT_EQ(encode_lifetime(60'000), 0xf1);  // 60 x 1 s
  EXPECT_EQ(encode_lifetime(0), 0x00);
  EXPECT_EQ(encode_lifetime(50), 0x04);         // 1 x 50 ms
  EXPECT_EQ(encode_lifetime(3'150), 0xfc);      // 63 x 50 ms
  EXPECT_EQ(encode_lifetime(3'151), 0x11);      // rounds up to 4 x 1 s
  EXPECT_EQ(encode_lifetime(600'000), 0xf2);    // 60 x 10 s
  EXPECT_EQ(encode_lifetime(6'300'000), 0xff);  // 63 x 100 s, the maximum
  EXPECT_EQ(encode_lifetime(10'000'000), 0xff);
  EXPECT_EQ(decode_lifetime(0x1a), 60'000u);  // 6 x 10 s
  EXPECT_EQ(decode_lifetime(0xf1), 60'000u);
  EXPECT_EQ(decode_lifetime(0xff), 6'300'000u);
}

TEST(Encodings, ItsTimestamp) {
  EXPECT_EQ(its_timestamp_ms({1072915200, 0}), 0u);  // 2004-01-01T00:00:00Z
  EXPECT_EQ(its_timestamp_ms({1072915200, 999'999'999}), 999u);
  // 2006-01-01T00:00:00Z: 63158400 s later plus the leap second of 2005-12-31:
  // 63158401000 mod 2^32 = 3028858856.
  EXPECT_EQ(its_timestamp_ms({1136073600, 0}), 3028858856u);
  EXPECT_EQ(its_timestamp_ms({1136073599, 0}), 3028856856u);  // one second before: no leap yet
  // 2024-05-17T12:30:45.123Z (Unix 1715949045): 5 leap seconds;
  // (1715949045 - 1072915200 + 5) * 1000 + 123 mod 2^32 = 3083723019.
  EXPECT_EQ(its_timestamp_ms({1715949045, 123'456'789}), 3083723019u);
}

}  // namespace
}  // namespace cpm::capture
