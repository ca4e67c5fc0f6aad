// What a fuzz target does when a differential check fails: print what and
// abort, so libFuzzer saves the input as a crash (also under the replay driver).
#pragma once
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <span>
#include <string>

#include "cpm/codec.hpp"
#include "cpm/hex.hpp"

namespace cpm::fuzz {

[[noreturn]] inline void finding(const std::string& what) {
  std::fprintf(stderr, "fuzz finding: %s\n", what.c_str());
  std::abort();
}

/// A decoded message must re-encode (in the form and CDD dialect it was read
/// in), and the encoding must decode to the same value.
inline void check_reencodes(const DecodeResult& d) {
  EncodeOptions eo;
  eo.cpm_containers_length = d.cpm_containers_length.value_or(CpmContainersLength::WithoutExtensionBit);
  if (d.cdd) eo.cdd = names_of(*d.cdd);
  auto e = encode(*d.message, eo);
  if (!e) finding("a decoded message does not re-encode: " + e.error->to_string());
  DecodeOptions o;
  o.cpm_containers_length = eo.cpm_containers_length;
  if (d.cdd) o.cdd = eo.cdd;
  auto again = decode(*e.bytes, o);
  if (!again) finding("the re-encoding does not decode: " + again.error->to_string() + " in " + to_hex(*e.bytes));
  if (!(*again.message == *d.message)) finding("the re-encoding decodes to another value: " + to_hex(*e.bytes));
  // The encoder is canonical: encoding the value again gives the same bytes.
  auto e2 = encode(*again.message, eo);
  if (!e2 || *e2.bytes != *e.bytes) finding("encoding is not stable: " + to_hex(*e.bytes));
}

/// The dialect selector a fuzz input carries: 2.1.1, 2.4.1 or auto (octet % 3 =
/// 0, 1, 2; a seed's protocolVersion 2 stays auto, the decoder's default).
inline std::optional<Cdd> cdd_of(std::uint8_t selector) {
  switch (selector % 3) {
    case 0: return Cdd::V2_1_1;
    case 1: return Cdd::V2_4_1;
    default: return std::nullopt;
  }
}

/// Auto detection agrees with a given dialect: a message read unambiguously in
/// one dialect (or in either) reads the same when that dialect is given.
inline void check_dialect(std::span<const std::uint8_t> in, const DecodeResult& d, const DecodeOptions& base) {
  if (!d.cdd || d.cdd_ambiguous) return;
  DecodeOptions o = base;
  o.cdd = names_of(*d.cdd);
  auto g = decode(in, o);
  if (!g)
    finding("auto read the message as CDD " + std::string(to_string(*d.cdd)) +
            ", which refuses it: " + g.error->to_string());
  if (!(*g.message == *d.message)) finding("auto's reading differs from the one in the dialect it reported");
}

}  // namespace cpm::fuzz
