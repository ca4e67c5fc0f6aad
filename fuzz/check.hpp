// What a fuzz target does when a differential check fails: print what and
// abort, so libFuzzer saves the input as a crash (also under the replay driver).
#pragma once
#include <cstdio>
#include <cstdlib>
#include <string>

#include "cpm/codec.hpp"
#include "cpm/hex.hpp"

namespace cpm::fuzz {

[[noreturn]] inline void finding(const std::string& what) {
  std::fprintf(stderr, "fuzz finding: %s\n", what.c_str());
  std::abort();
}

/// A decoded message must re-encode (in the form it was read in), and the
/// encoding must decode to the same value.
inline void check_reencodes(const DecodeResult& d) {
  EncodeOptions eo;
  eo.cpm_containers_length = d.cpm_containers_length.value_or(CpmContainersLength::WithoutExtensionBit);
  auto e = encode(*d.message, eo);
  if (!e) finding("a decoded message does not re-encode: " + e.error->to_string());
  DecodeOptions o;
  o.cpm_containers_length = eo.cpm_containers_length;
  auto again = decode(*e.bytes, o);
  if (!again) finding("the re-encoding does not decode: " + again.error->to_string() + " in " + to_hex(*e.bytes));
  if (!(*again.message == *d.message)) finding("the re-encoding decodes to another value: " + to_hex(*e.bytes));
  // The encoder is canonical: encoding the value again gives the same bytes.
  auto e2 = encode(*again.message, eo);
  if (!e2 || *e2.bytes != *e.bytes) finding("encoding is not stable: " + to_hex(*e.bytes));
}

}  // namespace cpm::fuzz
