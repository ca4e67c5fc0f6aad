// Secured GeoNetworking packets (basic header NH 2): the TS 103 097 V1.3.1 /
// IEEE 1609.2 envelope, COER, read down to the unsecured inner data.
#include <gtest/gtest.h>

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

// Basic header with NH 2 = secured packet (otherwise kBasicHeader).
const Bytes kSecuredBasicHeader = {0x12, 0x00, 0xf1, 0x01};

// Common header + SHB + BTP-B + payload: the content of the unsecured data (45 bytes).
const Bytes kInner = cat({test::kCommonShb, test::kShbExtended, test::kBtpB2009, test::kPayload});

TEST(Security, SignedPacketReachesThePayload) {
  const ItsPacketResult r = parse_its_packet(linktype::ethernet, test::kSignedShbFrame);
  ASSERT_EQ(r.status, Status::Packet) << r.message;
  EXPECT_TRUE(r.packet->secured);
  EXPECT_TRUE(r.packet->is_signed);
  EXPECT_EQ(payload_of(r), test::kPayload);
  EXPECT_EQ(r.packet->payload_offset, test::kSignedShbPayloadOffset);
  const GeoNetworking& gn = *r.packet->gn;
  EXPECT_EQ(gn.version, 1);
  EXPECT_EQ(gn.lifetime_ms(), 60'000u);
  EXPECT_EQ(gn.header_name(), "SHB");
  EXPECT_EQ(gn.payload_length, 9);
  EXPECT_EQ(gn.source.address.to_string(), "1.5.0.02:11:22:33:44:55");
  EXPECT_EQ(gn.source.latitude, 481234567);
  EXPECT_EQ(r.packet->btp->destination_port, 2009);
}

TEST(Security, TheTrailerAfterThePayloadIsNotParsed) {
  // headerInfo, signer and signature follow the payload; cutting into the
  // signature (byte 100) does not stop us reaching the payload.
  const Bytes cut(test::kSignedShbFrame.begin(), test::kSignedShbFrame.begin() + 100);
  const ItsPacketResult r = parse_its_packet(linktype::ethernet, cut);
  ASSERT_EQ(r.status, Status::Packet) << r.message;
  EXPECT_EQ(payload_of(r), test::kPayload);
}

TEST(Security, UnsecuredDataEnvelope) {
  const Bytes frame = cat({
      test::kEthernet,
      kSecuredBasicHeader,  // [14]
      {0x03},               // [18] protocolVersion 3
      {0x80},               // [19] content: [0] unsecuredData
      {0x2d},               // [20] Opaque length 45
      kInner,               // [21] common header; SHB at 29, BTP at 57, payload at 61
  });
  const ItsPacketResult r = parse_its_packet(linktype::ethernet, frame);
  ASSERT_EQ(r.status, Status::Packet) << r.message;
  EXPECT_TRUE(r.packet->secured);
  EXPECT_FALSE(r.packet->is_signed);
  EXPECT_EQ(payload_of(r), test::kPayload);
  EXPECT_EQ(r.packet->payload_offset, 61u);
}

TEST(Security, LongFormLengthDeterminant) {
  const Bytes payload(100, 0x5a);
  Bytes common = test::kCommonShb;
  common[5] = 104;  // PL = BTP 4 + 100
  const Bytes frame = cat({
      test::kEthernet,
      kSecuredBasicHeader,  // [14]
      {0x03, 0x80},         // [18] protocolVersion 3, unsecuredData
      {0x81, 0x8c},         // [20] long form: 1 length octet follows; 0x8c = 140 = 8 + 28 + 4 + 100
      common,               // [22]
      test::kShbExtended,   // [30]
      test::kBtpB2009,      // [58]
      payload,              // [62]
  });
  const ItsPacketResult r = parse_its_packet(linktype::ethernet, frame);
  ASSERT_EQ(r.status, Status::Packet) << r.message;
  EXPECT_EQ(payload_of(r), payload);
  EXPECT_EQ(r.packet->payload_offset, 62u);
}

TEST(Security, NestedSignedData) {
  // signedData whose payload is again signedData (depth 2); trailers omitted
  // since they are not read.
  const Bytes frame = cat({
      test::kEthernet,
      kSecuredBasicHeader,
      {0x03, 0x81, 0x00, 0x40},  // [18] v3, signedData, sha256, payload preamble: data present
      {0x03, 0x81, 0x00, 0x40},  // [22] the same again
      {0x03, 0x80, 0x2d},        // [26] v3, unsecuredData, length 45
      kInner,                    // [29]; payload at 29 + 40 = 69
  });
  const ItsPacketResult r = parse_its_packet(linktype::ethernet, frame);
  ASSERT_EQ(r.status, Status::Packet) << r.message;
  EXPECT_TRUE(r.packet->is_signed);
  EXPECT_EQ(r.packet->payload_offset, 69u);
}

TEST(Security, EncryptedDataIsNotDecodable) {
  const Bytes frame = cat({
      test::kEthernet,
      kSecuredBasicHeader,
      {0x03},                    // [18] protocolVersion 3
      {0x82},                    // [19] content: [2] encryptedData
      {0x01, 0x02, 0x03, 0x04},  // (recipients, ciphertext: not looked at)
  });
  const ItsPacketResult r = parse_its_packet(linktype::ethernet, frame);
  EXPECT_EQ(r.status, Status::NotDecodable);
  EXPECT_EQ(r.message, "encrypted (encryptedData at byte 19)");
  EXPECT_FALSE(r.packet.has_value());
}

TEST(Security, ExternalDataHashIsNotDecodable) {
  const Bytes frame = cat({
      test::kEthernet,
      kSecuredBasicHeader,
      {0x03, 0x81},  // [18] protocolVersion 3, signedData
      {0x00},        // [20] hashId sha256
      {0x20},        // [21] SignedDataPayload preamble: data absent, extDataHash present
      {0x80},        // [22] HashedData CHOICE [0] sha256HashedData
      Bytes(32, 0x77),
  });
  const ItsPacketResult r = parse_its_packet(linktype::ethernet, frame);
  EXPECT_EQ(r.status, Status::NotDecodable);
  EXPECT_EQ(r.message, "signed data without embedded payload (external data hash or omitted payload) at byte 21");
}

TEST(Security, UnsecuredDataPastTheFrameIsAnError) {
  // Cut at byte 50: the Opaque at 24 announces 45 bytes, 25 remain after it.
  const Bytes cut(test::kSignedShbFrame.begin(), test::kSignedShbFrame.begin() + 50);
  const ItsPacketResult r = parse_its_packet(linktype::ethernet, cut);
  EXPECT_EQ(r.status, Status::Error);
  EXPECT_EQ(r.message,
            "security envelope: unsecuredData: length 45 at byte 24 runs past the end of the frame "
            "(25 bytes left)");
}

TEST(Security, PayloadLengthIsBoundedByTheUnsecuredData) {
  Bytes frame = test::kSignedShbFrame;
  frame[29] = 0x00;  // inner common header PL (bytes 29..30): 0x0032 = 50
  frame[30] = 0x32;
  const ItsPacketResult r = parse_its_packet(linktype::ethernet, frame);
  EXPECT_EQ(r.status, Status::Error);
  // The frame goes on (headerInfo, signer, signature), but the unsecured data ends at 70.
  EXPECT_EQ(r.message,
            "GeoNetworking common header: payload length 50 at byte 29 runs past the end of the "
            "unsecured data (payload at byte 61, 9 bytes left)");
}

TEST(Security, OldSecurityHeaderVersionIsNotDecodable) {
  const Bytes frame = cat({test::kEthernet, kSecuredBasicHeader, {0x02, 0x81, 0x00}});
  const ItsPacketResult r = parse_its_packet(linktype::ethernet, frame);
  EXPECT_EQ(r.status, Status::NotDecodable);
  EXPECT_EQ(r.message,
            "security envelope: protocolVersion 2 at byte 18 (TS 103 097 V1.2.1 security header) "
            "not supported");
}

TEST(Security, MalformedEnvelopes) {
  Bytes padding = test::kSignedShbFrame;
  padding[21] = 0x41;  // preamble padding bit b0 set
  EXPECT_EQ(parse_its_packet(linktype::ethernet, padding).message,
            "security envelope: SignedDataPayload preamble 0x41 at byte 21 has nonzero padding bits");

  const Bytes bad_length = cat({test::kEthernet, kSecuredBasicHeader, {0x03, 0x80, 0x80}, kInner});
  EXPECT_EQ(parse_its_packet(linktype::ethernet, bad_length).message,
            "security envelope: unsecuredData: length determinant 0x80 at byte 20 is not a valid "
            "long form");

  const Bytes cut = cat({test::kEthernet, kSecuredBasicHeader, {0x03}});
  EXPECT_EQ(parse_its_packet(linktype::ethernet, cut).message,
            "security envelope: Ieee1609Dot2Data: truncated at byte 18 (needs 2 bytes, 1 left)");

  const Bytes universal_tag = cat({test::kEthernet, kSecuredBasicHeader, {0x03, 0x05}});
  EXPECT_EQ(parse_its_packet(linktype::ethernet, universal_tag).status, Status::Error);

  // [5]: an extension alternative this library does not know.
  const Bytes unknown = cat({test::kEthernet, kSecuredBasicHeader, {0x03, 0x85, 0x00}});
  EXPECT_EQ(parse_its_packet(linktype::ethernet, unknown).status, Status::NotDecodable);

  // [3] signedCertificateRequest: no application payload.
  const Bytes request = cat({test::kEthernet, kSecuredBasicHeader, {0x03, 0x83, 0x00}});
  EXPECT_EQ(parse_its_packet(linktype::ethernet, request).status, Status::NotCpm);
}

}  // namespace
}  // namespace cpm::capture
