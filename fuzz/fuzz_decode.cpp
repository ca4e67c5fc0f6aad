// fuzz_decode / fuzz_decode_v1 / fuzz_decode_v2 (CPM_FUZZ_VERSION 0, 1, 2):
// UPER decoding of hostile input; every input that decodes must re-encode to
// a value that decodes the same (check.hpp). v1/v2 force header.protocolVersion
// so the fuzzer spends its time inside one schema; the octet it replaces picks
// the CDD dialect, and auto detection is checked against the dialect it reports.
// fuzz_decode also reads the input leniently (cpm-dump --lenient): that agrees with
// decode() on valid input, and what it prints of the rest is one line of valid JSON.
// (Only there: a lenient reading of garbage goes on much further, at about a tenth
// of the executions per second, which decode_v1/v2 keep for the strict decoder.)
// decode_v1/v2 also translate every message that decodes into the other version
// (cpm/translate.hpp): it must give a message that encodes and decodes again.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <vector>

#include "check.hpp"
#include "cpm/jer.hpp"
#include "cpm/text.hpp"
#include "cpm/translate.hpp"

#ifndef CPM_FUZZ_VERSION
#define CPM_FUZZ_VERSION 0
#endif

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::uint8_t> in(data, data + size);
  cpm::DecodeOptions options;
  if (CPM_FUZZ_VERSION != 0 && !in.empty()) {
    // The octet that header.protocolVersion replaces chooses the CDD dialect (auto, 2.1.1, 2.4.1).
    options.cdd = cpm::fuzz::cdd_of(in[0]);
    in[0] = CPM_FUZZ_VERSION;
  }
  auto d = cpm::decode(in, options);
  if (d) {
    cpm::fuzz::check_reencodes(d);
    if (!options.cdd) cpm::fuzz::check_dialect(in, d, options);
    if (CPM_FUZZ_VERSION != 0) {
      auto t =
          cpm::translate::translate(*d.message, {.to_version = 3 - CPM_FUZZ_VERSION, .timestamp_ms = 643852800000});
      if (!t.message) cpm::fuzz::finding("translation gave no message: " + t.error->to_string());
      auto e = cpm::encode(*t.message);
      if (!e) cpm::fuzz::finding("translated message does not encode: " + e.error->to_string());
      if (!cpm::decode(*e.bytes)) cpm::fuzz::finding("translated message does not decode");
    }
  }
  // strict decoding refuses a superset of what lax decoding refuses
  cpm::DecodeOptions strict = options;
  strict.strict = true;
  auto s = cpm::decode(in, strict);
  if (s && !d) cpm::fuzz::finding("strict decoding accepts what lax decoding refuses");
  if (CPM_FUZZ_VERSION != 0) return 0;
  auto l = cpm::decode_lenient(in, options);
  if (l.valid() != d.message.has_value()) cpm::fuzz::finding("lenient reading and decode() disagree on validity");
  if (d && !(*l.message == *d.message)) cpm::fuzz::finding("lenient reading of a valid message differs");
  if (!l.message && !l.stopped) cpm::fuzz::finding("lenient reading gave neither a message nor a stop");
  std::string jer, text;
  cpm::append_jer(jer, l);
  cpm::append_text(text, l);
  if (!nlohmann::json::accept(jer) || jer.find('\n') != std::string::npos)
    cpm::fuzz::finding("lenient JER is not one line of JSON");
  return 0;
}
