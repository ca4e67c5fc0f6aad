// fuzz_differential: the bit-identity gate of issue 17. Bytes -> our decode ->
// our encode against the asn1c oracle's decode -> encode (cpm/testkit/asn1c_oracle.hpp,
// asn1c 0.9.28 from the same patched modules): both accept or both reject, and what
// both accept they re-encode to the same value.
//
// The input's first octet (which header.protocolVersion replaces) chooses what is
// compared: bit 0 set = v1 (root CPM), clear = v2; for v2 bit 2 the cpmContainers
// form (set: with the extension bit) and bit 3 the CDD dialect (set: 4.x, the
// oracle compiled against CDD V2.4.1). A seed's own 01 / 02 is v1 / v2 without
// the bit in CDD 3.1.
//
// How v2 is compared. The oracle's v2 schema is patched to the form with the bit
// and sees containerData as an OCTET STRING (ASN1C-NOTES points 2 and 4), so:
//  - the form without the bit is converted by inserting a 0 bit (count within the
//    root) before the 3-bit count, found by reading the ManagementContainer's bits
//    here (management_end(): its layout is fixed but for two OPTIONALs and its
//    extension additions), in the input and in our re-encoding alike;
//  - each containerData is judged by the oracle as the container its containerId
//    names (1..5), found in the oracle's XER of the outer PDU. What is compared is
//    the oracle's reading of our re-encoding against the oracle's reading of the
//    input with every container re-encoded by the oracle: the XER of the outer PDU
//    (containerData left out) and, per container, the bytes.
//
// Allowed differences, each narrow (docs/fuzzing.md, "fuzz_differential"):
//  A. We refuse, asn1c accepts: only when our lenient reading of the input (same
//     form and dialect) reads all of it and every violation it finds is a rule PER
//     cannot see (Diagnostic::rule "WITH COMPONENTS": the modules' WITH COMPONENTS,
//     ConstraintWrappedCpmContainers, the containerId / container match), which
//     asn_check_constraints does not enforce (ASN1C-NOTES point 7).
//  B. Values a newer schema would add: asn1c 0.9.28 drops unknown extension
//     additions and has no value for an unknown CHOICE alternative or ENUMERATED
//     index beyond the additions; we keep them (cpm::UnknownExtensions,
//     UnknownAlternative, unknown_enumerator, OpaqueValue for containerId 6..16).
//     A message of ours holding any of them is compared for acceptance only where
//     asn1c accepts (we must accept too); a v2 container of an unknown id is kept
//     as bytes on both sides and compared as such.
//  C. Non-canonical input that both accept (we warn NonCanonical): compared
//     through the re-encodings, never against the input's bytes. Both encoders
//     write minimal lengths, zero padding and root values in the root; but a
//     DEFAULT member sent with its default value stays present in our model and
//     our re-encoding, where asn1c drops it: ours is compared with such members
//     made absent (drop_explicit_defaults).
//  E. asn1c's defect: after the first unknown extension addition of a SEQUENCE
//     it reads no more of them (refused_after_unknown_extension below).
//  F. An open type of zero octets: we refuse it (X.691), asn1c accepts it
//     (refused_for_empty_open_type below).
//  G. An extension bitmap of length 0 in the long form: we refuse it, asn1c
//     reads no bitmap (refused_for_bitmap_length below).
//  D. (v2 without the bit only) a PDU ending on an octet boundary and followed by
//     one octet: see below; a limit of the conversion, not of either codec.
// Anything else is a finding (check.hpp). CPM_DIFFERENTIAL_DEBUG=1 in the environment
// prints the count's position and asn1c's XER of what it compares.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "check.hpp"
#include "cpm/testkit/asn1c_oracle.hpp"
#include "differential.hpp"

namespace {

using cpm::Bytes;
using cpm::fuzz::finding;

// --- bits ----------------------------------------------------------------------------
struct BitReader {
  const Bytes& b;
  std::size_t pos = 0;
  bool ok = true;
  std::uint64_t read(unsigned n) {
    std::uint64_t v = 0;
    for (unsigned i = 0; i < n; ++i) {
      if (pos >= b.size() * 8) {
        ok = false;
        return 0;
      }
      v = (v << 1) | ((b[pos / 8] >> (7 - pos % 8)) & 1u);
      ++pos;
    }
    return v;
  }
  void skip(std::size_t n) {
    if (pos + n > b.size() * 8) ok = false;
    pos += n;
  }
};

// The bit after the v2 ManagementContainer (where the cpmContainers count starts):
// 48 bits of header, CpmPayload's extension bit, then the container: its extension
// bit, 2 presence bits, referenceTime (42), referencePosition (latitude 31,
// longitude 32, confidence ellipse 12+12+12, altitude 20+4), segmentationInfo (3+3),
// messageRateRange (2 x (7+3)), then its extension additions (a bitmap of a normally
// small length, each addition an open type with its length determinant). nullopt:
// the bits end first, or a length needs fragmentation (beyond any input here).
std::optional<std::size_t> management_end(const Bytes& b) {
  BitReader r{b};
  r.skip(48 + 1);
  const bool ext = r.read(1) != 0;
  const bool seg = r.read(1) != 0;
  const bool rate = r.read(1) != 0;
  r.skip(42 + 31 + 32 + 36 + 24);
  if (seg) r.skip(6);
  if (rate) r.skip(20);
  if (ext) {
    std::size_t n;
    if (r.read(1) == 0) {
      n = r.read(6) + 1;
    } else {  // a semi-constrained length: one octet form only (at most 127 additions)
      if (r.read(1) != 0) return std::nullopt;
      n = r.read(7);
    }
    std::vector<bool> present(n);
    for (std::size_t i = 0; i < n; ++i) present[i] = r.read(1) != 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (!present[i]) continue;
      std::size_t len;
      if (r.read(1) == 0)
        len = r.read(7);
      else if (r.read(1) == 0)
        len = r.read(14);
      else
        return std::nullopt;
      r.skip(len * 8);
    }
  }
  if (!r.ok || r.pos > b.size() * 8) return std::nullopt;
  return r.pos;
}

// The bytes with a 0 bit inserted at `at`: in the input's octet count (its last
// bit shifted out, padding unless the value used every bit), and with one octet
// more, whose other 7 bits are once 0s and once 1s. That longer form is the
// value only when the value needs exactly the one bit more (it used every bit of
// the input); the oracle then reads both fillings alike (oracle_v2).
std::vector<Bytes> insert_zero_bit(const Bytes& b, std::size_t at) {
  const std::size_t nbits = b.size() * 8;
  Bytes out(b.size() + 1, 0);
  auto get = [&](std::size_t i) { return (b[i / 8] >> (7 - i % 8)) & 1u; };
  for (std::size_t i = 0, o = 0; i < nbits; ++i, ++o) {
    if (i == at) ++o;
    if (get(i)) out[o / 8] |= static_cast<std::uint8_t>(0x80u >> (o % 8));
  }
  Bytes same(out.begin(), out.begin() + static_cast<std::ptrdiff_t>(b.size()));
  Bytes ones = out;
  ones.back() |= 0x7f;
  return {same, out, ones};
}

// --- the oracle's view of a v2 PDU ----------------------------------------------------
// From asn1c's XER of CollectivePerceptionMessage: the containers' ids and the
// containerData octets, and the XER without the containerData elements.
struct Outer {
  std::string skeleton;
  std::vector<std::pair<long, Bytes>> containers;
};

std::optional<Outer> split_outer(const std::string& xer) {
  Outer o;
  std::size_t at = 0;
  long id = -1;
  for (;;) {
    auto ci = xer.find("<containerId>", at);
    auto cd = xer.find("<containerData>", at);
    if (cd == std::string::npos) break;
    if (ci == std::string::npos || ci > cd) return std::nullopt;
    id = std::strtol(xer.c_str() + ci + 13, nullptr, 10);
    auto end = xer.find("</containerData>", cd);
    if (end == std::string::npos) return std::nullopt;
    o.skeleton.append(xer, at, cd - at);
    Bytes data;
    int nibbles = 0;
    unsigned v = 0;
    for (std::size_t i = cd + 15; i < end; ++i) {
      char c = xer[i];
      int d = c >= '0' && c <= '9'   ? c - '0'
              : c >= 'A' && c <= 'F' ? c - 'A' + 10
              : c >= 'a' && c <= 'f' ? c - 'a' + 10
                                     : -1;
      if (d < 0) continue;  // spaces, line breaks
      v = (v << 4) | static_cast<unsigned>(d);
      if (++nibbles == 2) data.push_back(static_cast<std::uint8_t>(v)), nibbles = 0, v = 0;
    }
    if (nibbles) return std::nullopt;
    o.containers.emplace_back(id, std::move(data));
    at = end + 16;
  }
  o.skeleton.append(xer, at, std::string::npos);
  return o;
}

const char* container_type(long id) {
  switch (id) {
    case 1: return "OriginatingVehicleContainer";
    case 2: return "OriginatingRsuContainer";
    case 3: return "SensorInformationContainer";
    case 4: return "PerceptionRegionContainer";
    case 5: return "PerceivedObjectContainer";
    default: return nullptr;  // 6..16: not assigned; both sides keep the octets
  }
}

// What the oracle makes of a v2 PDU in the form with the bit: nullopt = refused
// (why says where); else the outer XER without containerData and each container's
// re-encoding by the oracle.
std::optional<Outer> oracle_v2(const cpm::testkit::Asn1cOracle& o, const std::vector<Bytes>& candidates,
                               std::string& why) {
  const Bytes* with_bit = nullptr;
  if (o.reencode_whole(candidates[0], nullptr, &why)) {
    with_bit = &candidates[0];
  } else if (candidates.size() == 3 && o.reencode_whole(candidates[1], nullptr, nullptr)) {
    // one octet more: only when the value reads none of its last 7 bits
    if (o.xer_whole(candidates[1]) != o.xer_whole(candidates[2]))
      return why = "the value reaches beyond the input's bits", std::nullopt;
    with_bit = &candidates[1];
  }
  if (!with_bit) return std::nullopt;
  auto x = o.xer_whole(*with_bit);
  if (std::getenv("CPM_DIFFERENTIAL_DEBUG") && x)
    std::fprintf(stderr, "asn1c reads %s as\n%s\n", cpm::to_hex(*with_bit).c_str(), x->c_str());
  if (!x) return why = "asn1c gives no XER", std::nullopt;
  auto split = split_outer(*x);
  if (!split) return why = "unreadable asn1c XER", std::nullopt;
  for (auto& [id, data] : split->containers) {
    const char* name = container_type(id);
    if (!name) continue;
    std::string inner_why;
    auto inner = o.reencode_whole(data, o.type(name), &inner_why);
    if (!inner) return why = std::string(name) + ": " + inner_why, std::nullopt;
    data = std::move(*inner);
  }
  return split;
}

// Allowed difference A: our refusal comes only from rules PER cannot see.
bool refused_only_for_invisible_rules(const Bytes& in, const cpm::DecodeOptions& o) {
  auto l = cpm::decode_lenient(in, o);
  if (!l.message || l.stopped || l.violations.empty()) return false;
  for (auto& v : l.violations)
    if (v.rule != "WITH COMPONENTS") return false;
  return true;
}

// Allowed difference E: asn1c 0.9.28's SEQUENCE decoder skips the first present
// extension addition it does not know and then stops reading the additions (its
// loop over the unknown ones breaks after one skip, constr_SEQUENCE.c), so bits
// after it may be missing or wrong without its noticing. We refuse such input;
// allowed when our lenient reading stopped (ran out of bits or met an impossible
// encoding) after reading an unknown extension addition.
bool refused_after_unknown_extension(const Bytes& in, const cpm::DecodeOptions& o) {
  auto l = cpm::decode_lenient(in, o);
  return l.message && l.stopped && cpm::fuzz::has_unknowns(*l.message);
}

// Allowed difference F: an open type of zero octets. X.691 gives an open type at
// least one octet and we refuse none (docs/fuzzing.md, findings); the oracle sees
// the open types as OCTET STRINGs of any length (containerData, regExtValue: the
// patches of ASN1C-NOTES points 2 and 5) or skips them (unknown extensions).
bool refused_for_empty_open_type(const cpm::DecodeResult& d) {
  return d.error->code == cpm::Code::InvalidEncoding &&
         d.error->message.find("open type of zero octets") != std::string::npos;
}

// Allowed difference G: an extension bitmap whose length, in the long form of a
// normally small length, is 0 (or fragmented). A bitmap has at least one bit and
// we refuse it ("extension bitmap length", LimitExceeded); asn1c's
// uper_get_nslength returns the 0 and reads a bitmap of no bits.
bool refused_for_bitmap_length(const cpm::DecodeResult& d) {
  return d.error->code == cpm::Code::LimitExceeded && d.error->message == "extension bitmap length";
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  Bytes in(data, data + size);
  const std::uint8_t sel = in[0];
  const int version = (sel & 1) ? 1 : 2;
  const auto form =
      (sel & 4) ? cpm::CpmContainersLength::WithExtensionBit : cpm::CpmContainersLength::WithoutExtensionBit;
  const cpm::Cdd cdd = (sel & 8) ? cpm::Cdd::V2_4_1 : cpm::Cdd::V2_1_1;
  in[0] = static_cast<std::uint8_t>(version);
  const auto& oracle = cpm::testkit::Asn1cOracle::get(version, cdd);
  const std::string what =
      version == 1 ? "v1" : std::string("v2 ") + cpm::to_string(form) + " CDD " + cpm::to_string(cdd);

  // Ours: decode -> encode in the form and dialect chosen.
  cpm::DecodeOptions dopt;
  if (version == 2) dopt.cpm_containers_length = form, dopt.cdd = cdd;
  auto d = cpm::decode(in, dopt);
  std::optional<Bytes> ours;
  if (d) {
    const cpm::EncodeOptions eo{.cpm_containers_length = form, .cdd = cdd};
    auto e = cpm::encode(*d.message, eo);
    if (!e) finding(what + ": a decoded message does not re-encode: " + e.error->to_string());
    ours = std::move(*e.bytes);
    // C: an explicit DEFAULT value (we warn NonCanonical and keep it; asn1c drops it)
    // is compared as absent.
    const bool noncanonical = std::any_of(d.warnings.begin(), d.warnings.end(),
                                          [](const cpm::Diagnostic& w) { return w.code == cpm::Code::NonCanonical; });
    if (noncanonical) {
      cpm::Message m = *d.message;
      cpm::fuzz::drop_explicit_defaults(m);
      auto canon = cpm::encode(m, eo);
      if (!canon)
        finding(what +
                ": without its explicit DEFAULT values a decoded message does not encode: " + canon.error->to_string());
      ours = std::move(*canon.bytes);
    }
  }
  const bool unknowns = d && cpm::fuzz::has_unknowns(*d.message);

  if (version == 1) {
    std::string why;
    auto theirs = oracle.reencode_whole(in, nullptr, &why);
    if (std::getenv("CPM_DIFFERENTIAL_DEBUG") && theirs)
      std::fprintf(stderr, "asn1c reads it as\n%s\n", oracle.xer_whole(in).value_or("?").c_str());
    if (!d && theirs) {
      if (refused_only_for_invisible_rules(in, dopt)) return 0;  // A
      if (refused_after_unknown_extension(in, dopt)) return 0;   // E
      if (refused_for_empty_open_type(d)) return 0;              // F
      if (refused_for_bitmap_length(d)) return 0;                // G
      finding(what + ": we refuse what asn1c accepts: " + d.error->to_string() + " in " + cpm::to_hex(in));
    }
    if (d && !theirs) {
      if (unknowns) return 0;  // B
      finding(what + ": we accept what asn1c refuses (" + why + ") in " + cpm::to_hex(in));
    }
    if (d && theirs && *ours != *theirs && !unknowns)
      finding(what + ": the re-encodings differ: ours " + cpm::to_hex(*ours) + ", asn1c's " + cpm::to_hex(*theirs) +
              " of " + cpm::to_hex(in));
    return 0;
  }

  // v2: both sides in the form with the bit, as the oracle reads it.
  auto to_with_bit = [&](const Bytes& b) -> std::vector<Bytes> {
    if (form == cpm::CpmContainersLength::WithExtensionBit) return {b};
    auto at = management_end(b);
    if (std::getenv("CPM_DIFFERENTIAL_DEBUG"))
      std::fprintf(stderr, "the count of %s at bit %zd\n", cpm::to_hex(b).c_str(), at ? static_cast<long>(*at) : -1L);
    if (!at) return {};
    return insert_zero_bit(b, *at);
  };
  std::string why = "the ManagementContainer ends beyond the input";
  std::optional<Outer> theirs;
  if (auto with_bit = to_with_bit(in); !with_bit.empty()) theirs = oracle_v2(oracle, with_bit, why);
  if (!d && theirs) {
    if (refused_only_for_invisible_rules(in, dopt)) return 0;  // A
    if (refused_after_unknown_extension(in, dopt)) return 0;   // E
    if (refused_for_empty_open_type(d)) return 0;              // F
    if (refused_for_bitmap_length(d)) return 0;                // G
    // D: a PDU that ends on an octet boundary and one octet after it. With the bit
    // inserted the value reaches into that octet, so the conversion cannot tell it
    // from a PDU one bit longer (octet-padded encodings do not carry their bit
    // length); the input without that octet is compared in its own run.
    if (form == cpm::CpmContainersLength::WithoutExtensionBit && d.error->code == cpm::Code::TrailingData &&
        d.error->bit_offset == (in.size() - 1) * 8)
      return 0;
    finding(what + ": we refuse what asn1c accepts: " + d.error->to_string() + " in " + cpm::to_hex(in));
  }
  if (d && !theirs) {
    if (unknowns) return 0;  // B
    finding(what + ": we accept what asn1c refuses (" + why + ") in " + cpm::to_hex(in));
  }
  if (!d) return 0;
  // The oracle's reading of our re-encoding.
  auto ours_with_bit = to_with_bit(*ours);
  if (ours_with_bit.empty())
    finding(what + ": our re-encoding has no complete ManagementContainer: " + cpm::to_hex(*ours));
  std::string ours_why;
  auto mine = oracle_v2(oracle, ours_with_bit, ours_why);
  if (!mine) {
    if (unknowns) return 0;  // B
    finding(what + ": asn1c refuses our re-encoding (" + ours_why + "): " + cpm::to_hex(*ours) + " of " +
            cpm::to_hex(in));
  }
  if (unknowns) return 0;  // B: asn1c dropped what it does not know
  if (mine->skeleton != theirs->skeleton || mine->containers != theirs->containers)
    finding(what + ": asn1c reads our re-encoding " + cpm::to_hex(*ours) + " as another value than " + cpm::to_hex(in));
  return 0;
}
