// Hand-written frames shared by the tests. Every byte is commented with the
// field it encodes; offsets are from the start of the frame.
#pragma once
#include <unistd.h>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <initializer_list>
#include <string>

#include "cpm/capture/types.hpp"

namespace cpm::capture::test {

inline Bytes cat(std::initializer_list<Bytes> parts) {
  Bytes out;
  for (const Bytes& p : parts) out.insert(out.end(), p.begin(), p.end());
  return out;
}

/// Ethernet II header, 14 bytes: destination broadcast, source 02:11:22:33:44:55
/// (the GN MID below), EtherType 0x8947 GeoNetworking.
inline const Bytes kEthernet = {
    0xff, 0xff, 0xff, 0xff, 0xff, 0xff,  // [0..5]   destination: broadcast
    0x02, 0x11, 0x22, 0x33, 0x44, 0x55,  // [6..11]  source
    0x89, 0x47,                          // [12..13] EtherType GeoNetworking
};

/// GN basic header (EN 302 636-4-1 9.6), 4 bytes, unsecured.
inline const Bytes kBasicHeader = {
    0x11,  // version 1 (bits 7-4), NH 1 = common header (bits 3-0)
    0x00,  // reserved
    0xf1,  // LT: multiplier 60 (0b111100, bits 7-2), base 0b01 = 1 s -> 60 s
    0x01,  // RHL 1 (single hop)
};

/// GN common header (9.7) for SHB + BTP-B with a 9-byte GN payload.
inline const Bytes kCommonShb = {
    0x20,        // NH 2 = BTP-B (bits 7-4), reserved (bits 3-0)
    0x50,        // HT 5 = TSB (bits 7-4), HST 0 = single hop -> SHB
    0x00,        // TC 0
    0x00,        // flags 0 (bit 7 mobile: no)
    0x00, 0x09,  // PL 9 = BTP-B header 4 + payload 5
    0x01,        // MHL 1
    0x00,        // reserved
};

/// Source long position vector (9.5.2), 24 bytes.
inline const Bytes kSourcePv = {
    0x94, 0x00,                          // GN_ADDR: M 1 (bit 7), ST 5 (bits 6-2: 0b00101 -> 0x14), reserved 10 bits 0
    0x02, 0x11, 0x22, 0x33, 0x44, 0x55,  // GN_ADDR: MID 02:11:22:33:44:55
    0x12, 0x34, 0x56, 0x78,              // TST 0x12345678 ms
    0x1c, 0xaf, 0x0e, 0x87,              // LAT 481234567 (48.1234567 deg), 1/10 micro degree
    0xff, 0x54, 0x92, 0xf9,              // LONG -11234567 (two's complement)
    0xff, 0x9c,                          // PAI 1 (bit 15), speed 15 bits 0x7f9c = -100 -> -1.00 m/s
    0x07, 0x08,                          // heading 1800 -> 180.0 deg
};

/// SHB extended header (9.8.4) = source PV + 4 bytes media-dependent data.
inline const Bytes kShbExtended = cat({kSourcePv, {0x00, 0x00, 0x00, 0x00}});

/// BTP-B (EN 302 636-5-1 7.3): destination port 2009 (CPM), port info 0.
inline const Bytes kBtpB2009 = {0x07, 0xd9, 0x00, 0x00};

/// Five payload bytes (not a CPM; the library does not look at them).
inline const Bytes kPayload = {0xde, 0xad, 0xbe, 0xef, 0x01};

/// The GN packet from the basic header on: 4 + 8 + 28 + 4 + 5 = 49 bytes.
inline const Bytes kShbPacket = cat({kBasicHeader, kCommonShb, kShbExtended, kBtpB2009, kPayload});

/// The complete Ethernet frame, 63 bytes; payload at 14 + 4 + 8 + 28 + 4 = 58.
inline const Bytes kShbFrame = cat({kEthernet, kShbPacket});
inline constexpr std::size_t kShbFramePayloadOffset = 58;

/// The same SHB packet in a TS 103 097 V1.3.1 signed envelope, after kEthernet.
/// Layout (frame offsets):
///   14 basic header (NH 2)   18 Ieee1609Dot2Data     20 SignedData.hashId
///   21 SignedDataPayload     22 inner Ieee1609Dot2Data (unsecuredData, 45 bytes at 25)
///   70 HeaderInfo            82 signer                 91 signature      157 end
/// Inside the unsecured data: common header 25, SHB 33, BTP-B 61, payload 65..69.
inline const Bytes kSignedShbFrame = cat({
    kEthernet,
    {
        0x12,  // [14] basic header: version 1, NH 2 = secured packet
        0x00,  // [15] reserved
        0xf1,  // [16] LT 60 x 1 s
        0x01,  // [17] RHL 1
        // Ieee1609Dot2Data ::= SEQUENCE { protocolVersion, content } (no preamble)
        0x03,  // [18] protocolVersion Uint8 = 3
        0x81,  // [19] content CHOICE tag: context [1] signedData
        // SignedData ::= SEQUENCE { hashId, tbsData, signer, signature } (no preamble)
        0x00,  // [20] hashId ENUMERATED sha256 (0)
        // tbsData ToBeSignedData ::= SEQUENCE { payload, headerInfo } (no preamble)
        // payload SignedDataPayload: extensible, two OPTIONALs -> one preamble octet
        0x40,  // [21] b7 extensions absent, b6 data present, b5 extDataHash absent, b4-0 pad
        // data Ieee1609Dot2Data
        0x03,  // [22] protocolVersion 3
        0x80,  // [23] content CHOICE tag: context [0] unsecuredData
        0x2d,  // [24] Opaque length, short form: 45 = 8 + 28 + 4 + 5
    },
    kCommonShb,    // [25..32]
    kShbExtended,  // [33..60]
    kBtpB2009,     // [61..64]
    kPayload,      // [65..69]
    {
        // headerInfo HeaderInfo: extensible, 6 OPTIONALs -> 7 bits -> one preamble octet
        0x40,              // [70] b7 extensions absent, b6 generationTime present, b5-b1 others absent
        0x02, 0x02, 0x7f,  // [71..73] psid INTEGER (0..MAX): length 2, 0x027f = 639 (CPM)
        // [74..81] generationTime Time64: microseconds since 2004 (an arbitrary value)
        0x00, 0x02, 0x78, 0x6a, 0x1d, 0x4c, 0xa0, 0x00,
        // signer SignerIdentifier CHOICE tag [0] digest HashedId8
        0x80,                                            // [82]
        0x11, 0x22, 0x33, 0x44, 0x55, 0x66, 0x77, 0x88,  // [83..90]
        // signature Signature CHOICE tag [0] ecdsaNistP256Signature
        0x80,  // [91]
        // EcdsaP256Signature ::= SEQUENCE { rSig EccP256CurvePoint, sSig OCTET STRING (SIZE(32)) }
        0x80,  // [92] rSig CHOICE tag [0] x-only, 32 octets (fixed size: no length)
        0xa0, 0xa1, 0xa2, 0xa3, 0xa4, 0xa5, 0xa6, 0xa7, 0xa8, 0xa9, 0xaa, 0xab, 0xac, 0xad, 0xae, 0xaf, 0xb0, 0xb1,
        0xb2, 0xb3, 0xb4, 0xb5, 0xb6, 0xb7, 0xb8, 0xb9, 0xba, 0xbb, 0xbc, 0xbd, 0xbe, 0xbf,  // [93..124]
        0xc0, 0xc1, 0xc2, 0xc3, 0xc4, 0xc5, 0xc6, 0xc7, 0xc8, 0xc9, 0xca, 0xcb, 0xcc, 0xcd, 0xce, 0xcf, 0xd0, 0xd1,
        0xd2, 0xd3, 0xd4, 0xd5, 0xd6, 0xd7, 0xd8, 0xd9, 0xda, 0xdb, 0xdc, 0xdd, 0xde,
        0xdf,  // [125..156] sSig, 32 octets
    },
});
inline constexpr std::size_t kSignedShbPayloadOffset = 65;

/// Linux cooked header (LINKTYPE_LINUX_SLL), 16 bytes.
inline const Bytes kLinuxSll = {
    0x00, 0x04,                                      // packet type 4: sent by this host
    0x00, 0x01,                                      // ARPHRD_ETHER
    0x00, 0x06,                                      // link-layer address length 6
    0x02, 0x11, 0x22, 0x33, 0x44, 0x55, 0x00, 0x00,  // address, padded to 8
    0x89, 0x47,                                      // [14] protocol: EtherType GeoNetworking
};

/// Linux cooked v2 header (LINKTYPE_LINUX_SLL2), 20 bytes.
inline const Bytes kLinuxSll2 = {
    0x89, 0x47,                                      // [0] protocol: EtherType GeoNetworking
    0x00, 0x00,                                      // reserved
    0x00, 0x00, 0x00, 0x02,                          // interface index 2
    0x00, 0x01,                                      // ARPHRD_ETHER
    0x04,                                            // packet type 4: sent by this host
    0x06,                                            // address length
    0x02, 0x11, 0x22, 0x33, 0x44, 0x55, 0x00, 0x00,  // address
};

// 802.11 QoS data header as ITS-G5 (OCB) sends it, 26 bytes.
inline const Bytes kQosDataHeader = {
    0x88, 0x00,                          // frame control: version 0, type 2 data, subtype 8 QoS data; no flags
    0x00, 0x00,                          // duration
    0xff, 0xff, 0xff, 0xff, 0xff, 0xff,  // address 1: receiver, broadcast
    0x02, 0x11, 0x22, 0x33, 0x44, 0x55,  // address 2: transmitter
    0xff, 0xff, 0xff, 0xff, 0xff, 0xff,  // address 3: wildcard BSSID (OCB)
    0x10, 0x00,                          // sequence control: sequence 1, fragment 0 (little-endian)
    0x03, 0x00,                          // QoS control: TID 3, no A-MSDU
};
// LLC (DSAP 0xaa, SSAP 0xaa, UI 0x03) + SNAP (OUI 00-00-00, EtherType 0x8947).
inline const Bytes kLlcSnap = {0xaa, 0xaa, 0x03, 0x00, 0x00, 0x00, 0x89, 0x47};

// Radiotap with TSFT and Flags: 8 (header) + 8 (TSFT at offset 8) + 1 (flags) = 17.
inline Bytes radiotap_tsft_flags(std::uint8_t flags) {
  return {
      0x00,                                             // version 0
      0x00,                                             // pad
      0x11,  0x00,                                      // length 17 (little-endian)
      0x03,  0x00, 0x00, 0x00,                          // present: bit 0 TSFT, bit 1 Flags
      0x01,  0x02, 0x03, 0x04, 0x05, 0x06, 0x07, 0x08,  // TSFT (8-aligned at 8)
      flags,                                            // [16] flags
  };
}

/// A unique file path under the temporary directory, removed on destruction.
class TempFile {
 public:
  explicit TempFile(const std::string& suffix) {
    static int counter = 0;
    path_ = (std::filesystem::temp_directory_path() /
             ("cpm_capture_test_" + std::to_string(::getpid()) + "_" + std::to_string(++counter) + suffix))
                .string();
  }
  ~TempFile() {
    std::error_code ec;
    std::filesystem::remove(path_, ec);
  }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
  const std::string& path() const { return path_; }

  void write(const Bytes& bytes) const {
    std::FILE* f = std::fopen(path_.c_str(), "wb");
    if (!f) return;
    if (!bytes.empty()) std::fwrite(bytes.data(), 1, bytes.size(), f);
    std::fclose(f);
  }

 private:
  std::string path_;
};

}  // namespace cpm::capture::test
