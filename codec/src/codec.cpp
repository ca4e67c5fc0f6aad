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
    case Code::AmbiguousDialect: return "ambiguous-dialect";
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

std::string path_member(std::string_view path, std::string_view member) {
  std::string s(path);
  if (!s.empty()) s += '.';
  return s += member;
}

std::string path_element(std::string_view path, std::size_t index) {
  return std::string(path) + '[' + std::to_string(index) + ']';
}

std::string path_join(std::string_view path, std::string_view relative) {
  if (relative.empty()) return std::string(path);
  if (relative.front() == '[') return std::string(path) + std::string(relative);
  return path_member(path, relative);
}

const char* to_string(Cdd c) { return c == Cdd::V2_4_1 ? "2.4.1" : "2.1.1"; }

const char* to_string(CddReading r) {
  switch (r) {
    case CddReading::Either: return "either";
    case CddReading::Cdd3: return "3.1";
    case CddReading::Cdd4: return "4.x";
  }
  return "either";
}

int version_of(const Message& m) { return m.index() == 0 ? 1 : 2; }

namespace {

// One reading of the input; the message it reads into is the caller's (with `error`,
// it holds what was read before the error, which lenient reading shows).
struct Attempt {
  bool complete = false;  // the message was read whole, within its rules
  // Lenient reading: the violations.
  Diagnostics violations;
  std::size_t reach = 0;  // bit where a lenient reading ended (npos: at the end of the input)
  std::optional<Diagnostic> error;
  Diagnostics warnings;
  Diagnostics findings;            // validate()'s, of the message read
  bool breaks_cdd4_rules = false;  // a CDD 3.1 reading breaks a rule that only 4.x has
  bool cdd_sensitive = false;      // a value was read whose bits the other dialect reads otherwise
  CddReading cdd = CddReading::Either;
  bool cdd_ambiguous = false;
};

// `trace` (auto dialect, the CDD 3.1 reading): records what the 4.x probe needs (uper::CddTrace).
template <class T, class F>
Attempt decode_pdu(std::span<const std::uint8_t> bytes, const DecodeOptions& opt, bool ext_bit, bool cdd4,
                   F&& decode_fn, T& msg, bool lenient = false, uper::CddTrace* trace = nullptr) {
  Attempt a;
  uper::Path path;
  path.cdd4 = cdd4;
  uper::DecodeState s;
  // A message of up to 64 KiB is read from a copy with 8 zero octets after it, so that
  // every read, its last ones too, is one 8-octet load (DecodeState::bits). (One buffer
  // per thread, reused; it holds the input until the next reading, the 4.x probe's.)
  static thread_local std::vector<std::uint8_t> padded;
  if (bytes.size() <= 65536) {
    padded.assign(bytes.begin(), bytes.end());
    padded.resize(bytes.size() + 8, 0);
    s.input(padded.data(), bytes.size());
    s.end_bytes = padded.size();
  } else {
    s.input(bytes.data(), bytes.size());
  }
  s.path = &path;
  s.warnings = &a.warnings;
  s.cpm_containers_ext_bit = ext_bit;
  s.cdd4 = cdd4;
  s.cdd_sensitive = &a.cdd_sensitive;
  s.max_elements = opt.max_elements;
  if (lenient) s.violations = &a.violations;
  if (trace) {
    s.trace = trace;
    s.trace_opens = true;
    trace->cpm_containers_ext_bit = ext_bit;
    trace->max_elements = opt.max_elements;
  }
  // The semantic rules, checked on each value as it is read (validate()'s findings, in
  // its order), into a.findings. A reading that breaks a rule only CDD 4.x has sets
  // breaks_cdd4_rules (not in lenient reading, which never chooses a dialect).
  std::vector<std::uint32_t> keys;
  detail::rules::Sink sink{a.findings, &keys};
  auto rules = [&] {
    if constexpr (std::is_same_v<T, v2::CollectivePerceptionMessage>)
      return detail::rules::V2Rules{sink, cdd4, lenient ? nullptr : &a.breaks_cdd4_rules};
    else
      return detail::rules::V1Rules{sink};
  }();
  s.rules = &rules;
  try {
    decode_fn(s, msg);
    std::size_t rest = s.nbits - s.pos;
    a.reach = rest >= 8 ? s.pos : Diagnostic::npos;
    if (rest >= 8) {
      std::string text = std::to_string(rest / 8) + " octet(s) after the end of the PDU (" +
                         std::to_string((s.pos + 7) / 8) + " octet(s))";
      if (!lenient) s.fail(Code::TrailingData, std::move(text));
      a.violations.push_back(
          Diagnostic{Severity::Error, Code::TrailingData, "", std::move(text), s.pos, "no octets after the PDU"});
    } else if (rest > 0 && s.bits(static_cast<unsigned>(rest)) != 0) {
      s.warn(Code::NonCanonical, "non-zero padding bits after the end of the PDU");
    }
    a.complete = true;
  } catch (uper::CodecFailure& f) {
    a.error = std::move(f.diag);
    a.reach = a.error->bit_offset;
    if (!lenient) a.warnings.clear();
  }
  if (a.complete) {
    rules.sink.key = 0;
    detail::rules::check_message(msg, rules.sink);
    rules.sink.sort();
  } else {
    a.findings.clear();  // (the rules of a part read: not the message's)
    a.breaks_cdd4_rules = false;
  }
  if (a.complete && lenient) {
    // The WITH COMPONENTS rules broken are violations too; the rest are warnings.
    for (auto& d : a.findings) {
      if (d.severity == Severity::Error) {
        d.rule = "WITH COMPONENTS";
        a.violations.push_back(std::move(d));
      } else {
        a.warnings.push_back(std::move(d));
      }
    }
    a.findings.clear();
  } else if (a.complete) {
    // A reading that breaks a rule PER cannot see (WITH COMPONENTS) is no complete reading:
    // that matters when choosing between dialects.
    auto bad =
        std::find_if(a.findings.begin(), a.findings.end(), [](auto& d) { return d.severity == Severity::Error; });
    if (bad != a.findings.end()) {
      a.error = *bad;
      a.complete = false;
      a.warnings.clear();
      a.findings.clear();
    }
  }
  return a;
}

bool got_further(const Attempt& b, const Attempt& a) {
  return b.error && a.error && b.error->bit_offset != Diagnostic::npos && a.error->bit_offset != Diagnostic::npos &&
         b.error->bit_offset > a.error->bit_offset;
}

// One cpmContainers form, in the given dialect or both (auto), read into `into`.
template <class Run>
Attempt decode_v2_dialects(const DecodeOptions& options, v2::CollectivePerceptionMessage& into, Run&& run) {
  if (options.cdd) {
    bool cdd4 = *options.cdd == Cdd::V2_4_1;
    Attempt a = run(cdd4, nullptr, into);
    a.cdd = cdd4 ? CddReading::Cdd4 : CddReading::Cdd3;
    return a;
  }
  // CDD 3.1 first: it is what the TS imports. Until a dialect-dependent value
  // is read the bits mean the same in both, so a message without one (or one
  // that fails before reaching one) is decoded once. (One trace per thread,
  // reused: its lists keep their capacity.)
  static thread_local uper::CddTrace trace;
  trace.clear();
  Attempt a3 = run(false, &trace, into);  // (every path returns a3: no move on return)
  if (!a3.cdd_sensitive) {
    if (a3.complete && a3.breaks_cdd4_rules) a3.cdd = CddReading::Cdd3;  // e.g. one vertical opening angle
    return a3;
  }
  // A complete 3.1 reading whose sensitive values were all read inside cpmContainers:
  // the 4.x reading differs only in those containers, so first check, cheaply, whether
  // it decodes there (uper::probe_cdd4). If not, the 3.1 reading is the one, as below.
  if (a3.complete && trace.reads_in_opens == trace.sensitive_reads && !uper::probe_cdd4(trace)) {
    a3.cdd = CddReading::Cdd3;
    return a3;
  }
  v2::CollectivePerceptionMessage other{};
  Attempt a4 = run(true, nullptr, other);
  if (!a4.complete) {
    if (a3.complete || !got_further(a4, a3)) {
      a3.cdd = CddReading::Cdd3;
      return a3;
    }
    a3 = std::move(a4);
    a3.cdd = CddReading::Cdd4;
    return a3;
  }
  if (!a3.complete) {
    into = std::move(other);
    a3 = std::move(a4);
    a3.cdd = CddReading::Cdd4;
    return a3;
  }
  // A reading that needs non-canonical bits (non-zero padding, a non-minimal length:
  // what X.691 says an encoder shall not send) loses to one that does not.
  auto canonical = [](const Attempt& a) {
    return std::none_of(a.warnings.begin(), a.warnings.end(), [](auto& w) { return w.code == Code::NonCanonical; });
  };
  if (canonical(a3) != canonical(a4)) {
    if (canonical(a3)) {
      a3.cdd = CddReading::Cdd3;
      return a3;
    }
    into = std::move(other);
    a3 = std::move(a4);
    a3.cdd = CddReading::Cdd4;
    return a3;
  }
  auto diff = detail::first_difference_v2(into, other);
  if (!diff) return a3;  // the same values in both: Either
  a3.cdd = CddReading::Cdd3;
  a3.cdd_ambiguous = true;
  a3.warnings.push_back(Diagnostic{
      Severity::Warning, Code::AmbiguousDialect, diff->path,
      "the message decodes completely in both CDD dialects, to different values: CDD 3.1 (TS 102 894-2 V2.1.1) reads " +
          diff->a + ", CDD 4.x (V2.2.1-V2.4.1) reads " + diff->b +
          "; read as CDD 3.1, the dialect TS 103 324 "
          "imports (give the dialect to choose)",
      Diagnostic::npos});
  return a3;
}

Diagnostic message_error(Code code, std::string path, std::string msg) {
  return Diagnostic{Severity::Error, code, std::move(path), std::move(msg), Diagnostic::npos};
}

}  // namespace

Diagnostics validate(const Message& message, Cdd cdd) {
  Diagnostics out;
  if (auto* m1 = std::get_if<v1::CPM>(&message))
    detail::validate_v1(*m1, out);
  else
    detail::validate_v2(std::get<v2::CollectivePerceptionMessage>(message), out, cdd == Cdd::V2_4_1);
  return out;
}

DecodeStatus decode(std::span<const std::uint8_t> bytes, Message& into, const DecodeOptions& options) {
  DecodeStatus r;
  if (bytes.empty()) {
    r.error = message_error(Code::Truncated, "header.protocolVersion", "empty input");
    return r;
  }
  int version = bytes[0];  // protocolVersion is the first 8 bits in both versions
  if (version != 1 && version != 2) {
    r.error = message_error(
        Code::UnsupportedVersion, "header.protocolVersion",
        "protocolVersion " + std::to_string(version) + " is neither 1 (ETSI TR 103 562) nor 2 (ETSI TS 103 324)");
    r.error->bit_offset = 0;
    return r;
  }
  auto v1_reading = [&] {
    auto& m = into.index() == 0 ? std::get<0>(into) : into.emplace<0>();
    return decode_pdu(
        bytes, options, false, false, [](auto& s, v1::CPM& m) { detail::decode_v1(s, m); }, m);
  };
  auto v2_reading = [&] {
    auto& m = into.index() == 1 ? std::get<1>(into) : into.emplace<1>();
    auto run = [&](CpmContainersLength f) {
      return decode_v2_dialects(
          options, m, [&](bool cdd4, uper::CddTrace* trace, v2::CollectivePerceptionMessage& target) {
            return decode_pdu(
                bytes, options, f == CpmContainersLength::WithExtensionBit, cdd4,
                [](auto& s, v2::CollectivePerceptionMessage& m) { detail::decode_v2(s, m); }, target, false, trace);
          });
    };
    // (every path returns `first`: no move on return)
    const auto form = options.cpm_containers_length.value_or(CpmContainersLength::WithoutExtensionBit);
    Attempt first = run(form);
    if (first.complete) {
      r.cpm_containers_length = form;
      return first;
    }
    if (options.cpm_containers_length) return first;
    Attempt second = run(CpmContainersLength::WithExtensionBit);
    if (second.complete) {
      r.cpm_containers_length = CpmContainersLength::WithExtensionBit;
      first = std::move(second);
    } else if (got_further(second, first)) {
      first = std::move(second);  // report the reading that got further
    }
    return first;
  };
  // (one Attempt, made where it is returned: no default one moved over)
  Attempt a = version == 1 ? v1_reading() : v2_reading();
  if (!a.complete) {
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
  if (!detail::apply_findings(r, std::move(a.findings), options.strict)) {
    r.warnings.clear();
    r.cpm_containers_length.reset();
    return r;
  }
  if (version == 2) {
    r.cdd = a.cdd;
    r.cdd_ambiguous = a.cdd_ambiguous;
  }
  return r;
}

DecodeResult decode(std::span<const std::uint8_t> bytes, const DecodeOptions& options) {
  Message m;
  DecodeStatus st = decode(bytes, m, options);
  DecodeResult r;
  r.error = std::move(st.error);
  r.warnings = std::move(st.warnings);
  r.cpm_containers_length = st.cpm_containers_length;
  r.cdd = st.cdd;
  r.cdd_ambiguous = st.cdd_ambiguous;
  if (!r.error) r.message = std::move(m);
  return r;
}

LenientResult decode_lenient(std::span<const std::uint8_t> bytes, const DecodeOptions& options) {
  LenientResult out;
  DecodeOptions opt = options;
  opt.strict = false;
  DecodeResult r = decode(bytes, opt);
  if (r.message) {
    out.message = std::move(r.message);
    out.warnings = std::move(r.warnings);
    out.cpm_containers_length = r.cpm_containers_length;
    out.cdd = r.cdd;
    return out;
  }
  if (bytes.empty() || (bytes[0] != 1 && bytes[0] != 2)) {
    out.stopped = std::move(r.error);
    return out;
  }
  struct Reading {
    Attempt a;
    Message m;
    std::optional<CpmContainersLength> form;
    std::optional<CddReading> cdd;
  };
  std::vector<Reading> readings;
  if (bytes[0] == 1) {
    v1::CPM m{};
    Attempt a = decode_pdu(
        bytes, opt, false, false, [](auto& s, v1::CPM& m) { detail::decode_v1(s, m); }, m, true);
    readings.push_back({std::move(a), std::move(m), std::nullopt, std::nullopt});
  } else {
    std::vector<CpmContainersLength> forms{CpmContainersLength::WithoutExtensionBit,
                                           CpmContainersLength::WithExtensionBit};
    if (opt.cpm_containers_length) forms = {*opt.cpm_containers_length};
    std::vector<Cdd> dialects{Cdd::V2_1_1, Cdd::V2_4_1};
    if (opt.cdd) dialects = {*opt.cdd};
    for (auto f : forms)
      for (auto c : dialects) {
        const bool cdd4 = c == Cdd::V2_4_1;
        v2::CollectivePerceptionMessage m{};
        Attempt a = decode_pdu(
            bytes, opt, f == CpmContainersLength::WithExtensionBit, cdd4,
            [](auto& s, v2::CollectivePerceptionMessage& m) { detail::decode_v2(s, m); }, m, true);
        // A reading with no value that the dialects read otherwise is the same in both.
        if (!opt.cdd && cdd4 && !a.cdd_sensitive) continue;
        CddReading reading = !a.cdd_sensitive && !opt.cdd ? CddReading::Either
                             : cdd4                       ? CddReading::Cdd4
                                                          : CddReading::Cdd3;
        readings.push_back({std::move(a), std::move(m), f, reading});
      }
  }
  // The reading that gets furthest (to the end of the input: complete and no octets
  // after it), then the one with the fewest violations.
  Reading* best = &readings.front();
  for (auto& x : readings) {
    if (x.a.reach > best->a.reach || (x.a.reach == best->a.reach && x.a.violations.size() < best->a.violations.size()))
      best = &x;
  }
  Attempt& a = best->a;
  out.message = std::move(best->m);
  if (!a.complete) out.stopped = std::move(a.error);
  out.violations = std::move(a.violations);
  out.warnings = std::move(a.warnings);
  out.cpm_containers_length = best->form;
  out.cdd = best->cdd;
  return out;
}

namespace {
// PER encoding into `out` (its capacity reused), without validate().
std::optional<Diagnostic> encode_into(const Message& message, const EncodeOptions& options, bool unchecked,
                                      Bytes& out) {
  uper::Path path;
  uper::EncodeState s;
  s.path = &path;
  s.unchecked = unchecked;
  s.cpm_containers_ext_bit = options.cpm_containers_length == CpmContainersLength::WithExtensionBit;
  s.cdd4 = options.cdd == Cdd::V2_4_1 && version_of(message) == 2;
  path.cdd4 = s.cdd4;
  s.out.swap(out);
  s.begin();
  try {
    if (auto* m1 = std::get_if<v1::CPM>(&message))
      detail::encode_v1(s, *m1);
    else
      detail::encode_v2(s, std::get<v2::CollectivePerceptionMessage>(message));
  } catch (uper::CodecFailure& f) {
    s.out.clear();
    s.out.swap(out);
    return std::move(f.diag);
  }
  s.finish();
  s.out.swap(out);
  return std::nullopt;
}
}  // namespace

EncodeStatus encode(const Message& message, Bytes& out, const EncodeOptions& options) {
  EncodeStatus r;
  Diagnostics findings;
  if (auto* m1 = std::get_if<v1::CPM>(&message))
    detail::validate_v1(*m1, findings);
  else
    detail::validate_v2(std::get<v2::CollectivePerceptionMessage>(message), findings, options.cdd == Cdd::V2_4_1);
  if (!detail::apply_findings(r, std::move(findings), options.strict)) {
    r.warnings.clear();
    out.clear();
    return r;
  }
  r.error = encode_into(message, options, false, out);
  if (r.error) r.warnings.clear();
  return r;
}

EncodeResult encode(const Message& message, const EncodeOptions& options) {
  Bytes out;
  EncodeStatus st = encode(message, out, options);
  EncodeResult r;
  r.error = std::move(st.error);
  r.warnings = std::move(st.warnings);
  if (!r.error) r.bytes = std::move(out);
  return r;
}

EncodeResult detail::encode_unvalidated(const Message& message, const EncodeOptions& options, bool unchecked) {
  EncodeResult r;
  Bytes out;
  r.error = encode_into(message, options, unchecked, out);
  if (!r.error) r.bytes = std::move(out);
  return r;
}

}  // namespace cpm
