// The one error/warning type of the codec: what went wrong, and where.
#pragma once
#include <cstddef>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace cpm {

enum class Severity { Warning, Error };

enum class Code {
  Truncated,            ///< the input ended inside the PDU
  TrailingData,         ///< whole octets follow the end of the PDU (or of an open type's value)
  ConstraintViolation,  ///< a value or size outside its ASN.1 constraint (incl. WITH COMPONENTS rules)
  InvalidEncoding,      ///< bits that no valid encoding has (e.g. a zero-length integer)
  UnsupportedVersion,   ///< header.protocolVersion is neither 1 (TR 103 562) nor 2 (TS 103 324)
  LimitExceeded,        ///< the decoder's own resource caps (DecodeOptions)
  NonCanonical,         ///< decodes, but is not the canonical X.691 encoding
  SemanticRule,         ///< the bytes are valid ASN.1 but break a rule of the standard's text
  MismatchedOpenType,   ///< e.g. a v2 containerId that does not name the container given
  AmbiguousDialect,     ///< a v2 message decodes in both CDD dialects to different values
};

const char* to_string(Code c);

/// A finding with the field path it concerns, in the ASN.1 identifiers of the
/// standard: "payload.cpmContainers[2].containerData.perceivedObjects[5].objectId".
/// `bit_offset` is the position in the input where decoding noticed it (npos
/// when it does not come from decoding bytes).
struct Diagnostic {
  Diagnostic() = default;
  Diagnostic(Severity s, Code c, std::string p, std::string m, std::size_t bit = npos, std::string r = {})
      : severity(s), code(c), path(std::move(p)), message(std::move(m)), bit_offset(bit), rule(std::move(r)) {}

  Severity severity = Severity::Error;
  Code code = Code::InvalidEncoding;
  std::string path;
  std::string message;
  std::size_t bit_offset = npos;
  /// The constraint broken, in ASN.1 notation ("(1..101)", "SIZE(1..16)",
  /// "ENUMERATED root (0..4)"), where the finding is a constraint violation.
  std::string rule;

  static constexpr std::size_t npos = static_cast<std::size_t>(-1);
  /// "error: payload.cpmContainers[0].containerId: value 17 outside (1..16) [constraint-violation, bit 95]"
  std::string to_string() const;
};

using Diagnostics = std::vector<Diagnostic>;

// Field paths in the form of Diagnostic::path, built by these everywhere (codec, physical,
// estimation): path_member("payload", "managementContainer") is "payload.managementContainer",
// path_element("perceivedObjects", 5) is "perceivedObjects[5]"; an empty path gives the bare
// member ("objectId") or index ("[5]").
std::string path_member(std::string_view path, std::string_view member);
std::string path_element(std::string_view path, std::size_t index);
/// `path` followed by a relative path: "objectId" after a dot, "[3].objectId" without one.
std::string path_join(std::string_view path, std::string_view relative);

}  // namespace cpm
