// Public API of the CPM codec: UPER decode/encode of both CPM versions.
//   v1: ETSI TR 103 562 V2.1.1, root PDU `CPM`                       (protocolVersion 1)
//   v2: ETSI TS 103 324 V2.1.1, root PDU `CollectivePerceptionMessage` (protocolVersion 2)
#pragma once
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <variant>

#include "cpm/diagnostic.hpp"
#include "cpm/v1/model.hpp"
#include "cpm/v2/model.hpp"

namespace cpm {

using Message = std::variant<v1::CPM, v2::CollectivePerceptionMessage>;

/// 1 or 2, from the message's type.
int version_of(const Message& m);

/// How the v2 `cpmContainers` length is encoded (ASN1C-NOTES, "interop split"):
/// `WrappedCpmContainers ::= SEQUENCE SIZE(1..8,...)` has an extension bit, but
/// Wireshark and the deployed asn1c-based stacks encode the length without it.
enum class CpmContainersLength {
  WithoutExtensionBit,  ///< 3-bit count (Wireshark, asn1c forks, deployed stacks): the default
  WithExtensionBit,     ///< extension bit + 3-bit count (X.691 as written; Erlang/OTP, rasn)
};
const char* to_string(CpmContainersLength f);

struct DecodeOptions {
  /// Which cpmContainers forms to accept. nullopt: both; the one that decodes
  /// the whole input wins (without-extension-bit first).
  std::optional<CpmContainersLength> cpm_containers_length;
  /// Make every warning an error.
  bool strict = false;
  /// Cap on the elements of any one SEQUENCE OF (their size constraints allow
  /// more only through extension).
  std::size_t max_elements = 4096;
};

struct EncodeOptions {
  CpmContainersLength cpm_containers_length = CpmContainersLength::WithoutExtensionBit;
  /// Refuse messages with warnings (semantic rules), not only errors.
  bool strict = false;
};

struct DecodeResult {
  std::optional<Message> message;  ///< set exactly when `error` is not
  std::optional<Diagnostic> error;
  Diagnostics warnings;
  /// v2 only: the cpmContainers form the input used.
  std::optional<CpmContainersLength> cpm_containers_length;
  explicit operator bool() const { return message.has_value(); }
};

struct EncodeResult {
  std::optional<Bytes> bytes;  ///< set exactly when `error` is not
  std::optional<Diagnostic> error;
  Diagnostics warnings;
  explicit operator bool() const { return bytes.has_value(); }
};

/// Decodes one complete UPER CPM of either version (detected from
/// header.protocolVersion). Truncation, trailing octets and constraint
/// violations are errors; non-canonical encodings and semantic findings are
/// warnings (errors with `strict`).
DecodeResult decode(std::span<const std::uint8_t> bytes, const DecodeOptions& options = {});

/// Validates, then encodes. Never returns bytes that decode() would reject.
EncodeResult encode(const Message& message, const EncodeOptions& options = {});

/// The standard's semantic rules (warnings) and the WITH COMPONENTS rules that
/// PER cannot see (errors), without encoding.
Diagnostics validate(const Message& message);

}  // namespace cpm
