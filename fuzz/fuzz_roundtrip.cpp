// fuzz_roundtrip: structure-aware. The fuzz input drives the schema-driven
// generator of the tests (codec/testkit: cpm/testkit/random_message.hpp) through a
// random-number source that reads the input, so libFuzzer's mutations become
// changes of a valid message, of either CDD dialect for v2. Checks encode ->
// decode identity in both cpmContainers forms, that the encoder never emits
// what its decoder rejects, and that auto detection is never silently wrong.
//
// Speed (docs/fuzzing.md, "Executions"): the generator is not coverage-instrumented
// (roundtrip.ignorelist), lists have at most 4 elements beyond their lower bound,
// and a SIZE upper bound is generated only up to 16 (cpmContainers' 8, a 16), not
// the 255 perceived objects of a v2 container or 128 sensors: one such list cost
// a hundred ordinary messages, and libFuzzer's corpus, rewarding the new hit
// counts, filled up with them. Those bounds are the property tests' (codec/test).
#include <fuzzer/FuzzedDataProvider.h>

#include <cstdint>
#include <limits>

#include "check.hpp"
#include "cpm/testkit/random_message.hpp"

namespace {
// A UniformRandomBitGenerator over the fuzz input. Once the input is used up
// it continues with splitmix64 (the generator retries some choices until they
// differ, e.g. unique ids, so a constant stream would never end).
struct InputBits {
  using result_type = std::uint64_t;
  FuzzedDataProvider* p;
  std::uint64_t state = 0x9e3779b97f4a7c15u;
  static constexpr result_type min() { return 0; }
  static constexpr result_type max() { return std::numeric_limits<result_type>::max(); }
  result_type operator()() {
    if (p->remaining_bytes() >= sizeof(result_type)) return p->ConsumeIntegral<result_type>();
    std::uint64_t z = (state += 0x9e3779b97f4a7c15u);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9u;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebu;
    return z ^ (z >> 31);
  }
};
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzedDataProvider p(data, size);
  int version = p.ConsumeBool() ? 2 : 1;
  cpm::testkit::GenConfig cfg;
  cfg.unknown_extensions = p.ConsumeBool();
  cfg.extension_values = p.ConsumeBool();
  cfg.max_list = p.ConsumeIntegralInRange<std::size_t>(1, 4);
  cfg.max_bound = 16;
  cfg.cdd4 = version == 2 && p.ConsumeBool();
  const cpm::Cdd cdd = cfg.cdd4 ? cpm::Cdd::V2_4_1 : cpm::Cdd::V2_1_1;
  InputBits bits{&p};
  cpm::Message m = cpm::testkit::random_message(bits, version, cfg);
  for (auto form : {cpm::CpmContainersLength::WithoutExtensionBit, cpm::CpmContainersLength::WithExtensionBit}) {
    auto e = cpm::encode(m, cpm::EncodeOptions{.cpm_containers_length = form, .cdd = cdd});
    if (!e) cpm::fuzz::finding("a generated valid message does not encode: " + e.error->to_string());
    auto d = cpm::decode(*e.bytes, cpm::DecodeOptions{.cpm_containers_length = form, .cdd = cdd});
    if (!d)
      cpm::fuzz::finding("the encoder emitted what the decoder rejects: " + d.error->to_string() + " in " +
                         cpm::to_hex(*e.bytes));
    if (!(*d.message == m)) cpm::fuzz::finding("encode -> decode is not the identity: " + cpm::to_hex(*e.bytes));
    if (version == 1) break;
    // Auto detection never reads the message wrong without saying so.
    auto a = cpm::decode(*e.bytes, cpm::DecodeOptions{.cpm_containers_length = form});
    if (!a)
      cpm::fuzz::finding("auto detection refuses what CDD " + std::string(cpm::to_string(cdd)) +
                         " reads: " + a.error->to_string());
    if (!(*a.message == m) && !a.cdd_ambiguous)
      cpm::fuzz::finding("auto detection read another value without an ambiguity warning: " + cpm::to_hex(*e.bytes));
  }
  return 0;
}
