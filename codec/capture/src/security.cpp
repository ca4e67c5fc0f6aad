// The secured-packet envelope: ETSI TS 103 097 V1.3.1 EtsiTs103097Data, which
// is IEEE 1609.2 Ieee1609Dot2Data, COER-encoded (ITU-T X.696 canonical OER).
// Only read as far as the unsecured inner data; signatures are not checked.
//
//   Ieee1609Dot2Data ::= SEQUENCE { protocolVersion Uint8(3), content Ieee1609Dot2Content }
//     no extension marker, no OPTIONAL: no preamble; Uint8 is one octet.
//   Ieee1609Dot2Content ::= CHOICE { unsecuredData Opaque, signedData SignedData,
//       encryptedData EncryptedData, signedCertificateRequest Opaque, ...,
//       signedX509CertificateRequest Opaque }
//     OER CHOICE: the tag, here context-specific [n] in one octet 0x80 | n.
//   Opaque ::= OCTET STRING: length determinant (short form 0..127 in one
//     octet; long form 0x80 | k, then k octets of length) + the octets.
//   SignedData ::= SEQUENCE { hashId HashAlgorithm, tbsData ToBeSignedData,
//       signer SignerIdentifier, signature Signature }        -- no preamble
//   HashAlgorithm ::= ENUMERATED { sha256, ..., sha384, sm3 }  -- one octet 0..127
//   ToBeSignedData ::= SEQUENCE { payload SignedDataPayload, headerInfo HeaderInfo }
//   SignedDataPayload ::= SEQUENCE { data Ieee1609Dot2Data OPTIONAL,
//       extDataHash HashedData OPTIONAL, ..., omitted NULL OPTIONAL }
//     preamble octet: b7 extension present, b6 data present, b5 extDataHash
//     present, b4-b0 zero padding.
// The payload comes first in tbsData, so headerInfo, signer and signature
// (after it) need not be parsed.
#include "layers.hpp"

namespace cpm::capture::detail {

namespace {

constexpr int max_nesting = 4;

std::string at(const Slice& s, std::size_t i = 0) { return " at byte " + std::to_string(s.offset + i); }

// Opaque / OCTET STRING with an OER length determinant.
Step<Slice> read_opaque(Slice s, const std::string& what) {
  const std::string layer = "security envelope: " + what;
  if (s.size() < 1) return truncated(layer + " length", s, 1);
  std::size_t header = 1, length = s.u8(0);
  if (length & 0x80) {
    const std::size_t k = length & 0x7f;
    if (k == 0 || k > 4)
      return error(layer + ": length determinant " + hex8(s.u8(0)) + at(s) +
                   (k == 0 ? " is not a valid long form" : " announces more than 4 length octets"));
    if (s.size() < 1 + k) return truncated(layer + " length", s, 1 + k);
    length = 0;
    for (std::size_t i = 1; i <= k; ++i) length = length << 8 | s.u8(i);
    header = 1 + k;
  }
  if (s.size() - header < length)
    return error(layer + ": length " + std::to_string(length) + at(s) + " runs past the end of the frame (" +
                 std::to_string(s.size() - header) + " bytes left)");
  return s.sub(header, length);
}

Step<Unsecured> parse_data(Slice d, int depth, bool is_signed);

Step<Unsecured> parse_signed_data(Slice s, int depth) {
  // hashId: an extensible ENUMERATED; values 0..127 are one octet, larger
  // ones a length-prefixed long form (none defined yet).
  if (s.size() < 1) return truncated("security envelope: SignedData.hashId", s, 1);
  std::size_t hash_length = 1;
  if (s.u8(0) & 0x80) hash_length += s.u8(0) & 0x7f;
  if (s.size() < hash_length) return truncated("security envelope: SignedData.hashId", s, hash_length);
  Slice payload = s.sub(hash_length);
  if (payload.size() < 1) return truncated("security envelope: SignedDataPayload preamble", payload, 1);
  const std::uint8_t preamble = payload.u8(0);
  if (preamble & 0x1f)
    return error("security envelope: SignedDataPayload preamble " + hex8(preamble) + at(payload) +
                 " has nonzero padding bits");
  if (!(preamble & 0x40))
    return not_decodable("signed data without embedded payload (external data hash or omitted payload)" + at(payload));
  // The root components come before any extension additions: data is next.
  return parse_data(payload.sub(1), depth + 1, true);
}

Step<Unsecured> parse_data(Slice d, int depth, bool is_signed) {
  if (depth > max_nesting)
    return not_decodable("security envelope nested more than " + std::to_string(max_nesting) + " levels deep" + at(d));
  if (d.size() < 2) return truncated("security envelope: Ieee1609Dot2Data", d, 2);
  const unsigned version = d.u8(0);
  if (version != 3)
    return not_decodable(
        "security envelope: protocolVersion " + std::to_string(version) + at(d) +
        (version == 2 ? " (TS 103 097 V1.2.1 security header) not supported" : " not supported (3 expected)"));
  const std::uint8_t tag = d.u8(1);
  Slice content = d.sub(2);
  switch (tag) {
    case 0x80: {  // unsecuredData
      Step<Slice> data = read_opaque(content, "unsecuredData");
      if (!data) return std::move(data.stop());
      return Unsecured{*data, is_signed};
    }
    case 0x81: return parse_signed_data(content, depth);
    case 0x82: return not_decodable("encrypted (encryptedData" + at(d, 1) + ")");
    case 0x83: return not_cpm("secured packet is a signed certificate request" + at(d, 1));
    case 0x84: return not_cpm("secured packet is a signed X.509 certificate request" + at(d, 1));
    default: break;
  }
  if ((tag & 0xc0) != 0x80)
    return error("security envelope: Ieee1609Dot2Content tag " + hex8(tag) + at(d, 1) + " is not context-specific");
  return not_decodable("security envelope: unknown Ieee1609Dot2Content alternative [" + std::to_string(tag & 0x3f) +
                       "]" + at(d, 1));
}

}  // namespace

Step<Unsecured> parse_secured(Slice data) { return parse_data(data, 0, false); }

}  // namespace cpm::capture::detail
