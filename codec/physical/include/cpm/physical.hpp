// `physical`: a CPM described in SI units (JSON), converted into a CPM of
// either version through the confidence discretisation of
// cpm/confidence.hpp. The format is documented in docs/physical-input.md.
//
//   auto r = cpm::physical::to_message(nlohmann::json::parse(text));
//   if (!r) std::cerr << r.error->to_string();   // "perceivedObjects[3].velocity.covariance_m2ps2: ..."
//   cpm::encode(*r.message);
//
// Strict input: wrong types, missing required members, values outside a DE's
// range and unknown member names (also members the chosen version does not
// carry) are errors naming the JSON path. The message is consistent with the
// standard's semantic rules (cpm::validate gives no warnings) unless the input
// asks explicitly for a violation (e.g. an explicit numberOfPerceivedObjects).
#pragma once
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "cpm/codec.hpp"

namespace cpm::physical {

struct Error {
  /// JSON path of the offending member: "perceivedObjects[3].velocity.covariance_m2ps2";
  /// empty for the document itself.
  std::string path;
  std::string message;
  /// "physical input: perceivedObjects[3].velocity: ..." ("(document)" for an empty path).
  std::string to_string() const;
};

struct Result {
  std::optional<Message> message;  ///< set exactly when `error` is not
  std::optional<Error> error;
  explicit operator bool() const { return message.has_value(); }
};

/// Never throws. "version": 1 gives a v1::CPM (TR 103 562), 2 a
/// v2::CollectivePerceptionMessage (TS 103 324).
Result to_message(const nlohmann::json& j);

}  // namespace cpm::physical
