// fuzz_decode / fuzz_decode_v1 / fuzz_decode_v2 (CPM_FUZZ_VERSION 0, 1, 2):
// UPER decoding of hostile input; every input that decodes must re-encode to
// a value that decodes the same (check.hpp). v1/v2 force header.protocolVersion
// so the fuzzer spends its time inside one schema.
#include <cstdint>
#include <vector>

#include "check.hpp"

#ifndef CPM_FUZZ_VERSION
#define CPM_FUZZ_VERSION 0
#endif

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::uint8_t> in(data, data + size);
  if (CPM_FUZZ_VERSION != 0 && !in.empty()) in[0] = CPM_FUZZ_VERSION;
  auto d = cpm::decode(in);
  if (d) cpm::fuzz::check_reencodes(d);
  // strict decoding refuses a superset of what lax decoding refuses
  auto s = cpm::decode(in, cpm::DecodeOptions{.cpm_containers_length = std::nullopt, .strict = true});
  if (s && !d) cpm::fuzz::finding("strict decoding accepts what lax decoding refuses");
  return 0;
}
