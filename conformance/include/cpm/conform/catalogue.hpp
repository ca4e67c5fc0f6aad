// The catalogue of test purposes cpm-conform judges (docs/conformance.md is
// generated from it: `cpm-conform --list --format markdown`).
#pragma once
#include <span>
#include <string>
#include <string_view>

namespace cpm::conform {

/// PASS; FAIL only where the capture proves a "shall" was violated; WARN where
/// a violation is likely but not certain from outside, or redundancy could be
/// reduced; INCONC where the capture cannot tell. Ordered by precedence: a
/// test purpose's verdict is the highest of its observations'.
enum class Verdict { Pass, Inconc, Warn, Fail };
const char* to_string(Verdict v);  ///< "PASS", "INCONC", "WARN", "FAIL"

struct TestPurpose {
  std::string_view id;           ///< "CPM2-TIM-001": version, group, number
  int version;                   ///< 1 (TR 103 562) or 2 (TS 103 324)
  std::string_view group;        ///< format, timing, cadence, inclusion, segmentation, transport
  std::string_view clause;       ///< where the requirement comes from
  std::string_view requirement;  ///< one sentence
  std::string_view observation;  ///< how it is observed from a capture
  std::string_view verdicts;     ///< the verdict logic
  /// The evidence of an INCONC when the capture gave no observation ("a single generation event").
  std::string_view unobserved;
  /// The version-independent part of the id, which the judge keys its observations by: "TIM-001".
  constexpr std::string_view key() const { return id.substr(5); }
};

/// Every test purpose, v1 then v2, each version in id order.
std::span<const TestPurpose> catalogue();
/// nullptr when `id` is not in the catalogue.
const TestPurpose* find_test_purpose(std::string_view id);

/// The catalogue as the Markdown of docs/conformance.md.
std::string catalogue_markdown();

}  // namespace cpm::conform
