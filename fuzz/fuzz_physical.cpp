// fuzz_physical: cpm-craft's physical (SI units) JSON reader. Whatever it
// accepts must encode (possibly with semantic warnings) and decode back.
#include <cstdint>
#include <nlohmann/json.hpp>

#include "check.hpp"
#include "cpm/physical.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  auto j = nlohmann::json::parse(data, data + size, nullptr, false);
  if (j.is_discarded()) return 0;
  auto r = cpm::physical::to_message(j);
  if (!r) {
    if (!r.error) cpm::fuzz::finding("no message and no error");
    return 0;
  }
  auto e = cpm::encode(*r.message);
  if (!e) cpm::fuzz::finding("an accepted physical input does not encode: " + e.error->to_string() + " in " + j.dump());
  auto d = cpm::decode(*e.bytes, cpm::DecodeOptions{.cpm_containers_length = cpm::CpmContainersLength::WithoutExtensionBit});
  if (!d) cpm::fuzz::finding("its UPER does not decode: " + d.error->to_string());
  if (!(*d.message == *r.message)) cpm::fuzz::finding("its UPER decodes to another value: " + j.dump());
  return 0;
}
