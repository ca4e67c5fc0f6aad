// The public decode/encode: version detection, the v2 cpmContainers form,
// trailing data and padding, semantic rules, strictness.
#include <algorithm>

#include "internal.hpp"

namespace cpm {

const char* to_string(Code c) {
  switch (c) {
    case Code::Truncated: return "truncated";
    case Code::TrailingData: return "trailing-data";
    case Code::ConstraintViolation: return "constraint-violation";
    case Code::InvalidEncoding: return "invalid-encoding";
    case Code::UnsupportedVersion: return "unsupported-version";
    case Code::LimitExceeded: return "limit-exceeded";
    case Code::NonCanonical: return "non-canonical";
    case Code::SemanticRule: return "semantic-rule";
    case Code::MismatchedOpenType: return "mismatched-open-type";
  }
  return "unknown";
}

const char* to_string(CpmContainersLength f) {
  return f == CpmContainersLength::WithExtensionBit ? "with-extension-bit" : "without-extension-bit";
}

std::string Diagnostic::to_string() const {
  std::string s = severity == Severity::Error ? "error: " : "warning: ";
  s += path.empty() ? "<message>" : path;
  s += ": ";
  s += message;
  s += " [";
  s += cpm::to_string(code);
  if (bit_offset != npos) s += ", bit " + std::to_string(bit_offset);
  s += "]";
  return s;
}

int version_of(const Message& m) { return m.index() == 0 ? 1 : 2; }

namespace {

struct Attempt {
  std::optional<Message> message;
  std::optional<Diagnostic> error;
  Diagnostics warnings;
};

template <class T, class F>
Attempt decode_pdu(std::span<const std::uint8_t> bytes, const DecodeOptions& opt, bool ext_bit, F&& decode_fn) {
  Attempt a;
  uper::Path path;
  uper::DecodeState s;
  s.data = bytes.data();
  s.nbits = bytes.size() * 8;
  s.path = &path;
  s.warnings = &a.warnings;
  s.cpm_containers_ext_bit = ext_bit;
  s.max_elements = opt.max_elements;
  try {
    T msg{};
    decode_fn(s, msg);
    std::size_t rest = s.nbits - s.pos;
    if (rest >= 8)
      s.fail(Code::TrailingData, std::to_string(rest / 8) + " octet(s) after the end of the PDU (" +
                                     std::to_string((s.pos + 7) / 8) + " octet(s))");
    if (rest > 0 && s.bits(static_cast<unsigned>(rest)) != 0)
      s.warn(Code::NonCanonical, "non-zero padding bits after the end of the PDU");
    a.message = std::move(msg);
  } catch (uper::CodecFailure& f) {
    a.error = std::move(f.diag);
    a.warnings.clear();
  }
  return a;
}

Diagnostic message_error(Code code, std::string path, std::string msg) {
  return Diagnostic{Severity::Error, code, std::move(path), std::move(msg), Diagnostic::npos};
}

}  // namespace

Diagnostics validate(const Message& message) {
  Diagnostics out;
  if (auto* m1 = std::get_if<v1::CPM>(&message))
    detail::validate_v1(*m1, out);
  else
    detail::validate_v2(std::get<v2::CollectivePerceptionMessage>(message), out);
  return out;
}

DecodeResult decode(std::span<const std::uint8_t> bytes, const DecodeOptions& options) {
  DecodeResult r;
  if (bytes.empty()) {
    r.error = message_error(Code::Truncated, "header.protocolVersion", "empty input");
    return r;
  }
  Attempt a;
  int version = bytes[0];  // protocolVersion is the first 8 bits in both versions
  if (version == 1) {
    a = decode_pdu<v1::CPM>(bytes, options, false, [](auto& s, v1::CPM& m) { detail::decode_v1(s, m); });
  } else if (version == 2) {
    auto run = [&](CpmContainersLength f) {
      return decode_pdu<v2::CollectivePerceptionMessage>(
          bytes, options, f == CpmContainersLength::WithExtensionBit,
          [](auto& s, v2::CollectivePerceptionMessage& m) { detail::decode_v2(s, m); });
    };
    if (options.cpm_containers_length) {
      a = run(*options.cpm_containers_length);
      if (a.message) r.cpm_containers_length = options.cpm_containers_length;
    } else {
      a = run(CpmContainersLength::WithoutExtensionBit);
      if (a.message) {
        r.cpm_containers_length = CpmContainersLength::WithoutExtensionBit;
      } else {
        Attempt b = run(CpmContainersLength::WithExtensionBit);
        if (b.message) {
          a = std::move(b);
          r.cpm_containers_length = CpmContainersLength::WithExtensionBit;
        } else if (b.error && a.error && b.error->bit_offset != Diagnostic::npos &&
                   a.error->bit_offset != Diagnostic::npos && b.error->bit_offset > a.error->bit_offset) {
          a = std::move(b);  // report the reading that got further
        }
      }
    }
  } else {
    r.error = message_error(Code::UnsupportedVersion, "header.protocolVersion",
                            "protocolVersion " + std::to_string(version) +
                                " is neither 1 (ETSI TR 103 562) nor 2 (ETSI TS 103 324)");
    r.error->bit_offset = 0;
    return r;
  }
  if (!a.message) {
    r.error = std::move(a.error);
    r.cpm_containers_length.reset();
    return r;
  }
  r.warnings = std::move(a.warnings);
  if (options.strict && !r.warnings.empty()) {
    r.error = r.warnings.front();
    r.error->severity = Severity::Error;
    r.warnings.clear();
    r.cpm_containers_length.reset();
    return r;
  }
  if (!detail::apply_findings(r, validate(*a.message), options.strict)) {
    r.warnings.clear();
    r.cpm_containers_length.reset();
    return r;
  }
  r.message = std::move(a.message);
  return r;
}

EncodeResult encode(const Message& message, const EncodeOptions& options) {
  EncodeResult r;
  if (!detail::apply_findings(r, validate(message), options.strict)) {
    r.warnings.clear();
    return r;
  }
  uper::Path path;
  uper::EncodeState s;
  s.path = &path;
  s.cpm_containers_ext_bit = options.cpm_containers_length == CpmContainersLength::WithExtensionBit;
  s.out.reserve(256);
  try {
    if (auto* m1 = std::get_if<v1::CPM>(&message))
      detail::encode_v1(s, *m1);
    else
      detail::encode_v2(s, std::get<v2::CollectivePerceptionMessage>(message));
  } catch (uper::CodecFailure& f) {
    r.error = std::move(f.diag);
    r.warnings.clear();
    return r;
  }
  r.bytes = s.complete();
  return r;
}

}  // namespace cpm
