// fuzz_jer: the X.697 JSON reader on hostile text. A value it accepts must
// print back to JSON that reads to the same value, and encode to UPER that
// decodes to it.
#include <cstdint>
#include <string_view>

#include "check.hpp"
#include "cpm/jer.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string_view text(reinterpret_cast<const char*>(data), size);
  auto r = cpm::from_jer(text);
  if (!r) return 0;
  // Printed, encoded and decoded in the CDD dialect whose names and forms the input used.
  const cpm::Cdd cdd = cpm::names_of(r.cdd.value_or(cpm::CddReading::Either));
  std::string out = cpm::to_jer(*r.message, cdd);
  auto again = cpm::from_jer(out);
  if (!again) cpm::fuzz::finding("our own JER does not read back: " + again.error->to_string() + " in " + out);
  if (!(*again.message == *r.message)) cpm::fuzz::finding("JER reads back to another value: " + out);
  if (cpm::to_jer(*again.message, cdd) != out) cpm::fuzz::finding("JER output is not stable: " + out);
  auto e = cpm::encode(*r.message, cpm::EncodeOptions{.cdd = cdd});
  if (!e) cpm::fuzz::finding("JER the reader accepts does not encode: " + e.error->to_string() + " in " + out);
  auto d = cpm::decode(
      *e.bytes, cpm::DecodeOptions{.cpm_containers_length = cpm::CpmContainersLength::WithoutExtensionBit, .cdd = cdd});
  if (!d) cpm::fuzz::finding("its UPER does not decode: " + d.error->to_string());
  if (!(*d.message == *r.message)) cpm::fuzz::finding("its UPER decodes to another value: " + out);
  return 0;
}
