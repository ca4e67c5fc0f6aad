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

/// The Common Data Dictionary edition a v2 message's CDD types come from
/// (CDD-EDITIONS.md). TS 103 324 V2.1.1 imports CDD 3.1 (TS 102 894-2 V2.1.1);
/// vanetza, Artery and Wireshark >= 4.4 compile the same modules against CDD 4.x
/// (V2.2.1 ... V2.4.1, which give the CPM the same bits). Five types differ on the
/// wire (the VRU sub-profiles, the correlation-matrix column count) and a few
/// member names differ; one v2 model holds both.
enum class Cdd {
  V2_1_1,  ///< CDD 3.1: what TS 103 324 V2.1.1 imports; the encoding default
  V2_4_1,  ///< CDD 4.x: reads and writes every 4.x edition (V2.2.1 to V2.4.1)
};
/// "2.1.1" / "2.4.1" (the values of the tools' --cdd).
const char* to_string(Cdd c);

/// The dialect a decoded v2 message was read in.
enum class CddReading {
  Either,  ///< no value whose bits the dialects read differently: the same message in both
  Cdd3,    ///< CDD 3.1
  Cdd4,    ///< CDD 4.x
};
/// "either" / "3.1" / "4.x".
const char* to_string(CddReading r);
/// The dialect whose names print a message read so (Either: CDD 3.1's).
inline Cdd names_of(CddReading r) { return r == CddReading::Cdd4 ? Cdd::V2_4_1 : Cdd::V2_1_1; }

struct DecodeOptions {
  /// Which cpmContainers forms to accept. nullopt: both; the one that decodes
  /// the whole input wins (without-extension-bit first).
  std::optional<CpmContainersLength> cpm_containers_length;
  /// v2: the CDD dialect. nullopt (auto): a message that decodes completely in
  /// only one dialect is read in that one (complete: without error, within the
  /// WITH COMPONENTS rules, and canonical, i.e. zero padding and minimal lengths,
  /// when the other reading is not); one that decodes in both to
  /// different values is read in CDD 3.1 with an ambiguous-dialect warning that
  /// names the first differing field and both readings (an error with `strict`).
  /// A message without dialect-dependent values is decoded once.
  std::optional<Cdd> cdd;
  /// Make every warning an error.
  bool strict = false;
  /// Cap on the elements of any one SEQUENCE OF (their size constraints allow
  /// more only through extension).
  std::size_t max_elements = 4096;
};

struct EncodeOptions {
  CpmContainersLength cpm_containers_length = CpmContainersLength::WithoutExtensionBit;
  /// v2: the dialect to write; a value that CDD 3.1 cannot hold (e.g. the 4.x
  /// bicyclist `roadbike`) is an error naming the field.
  Cdd cdd = Cdd::V2_1_1;
  /// Refuse messages with warnings (semantic rules), not only errors.
  bool strict = false;
};

struct DecodeResult {
  std::optional<Message> message;  ///< set exactly when `error` is not
  std::optional<Diagnostic> error;
  Diagnostics warnings;
  /// v2 only: the cpmContainers form the input used.
  std::optional<CpmContainersLength> cpm_containers_length;
  /// v2 only: the CDD dialect it was read in.
  std::optional<CddReading> cdd;
  /// v2, auto dialect: it decodes completely in both dialects to different
  /// values (`cdd` is then Cdd3, and a warning names the difference).
  bool cdd_ambiguous = false;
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

/// What the reusing decode() says of one CPM (the message is the caller's).
struct DecodeStatus {
  std::optional<Diagnostic> error;
  Diagnostics warnings;
  std::optional<CpmContainersLength> cpm_containers_length;
  std::optional<CddReading> cdd;
  bool cdd_ambiguous = false;
  explicit operator bool() const { return !error.has_value(); }
};

/// decode() into a message that already exists, reusing its storage: the
/// SEQUENCE OFs, strings and optional members keep their capacity, so decoding
/// a stream of messages of similar shape makes no heap allocation per call once
/// the first ones have sized it. On success `into` holds the message (what it
/// held before does not matter); on error it holds some valid but unspecified
/// message.
DecodeStatus decode(std::span<const std::uint8_t> bytes, Message& into, const DecodeOptions& options = {});

/// What decode_lenient() read of a CPM that may break its constraints.
struct LenientResult {
  /// What was read: the whole message, or (with `stopped`) what was read before
  /// the structure was lost; its members from that point on hold no data (the
  /// writers given this result leave them out). Unset only when nothing was read
  /// (an empty input, an unknown protocolVersion).
  std::optional<Message> message;
  /// Where reading stopped because the bits no longer fix the structure
  /// (truncation, a CHOICE index without an alternative, a zero-length integer).
  std::optional<Diagnostic> stopped;
  /// Every constraint the message breaks, in the order read, each with its path,
  /// bit offset and `rule`: values outside their range (kept as the bits give
  /// them, an ENUMERATED index as outside_root_enumerator()), sizes outside their
  /// bounds, WITH COMPONENTS rules, octets after the PDU. Empty: valid.
  Diagnostics violations;
  /// Non-canonical encodings and semantic findings, as decode() gives them.
  Diagnostics warnings;
  std::optional<CpmContainersLength> cpm_containers_length;
  std::optional<CddReading> cdd;
  /// Read as decode() reads it: no violation, nothing lost.
  bool valid() const { return message && !stopped && violations.empty(); }
};

/// Reads a CPM the way an interop engineer needs to see a broken one: past every
/// constraint violation whose bits still fix the value, stopping only where the
/// structure is lost. A message that decode() accepts reads the same (`strict`
/// is not applied). Otherwise, of the cpmContainers forms and CDD dialects the
/// options leave open, the reading that gets furthest with the fewest
/// violations is kept (the default form and CDD 3.1 first on a tie).
LenientResult decode_lenient(std::span<const std::uint8_t> bytes, const DecodeOptions& options = {});

/// Validates, then encodes. Never returns bytes that decode() would reject.
EncodeResult encode(const Message& message, const EncodeOptions& options = {});

/// What the reusing encode() says (the bytes are the caller's).
struct EncodeStatus {
  std::optional<Diagnostic> error;
  Diagnostics warnings;
  explicit operator bool() const { return !error.has_value(); }
};

/// encode() into a buffer that already exists, reusing its capacity: `out` is
/// replaced by the encoding (emptied on error). In steady state no heap allocation.
EncodeStatus encode(const Message& message, Bytes& out, const EncodeOptions& options = {});

/// The standard's semantic rules (warnings) and the WITH COMPONENTS rules that
/// PER cannot see (errors), without encoding; for v2 those of the given dialect,
/// whose names the paths use.
Diagnostics validate(const Message& message, Cdd cdd = Cdd::V2_1_1);

}  // namespace cpm
