// Generic X.691 unaligned PER over the generated compile-time schema.
// One implementation for every type of both CPM versions: the schema says what
// each type is (cpm/schema_support.hpp), this file says how PER encodes it.
// Internal header: failures are thrown as CodecFailure and turned into a
// Diagnostic at the API boundary (codec.cpp), so nothing half-built escapes.
#pragma once
#include <algorithm>
#include <bit>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <optional>
#include <string>
#include <string_view>
#include <tuple>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

#include "cpm/diagnostic.hpp"
#include "cpm/model_support.hpp"
#include "cpm/schema_support.hpp"

namespace cpm::uper {

using schema::Kind;
using schema::Presence;
using schema::Range;

// ------------------------------------------------------------------ paths
// The field path of the value being read or written, kept as a fixed-depth inline
// stack: a push is a store or two and an increment, and the text is only made when a
// diagnostic needs it (str()). The schema's nesting is far below kDepth; deeper levels
// are counted, not stored, and show as "..." (no schema here reaches them).
class Path {
 public:
  Path() = default;
  Path(const Path& o) : cdd4(o.cdd4), n_(o.n_) { std::copy_n(o.segs_, std::min(n_, kDepth), segs_); }
  Path& operator=(const Path& o) {
    cdd4 = o.cdd4;
    n_ = o.n_;
    std::copy_n(o.segs_, std::min(n_, kDepth), segs_);
    return *this;
  }
  /// Member names in the CDD 4.x dialect's identifiers (schema::name_in).
  bool cdd4 = false;
  template <class M>
  const char* name() const {
    return schema::name_in<M>(cdd4);
  }
  void push(const char* name) {
    if (n_ < kDepth) [[likely]]
      segs_[n_].name = name;
    ++n_;
  }
  void push(std::size_t index) {
    if (n_ < kDepth) [[likely]]
      segs_[n_] = {nullptr, index};
    ++n_;
  }
  void pop() { --n_; }
  std::size_t depth() const { return n_; }
  // (as path_member / path_element spell it, appended to one string: the lenient writers ask
  // for the path of every member they print)
  std::string str() const {
    std::string s;
    s.reserve(64);
    for (std::size_t i = 0; i < std::min(n_, kDepth); ++i) {
      if (segs_[i].name) {
        if (!s.empty()) s += '.';
        s += segs_[i].name;
      } else {
        char digits[24];
        const auto end = std::to_chars(digits, digits + sizeof digits, segs_[i].index).ptr;
        s += '[';
        s.append(digits, end);
        s += ']';
      }
    }
    if (n_ > kDepth) s += s.empty() ? "..." : "....";
    return s;
  }
  /// Whether str() would be `p`, without making it.
  bool spells(std::string_view p) const {
    std::size_t at = 0;
    auto eat = [&](std::string_view t) {
      if (p.substr(at, t.size()) != t) return false;
      at += t.size();
      return true;
    };
    for (std::size_t i = 0; i < std::min(n_, kDepth); ++i) {
      if (segs_[i].name) {
        if ((at != 0 && !eat(".")) || !eat(segs_[i].name)) return false;
      } else {
        char digits[24];
        const auto end = std::to_chars(digits, digits + sizeof digits, segs_[i].index).ptr;
        if (!eat("[") || !eat({digits, static_cast<std::size_t>(end - digits)}) || !eat("]")) return false;
      }
    }
    if (n_ > kDepth && !eat(at != 0 ? "...." : "...")) return false;
    return at == p.size();
  }

 private:
  static constexpr std::size_t kDepth = 48;
  struct Seg {
    const char* name;
    std::size_t index;
  };
  std::size_t n_ = 0;
  Seg segs_[kDepth];
};

struct PathGuard {
  Path& p;
  template <class T>
  PathGuard(Path& path, T seg) : p(path) {
    p.push(seg);
  }
  ~PathGuard() { p.pop(); }
};

struct CodecFailure {
  Diagnostic diag;
};

// ------------------------------------------------------------------ helpers
constexpr unsigned bits_for_range(unsigned long long range_minus_one) {
  return range_minus_one == 0 ? 0u : static_cast<unsigned>(std::bit_width(range_minus_one));
}
constexpr unsigned long long span_of(const Range& r) {
  return static_cast<unsigned long long>(r.upper) - static_cast<unsigned long long>(r.lower);
}
inline std::string range_text(const Range& r) {
  std::string t = "(";
  if (r.constrained)
    t += std::to_string(r.lower) + ".." + std::to_string(r.upper);
  else if (r.semi)
    t += std::to_string(r.lower) + "..MAX";
  else
    t += "MIN..MAX";
  if (r.extensible) t += ", ...";
  return t + ")";
}

template <std::size_t I, class L>
struct At;
template <std::size_t I, class... T>
struct At<I, schema::List<T...>> {
  using type = std::tuple_element_t<I, std::tuple<T...>>;
};

// Calls f(std::integral_constant<size_t, I>) for the I == index (compile-time dispatch on a runtime index).
template <std::size_t N, class F>
void with_index(std::size_t index, F&& f) {
  [&]<std::size_t... I>(std::index_sequence<I...>) {
    ((I == index ? (f(std::integral_constant<std::size_t, I>{}), 0) : 0), ...);
  }
  (std::make_index_sequence<N>{});
}

// ------------------------------------------------------------------ decoder
inline constexpr std::size_t kReserveElements = 16;  // SEQUENCE OF elements reserved ahead of decoding

// Auto CDD dialect (codec.cpp decode_v2_dialects). When the CDD 3.1 reading of a
// v2 message is complete but read a dialect-sensitive value, what matters is
// whether the CDD 4.x reading decodes too. The bits of the open types (the
// cpmContainers) are delimited the same in both dialects, and decoding a type
// from the same bits gives the same result in both until a sensitive value is
// read. So the 3.1 reading records here which open types at the PDU's level read
// a sensitive value (keeping their octets), and for each SEQUENCE OF at the top
// of them (not one inside an element of another) where each of its elements ended
// and whether it read one. The 4.x probe (probe_cdd4) decodes only those open types
// (skim<T>: in probe mode, no value kept), and jumps over each run of elements that
// read none, as long as it reached the run where the 3.1 reading did.
struct CddTrace {
  struct End {
    std::size_t at;  // bit where the element ends
    bool sensitive;  // it read a sensitive value
  };
  struct List {
    const void* type;       // type_tag<element type>
    std::size_t start;      // bit position of its first element in the open type's octets
    std::size_t first = 0;  // ends[first, first + count): its first `count` elements (of its first fragment)
    std::size_t count = 0;
  };
  struct Open {
    // The open type's contents: bits [begin, end) of data (the input, read in place; or
    // `owned`, a copy of a fragmented one), all of whose `octets` exist.
    const std::uint8_t* data;
    std::size_t octets, begin, end;
    bool (*probe)(const CddTrace&, const Open&);  // skims them in CDD 4.x: true if they decode
    std::size_t first, last;                      // its lists: lists[first, last)
    Bytes owned;
  };
  std::uint64_t sensitive_reads = 0;  // DecodeState::sensitive() calls, anywhere
  std::uint64_t reads_in_opens = 0;   // those inside the open types in `opens`
  std::vector<List> lists;
  std::vector<End> ends;
  std::vector<Open> opens;
  bool cpm_containers_ext_bit = false;  // the reading's settings, for the probe
  std::size_t max_elements = 4096;
  void clear() {  // (keeps the capacity: one trace serves many readings)
    sensitive_reads = reads_in_opens = 0;
    lists.clear();
    ends.clear();
    opens.clear();
  }
};
template <class T>
inline constexpr char type_tag = 0;

struct DecodeState {
  // Open types are read in place: the state of one reads bits [origin, nbits) of the
  // same `data`, all of whose `end_bytes` octets may be loaded (the fast path of bits()).
  const std::uint8_t* data = nullptr;
  std::size_t nbits = 0;
  std::size_t pos = 0;
  std::size_t origin = 0;     // bit where this state's value starts (its length, for messages)
  std::size_t end_bytes = 0;  // octets of `data` that exist
  std::size_t base = 0;       // bit offset of `data` within the whole input (for messages)
  void input(const std::uint8_t* d, std::size_t octets) {
    data = d;
    end_bytes = octets;
    nbits = octets * 8;
    pos = origin = 0;
  }
  Path* path = nullptr;
  Diagnostics* warnings = nullptr;
  bool cpm_containers_ext_bit = false;
  bool cdd4 = false;  // read v2 in the CDD 4.x dialect
  // Set once a value is read whose bits the other dialect reads otherwise. Shared
  // with the states of open types, so that it survives a failure inside one.
  bool* cdd_sensitive = nullptr;
  void sensitive() const {
    if (cdd_sensitive) *cdd_sensitive = true;
    if (trace) ++trace->sensitive_reads;
  }
  std::size_t max_elements = 4096;
  // Lenient reading (decode_lenient): a value outside its constraint whose bits
  // still fix it is recorded here and kept, instead of failing.
  Diagnostics* violations = nullptr;
  // The semantic rules of the message's version, checked on each value they look at
  // as it is read (DecodeRules; rules_impl.hpp). None: no rules checked.
  void* rules = nullptr;

  // Records a violation of `rule` by the value that starts at bit `at` (of `data`).
  void violation(std::string msg, std::string rule, std::size_t at) const {
    violations->push_back(Diagnostic{Severity::Error, Code::ConstraintViolation, path->str(), std::move(msg), base + at,
                                     std::move(rule)});
  }
  // CddTrace: recorded by the CDD 3.1 reading of auto mode (counts in every state;
  // trace_opens: this state records its open-type members; trace_elements: this
  // state records its SEQUENCE OFs); skip_*: the probe's lists to jump into.
  CddTrace* trace = nullptr;
  bool trace_opens = false;
  bool trace_elements = false;
  const CddTrace::List* skip_begin = nullptr;
  const CddTrace::List* skip_end = nullptr;
  const CddTrace::End* skip_ends = nullptr;
  // Probe mode (skim<D>): a failure does not throw and builds no text. It marks
  // the state failed and ends its input there (nbits = pos), so that every later
  // read fails at once and reads 0; loops stop on `failed`, and skim_open passes
  // the failure to the outer state. Warnings are not kept.
  bool probe = false;
  bool failed = false;

  // `msg`: the text, or a callable that makes it (not made in probe mode, which keeps none).
  template <class Text>
  void fail(Code code, Text&& msg) {
    if (probe) {
      stop();
      return;
    }
    throw CodecFailure{Diagnostic{Severity::Error, code, path->str(), text_of(std::forward<Text>(msg)), base + pos}};
  }
  template <class Text>
  static std::string text_of(Text&& msg) {
    if constexpr (std::is_invocable_v<Text>)
      return msg();
    else
      return std::string(std::forward<Text>(msg));
  }
  void stop() {
    failed = true;
    nbits = pos;
  }
  template <class Text>
  void warn(Code code, Text&& msg) const {
    if (probe) return;
    warnings->push_back(Diagnostic{Severity::Warning, code, path->str(), text_of(std::forward<Text>(msg)), base + pos});
  }
  [[gnu::always_inline]] bool need(std::size_t n) {
    if (nbits - pos >= n) [[likely]]
      return true;
    need_failed(n);
    return false;
  }
  [[gnu::noinline, gnu::cold]] void need_failed(std::size_t n) {
    if (probe) {
      stop();
      return;
    }
    fail(Code::Truncated,
         "input ends after " + std::to_string(nbits - origin) + " bits; " + std::to_string(n) + " more needed here");
  }
  [[gnu::always_inline]] std::uint64_t bits(unsigned n) {
    if (n == 0) return 0;  // (e.g. the preamble of a SEQUENCE without OPTIONALs)
    if (!need(n)) return 0;
    if constexpr (std::endian::native == std::endian::little) {
      // Fast path: one 8-octet load when the value lies inside it and the input has those octets.
      std::size_t at = pos >> 3;
      unsigned skip = pos & 7;
      if (skip + n <= 64 && at + 8 <= end_bytes) [[likely]] {
        std::uint64_t w;
        std::memcpy(&w, data + at, 8);
        w = __builtin_bswap64(w);
        pos += n;
        return (w << skip) >> (64 - n);
      }
    }
    return bits_slow(n);
  }
  [[gnu::noinline]] std::uint64_t bits_slow(unsigned n) {
    if constexpr (std::endian::native == std::endian::little) {
      // Within the last 8 octets: the word that ends with the input, moved up to `at`.
      std::size_t at = pos >> 3;
      unsigned skip = pos & 7;
      if (end_bytes >= 8 && at + 8 > end_bytes && skip + n <= 64) {
        std::uint64_t w;
        std::memcpy(&w, data + end_bytes - 8, 8);
        w = __builtin_bswap64(w) << (8 * (at + 8 - end_bytes));
        pos += n;
        return (w << skip) >> (64 - n);
      }
    }
    std::uint64_t v = 0;
    while (n > 0) {
      std::size_t byte = pos >> 3;
      unsigned off = pos & 7;
      unsigned take = std::min(8u - off, n);
      unsigned chunk = (data[byte] >> (8 - off - take)) & ((1u << take) - 1);
      v = (v << take) | chunk;
      pos += take;
      n -= take;
    }
    return v;
  }
  [[gnu::always_inline]] bool bit() { return bits(1) != 0; }
};

struct Length {
  std::size_t n;
  bool more;  // a fragment of 16K multiples: another length follows
};

// X.691 11.9: unconstrained length determinant (unaligned). Up to 127 (one octet) inline
// (read_length); the longer forms, after the first bit (1), out of line.
[[gnu::noinline]] inline Length read_length_long(DecodeState& s) {
  if (!s.bit()) {
    auto n = static_cast<std::size_t>(s.bits(14));
    if (n < 128) s.warn(Code::NonCanonical, [&] { return "length " + std::to_string(n) + " in the two-octet form"; });
    return {n, false};
  }
  auto m = s.bits(6);
  if (m < 1 || m > 4) {
    s.fail(Code::InvalidEncoding, [&] { return "fragment length multiplier " + std::to_string(m) + " (1..4)"; });
    return {0, false};  // (probe mode)
  }
  return {static_cast<std::size_t>(m) * 16384, true};
}
[[gnu::always_inline]] inline Length read_length(DecodeState& s) {
  if (!s.bit()) [[likely]]
    return {static_cast<std::size_t>(s.bits(7)), false};
  return read_length_long(s);
}

// X.691 11.6: normally small non-negative whole number.
inline std::size_t read_nsnnwn(DecodeState& s) {
  if (!s.bit()) return static_cast<std::size_t>(s.bits(6));
  Length len = read_length(s);
  if (len.more || len.n == 0 || len.n > 8) {
    s.fail(Code::LimitExceeded, [&] { return "normally small number of " + std::to_string(len.n) + " octets"; });
    return 0;  // (probe mode)
  }
  std::uint64_t v = s.bits(static_cast<unsigned>(8 * len.n));
  if (v < 64)
    s.warn(Code::NonCanonical, [&] { return "small number " + std::to_string(v) + " not in the 6-bit form"; });
  if (v > (1u << 20)) {
    s.fail(Code::LimitExceeded, [&] { return "index " + std::to_string(v) + " too large"; });
    return 0;  // (probe mode)
  }
  return static_cast<std::size_t>(v);
}

// What a constrained whole number is. When reading leniently, a value or size
// beyond ub is a violation to record and keep (the bits fix it); an index
// beyond its alternatives (a CHOICE) loses the structure.
enum class Whole { Index, Value, Size };

template <class = void>
long long read_constrained_outside(DecodeState& s, long long lb, long long ub, Whole what, std::uint64_t v, unsigned n);

// (inlined: the bounds are constants at nearly every call, so the range check folds away
// where the bits cannot exceed it)
[[gnu::always_inline]] inline long long read_constrained(DecodeState& s, long long lb, long long ub,
                                                         Whole what = Whole::Index) {
  auto span = static_cast<unsigned long long>(ub) - static_cast<unsigned long long>(lb);
  unsigned n = bits_for_range(span);
  std::uint64_t v = s.bits(n);
  if (v > span) [[unlikely]]
    return read_constrained_outside(s, lb, ub, what, v, n);
  return static_cast<long long>(static_cast<unsigned long long>(lb) + v);
}

// (a template: out of line and cold without an inline function's warning)
template <class>
[[gnu::noinline, gnu::cold]] long long read_constrained_outside(DecodeState& s, long long lb, long long ub, Whole what,
                                                                std::uint64_t v, unsigned n) {
  if (s.probe) {  // (the CDD 4.x probe: no text made, see DecodeState::fail)
    s.pos -= n;
    s.stop();
    return lb;
  }
  {
    std::string bounds = "(" + std::to_string(lb) + ".." + std::to_string(ub) + ")";
    std::string text = std::string(what == Whole::Size ? "size " : "value ") +
                       std::to_string(static_cast<long long>(lb + v)) + " outside " + bounds;
    if (what != Whole::Index && s.violations) {
      s.violation(std::move(text), what == Whole::Size ? "SIZE" + bounds : bounds, s.pos - n);
    } else {
      s.pos -= n;
      s.fail(Code::ConstraintViolation, std::move(text));
      return lb;  // (probe mode: in range, e.g. for an enumerator index)
    }
  }
  return static_cast<long long>(static_cast<unsigned long long>(lb) + v);
}

// Octet-aligned count of a non-negative or 2's complement integer.
inline long long read_octets_integer(DecodeState& s, bool is_signed, long long lb) {
  Length len = read_length(s);
  if (len.more) s.fail(Code::LimitExceeded, "integer longer than 16K octets");
  if (len.n == 0) s.fail(Code::InvalidEncoding, "integer encoded in zero octets");
  if (len.n > 8)
    s.fail(Code::LimitExceeded,
           [&] { return "integer of " + std::to_string(len.n) + " octets (at most 8 supported)"; });
  if (s.failed) return lb;  // (probe mode)
  std::uint64_t raw = s.bits(static_cast<unsigned>(8 * len.n));
  if (len.n > 1) {
    unsigned top9 = static_cast<unsigned>(raw >> (8 * len.n - 9));
    bool redundant = is_signed ? (top9 == 0 || top9 == 0x1ff) : ((top9 >> 1) == 0);
    if (redundant) s.warn(Code::NonCanonical, "integer not in the minimum number of octets");
  }
  if (is_signed) {
    unsigned shift = static_cast<unsigned>(64 - 8 * len.n);
    return shift == 0 ? static_cast<long long>(raw) : (static_cast<long long>(raw << shift) >> shift);
  }
  return static_cast<long long>(static_cast<unsigned long long>(lb) + raw);
}

// A size outside its root (after the extension bit): a length determinant.
[[gnu::noinline]] inline Length read_size_extension(DecodeState& s, const Range& r) {
  Length len = read_length(s);
  if (!len.more && r.contains(static_cast<long long>(len.n)))
    s.warn(Code::NonCanonical, [&] {
      return "size " + std::to_string(len.n) + " inside the root " + range_text(r) + " encoded as an extension";
    });
  return len;
}

// Size of a string / SEQUENCE OF: returns the count, or reads fragments through `more`.
inline Length read_size(DecodeState& s, const Range& r, bool extensible) {
  if (extensible && s.bit()) return read_size_extension(s, r);
  if (r.constrained && r.upper < 65536) {
    if (r.lower == r.upper) return {static_cast<std::size_t>(r.lower), false};
    return {static_cast<std::size_t>(read_constrained(s, r.lower, r.upper, Whole::Size)), false};
  }
  std::size_t at = s.pos;
  Length len = read_length(s);
  if (!len.more && !r.contains(static_cast<long long>(len.n))) {
    if (s.probe) {
      s.stop();
      return {0, false};
    }
    std::string text = "size " + std::to_string(len.n) + " outside " + range_text(r);
    if (!s.violations) {
      s.fail(Code::ConstraintViolation, std::move(text));
      return {0, false};  // (probe mode)
    }
    s.violation(std::move(text), "SIZE" + range_text(r), at);
  }
  return len;
}

// read_size with the constraint known at compile time: a size in a constrained root is
// inlined (one read of the bits the range needs).
template <Range r>
[[gnu::always_inline]] inline Length read_size(DecodeState& s, bool extensible) {
  if constexpr (r.constrained && r.upper < 65536) {
    if (extensible && s.bit()) [[unlikely]]
      return read_size_extension(s, r);
    if constexpr (r.lower == r.upper) return {static_cast<std::size_t>(r.lower), false};
    return {static_cast<std::size_t>(read_constrained(s, r.lower, r.upper, Whole::Size)), false};
  } else {
    return read_size(s, r, extensible);
  }
}
// The size of a SEQUENCE OF D in this reading: its constraint may be the CDD 4.x one,
// its extensibility that of the cpmContainers form (interop_size_split).
template <class D>
[[gnu::always_inline]] inline Length read_list_size(DecodeState& s) {
  if constexpr (schema::HasCdd4<D>) {
    if (s.cdd4) return read_size<D::cdd4::size>(s, D::cdd4::size.extensible);
  }
  bool extensible = D::size.extensible;
  if constexpr (D::interop_size_split) extensible = s.cpm_containers_ext_bit;
  return read_size<D::size>(s, extensible);
}

// Open type / extension addition: a length-prefixed octet string.
inline Bytes read_open(DecodeState& s) {
  Bytes out;
  for (;;) {
    Length len = read_length(s);
    if (!s.need(len.n * 8)) return {};  // (probe mode)
    std::size_t start = out.size();
    out.resize(start + len.n);
    if (len.n == 0) {
      // nothing to copy (memcpy's pointers must not be null, even for 0 bytes)
    } else if ((s.pos & 7) == 0) {
      std::memcpy(out.data() + start, s.data + (s.pos >> 3), len.n);
      s.pos += len.n * 8;
    } else {
      for (std::size_t i = 0; i < len.n; ++i) out[start + i] = static_cast<std::uint8_t>(s.bits(8));
    }
    if (!len.more) break;
  }
  // X.691 11.2: the complete encoding of a value is at least one octet, so an
  // open type (extension addition, unknown alternative or container) is too.
  if (out.empty()) s.fail(Code::InvalidEncoding, "open type of zero octets (at least one is required)");
  return out;
}

// read_open without keeping the octets (probe mode: the same checks, nothing copied).
inline void skip_open(DecodeState& s) {
  std::size_t total = 0;
  for (;;) {
    Length len = read_length(s);
    if (!s.need(len.n * 8)) return;
    s.pos += len.n * 8;
    total += len.n;
    if (!len.more) break;
  }
  if (total == 0) s.fail(Code::InvalidEncoding, "open type of zero octets (at least one is required)");
}

// The semantic rules that look at values of type D (specialized in rules_impl.hpp,
// which the end of this file includes, so that every decode<D> sees them).
template <class D>
struct DecodeRules {
  static constexpr bool active = false;
};

// The width of a leaf: a constrained integer or an enumeration without extension, a
// boolean, NULL; -1 for any other type.
template <class T>
constexpr int leaf_width() {
  if constexpr (T::kind == Kind::Integer) {
    return T::value.constrained && !T::value.extensible ? static_cast<int>(bits_for_range(span_of(T::value))) : -1;
  } else if constexpr (T::kind == Kind::Enumerated) {
    return T::extensible ? -1 : static_cast<int>(bits_for_range(T::root.size() - 1));
  } else if constexpr (T::kind == Kind::Boolean) {
    return 1;
  } else if constexpr (T::kind == Kind::Null) {
    return 0;
  } else {
    return -1;
  }
}
// A flat leaf: a leaf with a value (not NULL) that no rule looks at and that both dialects
// read alike; its width, else -1.
template <class T>
constexpr int flat_leaf_width() {
  if constexpr (schema::HasCdd4<T> || DecodeRules<T>::active || T::kind == Kind::Null) {
    return -1;
  } else {
    return leaf_width<T>();
  }
}
// A flat SEQUENCE: no preamble, no extension, at least two members, only required flat
// leaves, in at most 57 bits. It is read with one load (read_flat); the width, or 0 for
// any other type.
template <class D>
constexpr unsigned flat_width() {
  if constexpr (D::kind != Kind::Sequence) {
    return 0;
  } else if constexpr (D::extensible) {
    return 0;
  } else {
    return []<class... M>(schema::List<M...>) {
      unsigned sum = 0;
      for (int w :
           {(M::presence == Presence::Required && !M::extension ? flat_leaf_width<typename M::type>() : -1)...}) {
        if (w < 0) return 0u;
        sum += static_cast<unsigned>(w);
      }
      return sum <= 57 && sizeof...(M) > 1 ? sum : 0u;
    }(typename D::members{});
  }
}
// A flat leaf (flat_leaf_width) from the top bits of `w`, which it shifts out; false if
// outside its constraint (the value is then overwritten by the reading that follows).
template <class T>
[[gnu::always_inline]] inline bool take_leaf(std::uint64_t& w, typename T::value_type& field) {
  constexpr unsigned n = static_cast<unsigned>(flat_leaf_width<T>());
  std::uint64_t x = 0;
  if constexpr (n > 0) {
    x = w >> (64 - n);
    w <<= n;
  }
  if constexpr (T::kind == Kind::Integer) {
    constexpr auto span = span_of(T::value);
    field = static_cast<long long>(static_cast<unsigned long long>(T::value.lower) + x);
    if constexpr ((span & (span + 1)) != 0) return x <= span;
  } else if constexpr (T::kind == Kind::Enumerated) {
    constexpr std::size_t nroot = T::root.size();
    field = static_cast<typename T::value_type>(T::root[x < nroot ? x : 0].value);
    if constexpr ((nroot & (nroot - 1)) != 0) return x < nroot;
  } else {
    field = x != 0;
  }
  return true;
}
// The input's next 64 bits from bit pos on, when `width` of them are left and the
// octets to load exist.
[[gnu::always_inline]] inline bool load_word(const DecodeState& s, unsigned width, std::uint64_t& w) {
  const std::size_t at = s.pos >> 3;
  if (s.nbits - s.pos < width || at + 8 > s.end_bytes) return false;
  std::memcpy(&w, s.data + at, 8);
  w = __builtin_bswap64(w) << (s.pos & 7);
  return true;
}
// Reads a flat SEQUENCE (flat_width) with one 64-bit load when its bits lie in the
// input and every member is inside its constraint; false otherwise (the position kept), and
// the caller reads it member by member, which makes the diagnostic.
template <class D>
[[gnu::always_inline]] inline bool read_flat(DecodeState& s, typename D::value_type& v) {
  constexpr unsigned width = flat_width<D>();
  std::uint64_t w;
  if (!load_word(s, width, w)) return false;
  const bool ok = [&]<class... M>(schema::List<M...>) {
    return (take_leaf<typename M::type>(w, M::get(v)) && ...);  // (in order)
  }(typename D::members{});
  if (ok) s.pos += width;
  return ok;
}
// A flat leaf or SEQUENCE read without a diagnostic, hence without its path: true, or
// false (nothing read) for the caller to read it the full way.
template <class T>
[[gnu::always_inline]] inline bool read_quietly(DecodeState& s, typename T::value_type& v) {
  if constexpr (flat_leaf_width<T>() >= 0 && flat_leaf_width<T>() <= 57) {
    constexpr unsigned width = static_cast<unsigned>(flat_leaf_width<T>());
    std::uint64_t w;
    if (!load_word(s, width, w) || !take_leaf<T>(w, v)) return false;
    s.pos += width;
    return true;
  } else if constexpr (flat_width<T>() > 0 && !DecodeRules<T>::active) {
    return read_flat<T>(s, v);
  } else {
    return false;
  }
}

template <class D>
void decode(DecodeState& s, typename D::value_type& v);
template <class D>
[[gnu::always_inline]] inline void decode_value(DecodeState& s, typename D::value_type& v);
// A member, alternative or element (after read_quietly): a value of a leaf type (no rules
// on it) is read inline, any other by decode<D>.
template <class D>
[[gnu::always_inline]] inline void decode_part(DecodeState& s, typename D::value_type& v) {
  if constexpr ((D::kind == Kind::Integer || D::kind == Kind::Boolean || D::kind == Kind::Null) &&
                !DecodeRules<D>::active)
    decode_value<D>(s, v);
  else
    decode<D>(s, v);
}

// Decodes `in` (an open type's contents) as type D; `outer` is past them.
template <class D>
void decode_inner(DecodeState& outer, DecodeState& in, typename D::value_type& v) {
  decode<D>(in, v);
  std::size_t rest = in.nbits - in.pos;
  if (rest >= 8)
    in.fail(Code::TrailingData,
            [&] { return std::to_string(rest / 8) + " octet(s) after the value inside its open type"; });
  else if (rest > 0 && in.bits(static_cast<unsigned>(rest)) != 0)
    outer.warn(Code::NonCanonical, "non-zero padding bits at the end of an open type");
}

// Reads an open type's length (a length, then the complete encoding of a value) and
// checks that its octets are there: `in`, a copy of `s` made before the call, then reads
// its contents in place, without a copy of them (or from `owned`, a copy of a fragmented
// one: 64K octets or more are not contiguous), and `s` is past them. False when it
// failed (probe mode).
inline bool open_contents(DecodeState& s, DecodeState& in, Bytes& owned) {
  const std::size_t at = s.pos;
  Length len = read_length(s);
  if (len.more) [[unlikely]] {
    s.pos = at;
    owned = read_open(s);
    if (s.failed) return false;
    in.input(owned.data(), owned.size());
    in.base = s.base + s.pos - owned.size() * 8;
    return true;
  }
  if (!s.need(len.n * 8)) return false;  // (probe mode)
  if (len.n == 0) {
    s.fail(Code::InvalidEncoding, "open type of zero octets (at least one is required)");
    return false;
  }
  in.pos = in.origin = s.pos;
  in.nbits = in.pos + len.n * 8;
  s.pos = in.nbits;
  return true;
}

// Where an open type's contents are: bits [begin, end) of the input, or of `owned`.
struct OpenSpan {
  std::size_t begin = 0, end = 0;
  Bytes owned;
};
// Reads an open type as type D. trace_elements: see CddTrace (only the open types at the PDU's level).
template <class D>
OpenSpan decode_open(DecodeState& s, typename D::value_type& v, bool trace_elements = false) {
  OpenSpan span;
  DecodeState in = s;
  if (!open_contents(s, in, span.owned)) return span;
  in.trace_opens = false;
  in.trace_elements = trace_elements;
  span.begin = in.origin;
  span.end = in.nbits;
  decode_inner<D>(s, in, v);
  return span;
}

// ------------------------------------------------------------------ spare values
// The values that decoding into a reused message takes out of it (an OPTIONAL member
// absent now, the alternative a CHOICE held before, the elements beyond a list's new
// count) are kept, up to 64 per type and thread (enough for the objects of a few
// messages decoded in turn), and given back when a value of the type is needed again.
// So their storage (lists, octets) is not freed and allocated again when members come
// and go between the messages of a stream. (decode<> overwrites every part of a value it
// reads into, as it does in a reused message.)
template <class T>
class Spares {
 public:
  static constexpr bool kept = !std::is_trivially_destructible_v<T>;  // (others own no storage)
  static void keep(T&& v) {
    auto& p = pool();
    if (p.size() < kKeep) p.push_back(std::move(v));
  }
  static T take() {
    auto& p = pool();
    if (p.empty()) return T{};
    T v = std::move(p.back());
    p.pop_back();
    return v;
  }

 private:
  static constexpr std::size_t kKeep = 64;
  static std::vector<T>& pool() {
    static thread_local std::vector<T> p;
    return p;
  }
};
// An OPTIONAL member read present / absent.
template <class T>
[[gnu::noinline]] void engage_spare(std::optional<T>& o) {
  o.emplace(Spares<T>::take());
}
template <class T>
[[gnu::noinline]] void disengage_spare(std::optional<T>& o) {
  Spares<T>::keep(std::move(*o));
  o.reset();
}
template <class T>
[[gnu::always_inline]] inline T& engage(std::optional<T>& o) {
  if (!o) {
    if constexpr (Spares<T>::kept)
      engage_spare(o);
    else
      o.emplace();
  }
  return *o;
}
template <class T>
[[gnu::always_inline]] inline void disengage(std::optional<T>& o) {
  if constexpr (Spares<T>::kept) {
    if (o) disengage_spare(o);
  } else {
    o.reset();
  }
}
// A list cut to its first n elements.
template <class V>
void cut(V& v, std::size_t n) {
  using E = typename V::value_type;
  if constexpr (Spares<E>::kept)
    for (std::size_t i = n; i < v.size(); ++i) Spares<E>::keep(std::move(v[i]));
  v.resize(n);
}
template <std::size_t I, class V>
[[gnu::noinline]] auto& switch_alternative(V& v) {
  if (!v.valueless_by_exception())
    std::visit(
        [](auto& held) {
          using H = std::decay_t<decltype(held)>;
          if constexpr (Spares<H>::kept) Spares<H>::keep(std::move(held));
        },
        v);
  using A = std::variant_alternative_t<I, V>;
  if constexpr (Spares<A>::kept)
    return v.template emplace<I>(Spares<A>::take());
  else
    return v.template emplace<I>();
}
// v = the alternative I of a variant, reusing the one it holds if that is I.
template <std::size_t I, class V>
auto& alternative(V& v) {
  if (v.index() == I) return std::get<I>(v);
  return switch_alternative<I>(v);
}

template <class D>
void skim(DecodeState& s);

// The CDD 4.x probe of one recorded open type (CddTrace::Open::probe): skims it
// (skim<T>, below) as decode_open<T> would decode it.
template <class T>
bool probe_open(const CddTrace& t, const CddTrace::Open& o) {
  Path path;
  DecodeState s;
  s.path = &path;
  s.cdd4 = true;
  s.probe = true;
  s.cpm_containers_ext_bit = t.cpm_containers_ext_bit;
  s.max_elements = t.max_elements;
  s.input(o.data, o.octets);
  s.pos = s.origin = o.begin;
  s.nbits = o.end;
  s.skip_begin = t.lists.data() + o.first;
  s.skip_end = t.lists.data() + o.last;
  s.skip_ends = t.ends.data();
  if (o.begin == o.end) return false;
  skim<T>(s);
  return !s.failed && s.nbits - s.pos < 8;  // (8 or more bits left: trailing octets)
}

// Whether the CDD 4.x reading of a message decodes (PER only, no WITH COMPONENTS
// rules), given the trace of its complete CDD 3.1 reading. Only valid when every
// sensitive value was read inside a recorded open type (reads_in_opens == sensitive_reads).
inline bool probe_cdd4(const CddTrace& t) {
  for (const auto& o : t.opens)
    if (!o.probe(t, o)) return false;
  return true;
}

// Element i of a SEQUENCE OF being read (i <= v.size()): the one already there, whose
// storage is reused (decode<> overwrites every part of a value), or a new one.
template <class V>
[[gnu::noinline]] auto& new_element(V& v) {
  using E = typename V::value_type;
  if constexpr (Spares<E>::kept)
    return v.emplace_back(Spares<E>::take());
  else
    return v.emplace_back();
}
template <class V>
[[gnu::always_inline]] inline auto& element(V& v, std::size_t i) {
  if (i < v.size()) [[likely]]
    return v[i];
  return new_element(v);
}

// The elements of one SEQUENCE OF (fragment) when the state records its lists
// (CddTrace). Only lists of a constructed type are recorded, and only at the top
// of the open type: the elements are decoded without tracing.
template <class E, class V>
void decode_traced_elements(DecodeState& s, V& v, std::size_t start, std::size_t n) {
  constexpr bool constructed = E::kind == Kind::Sequence || E::kind == Kind::SequenceOf || E::kind == Kind::Choice;
  std::size_t list = static_cast<std::size_t>(-1);  // index in s.trace->lists (its first fragment)
  auto& t = *s.trace;
  if constexpr (constructed) {
    if (start == 0) {
      list = t.lists.size();
      if (t.lists.empty()) t.lists.reserve(4);
      t.lists.push_back({&type_tag<E>, s.pos, t.ends.size(), 0});
      t.ends.reserve(t.ends.size() + std::min<std::size_t>(n, 64));
    }
  }
  s.trace_elements = false;
  for (std::size_t i = 0; i < n; ++i) {
    PathGuard g(*s.path, start + i);
    std::uint64_t reads = t.sensitive_reads;
    decode_part<E>(s, element(v, start + i));
    if (list != static_cast<std::size_t>(-1)) {
      t.ends.push_back({s.pos, t.sensitive_reads != reads});
      ++t.lists[list].count;
    }
  }
  s.trace_elements = true;
}

template <class D, class Parent>
void decode_open_member(DecodeState& s, typename D::value_type& v, std::int64_t key) {
  std::size_t index = D::alternatives::size;
  [&]<class... A>(schema::List<A...>) {
    std::size_t i = 0;
    ((index = (index == D::alternatives::size && A::id == key) ? i : index, ++i), ...);
  }(typename D::alternatives{});
  if (index == D::alternatives::size) {
    v = OpaqueValue{read_open(s)};
    return;
  }
  with_index<D::alternatives::size>(index, [&](auto I) {
    using A = typename At<I(), typename D::alternatives>::type;
    if (!s.trace_opens) {
      decode_open<typename A::type>(s, alternative<I()>(v));
      return;
    }
    // CddTrace: keep where an open type that read a sensitive value is, and its elements.
    CddTrace& t = *s.trace;
    std::uint64_t reads = t.sensitive_reads;
    std::size_t first = t.lists.size(), first_end = t.ends.size();
    OpenSpan span = decode_open<typename A::type>(s, alternative<I()>(v), true);
    if (t.sensitive_reads == reads) {
      t.lists.erase(t.lists.begin() + static_cast<std::ptrdiff_t>(first), t.lists.end());  // (inline, unlike resize)
      t.ends.erase(t.ends.begin() + static_cast<std::ptrdiff_t>(first_end), t.ends.end());
    } else {
      t.reads_in_opens += t.sensitive_reads - reads;
      const bool owned = !span.owned.empty();
      t.opens.push_back({owned ? nullptr : s.data, owned ? span.owned.size() : s.end_bytes, span.begin, span.end,
                         &probe_open<typename A::type>, first, t.lists.size(), std::move(span.owned)});
      if (owned) t.opens.back().data = t.opens.back().owned.data();
    }
  });
}

template <class D>
void decode_extensions(DecodeState& s, typename D::value_type& v);

template <class D>
void decode_sequence(DecodeState& s, typename D::value_type& v) {
  if constexpr (flat_width<D>() > 0) {
    if (read_flat<D>(s, v)) [[likely]]
      return;
  }
  bool ext = false;
  if constexpr (D::extensible) ext = s.bit();
  // Preamble: one bit per OPTIONAL/DEFAULT root member.
  std::uint64_t preamble = 0;
  unsigned optional_count = 0;
  [&]<class... M>(schema::List<M...>) {
    ((optional_count += (!M::extension && M::presence != Presence::Required) ? 1 : 0), ...);
  }(typename D::members{});
  if (optional_count > 64) {
    s.fail(Code::LimitExceeded, "more than 64 optional members");
    return;
  }
  preamble = s.bits(optional_count);
  unsigned bit_index = optional_count;
  [&]<class... M>(schema::List<M...>) __attribute__((always_inline)) {
    (
        [&]() __attribute__((always_inline)) {
          if constexpr (!M::extension) {
            using T = typename M::type;
            auto& field = M::get(v);
            if constexpr (M::presence == Presence::Required) {
              if (read_quietly<T>(s, field)) [[likely]]
                return;
              PathGuard g(*s.path, s.path->name<M>());
              if constexpr (T::kind == Kind::OpenType)
                decode_open_member<T, typename D::value_type>(s, field, M::key(v));
              else
                decode_part<T>(s, field);
            } else {
              --bit_index;
              if ((preamble >> bit_index) & 1) {
                engage(field);
                if constexpr (M::presence == Presence::Optional) {
                  if (read_quietly<T>(s, *field)) [[likely]]
                    return;
                }
                PathGuard g(*s.path, s.path->name<M>());
                decode_part<T>(s, *field);
                if constexpr (M::presence == Presence::Default) {
                  if (*field == M::default_value()) s.warn(Code::NonCanonical, "encodes its DEFAULT value explicitly");
                }
              } else {
                disengage(field);
              }
            }
          }
        }(),
        ...);
  }
  (typename D::members{});
  if constexpr (D::extensible) {
    // (a reused value may hold additions of the message read before)
    if (!v.unknown_extensions.empty()) v.unknown_extensions = {};
    if (ext) {
      decode_extensions<D>(s, v);
    } else {
      [&]<class... M>(schema::List<M...>) {
        (
            [&] {
              if constexpr (M::extension) disengage(M::get(v));
            }(),
            ...);
      }(typename D::members{});
    }
  }
}

// Extension additions: a bitmap, then one open type per present addition.
template <class D>
void decode_extensions(DecodeState& s, typename D::value_type& v) {
  std::size_t n;
  if (!s.bit()) {
    n = static_cast<std::size_t>(s.bits(6)) + 1;
  } else {
    Length len = read_length(s);
    if (len.more || len.n == 0) {
      s.fail(Code::LimitExceeded, "extension bitmap length");
      return;
    }
    n = len.n;
  }
  if (!s.need(n)) return;
  // The bitmap is read where it is (no copy).
  const std::size_t map = s.pos;
  s.pos += n;
  auto present = [&](std::size_t i) { return ((s.data[(map + i) >> 3] >> (7 - ((map + i) & 7))) & 1) != 0; };
  bool any = false;
  for (std::size_t i = 0; i < n && !any; ++i) any = present(i);
  if (!any) s.warn(Code::NonCanonical, "extension bit set but no extension addition present");
  std::size_t known = 0;
  [&]<class... M>(schema::List<M...>) { ((known += M::extension ? 1 : 0), ...); }(typename D::members{});
  std::size_t idx = 0;
  [&]<class... M>(schema::List<M...>) {
    (
        [&] {
          if constexpr (M::extension) {
            auto& field = M::get(v);
            if (idx < n && present(idx)) {
              PathGuard g(*s.path, s.path->name<M>());
              decode_open<typename M::type>(s, engage(field));
            } else {
              disengage(field);
            }
            ++idx;
          }
        }(),
        ...);
  }(typename D::members{});
  if (n > known) {
    v.unknown_extensions.count = n - known;
    for (std::size_t i = known; i < n; ++i)
      if (present(i)) v.unknown_extensions.present.emplace_back(i - known, read_open(s));
  }
}

template <class D>
void decode_choice(DecodeState& s, typename D::value_type& v) {
  constexpr std::size_t total = D::alternatives::size;
  std::size_t nroot = 0;
  [&]<class... A>(schema::List<A...>) { ((nroot += A::extension ? 0 : 1), ...); }(typename D::alternatives{});
  bool ext = false;
  if constexpr (D::extensible) ext = s.bit();
  std::size_t index;
  if (!ext) {
    index = static_cast<std::size_t>(read_constrained(s, 0, static_cast<long long>(nroot) - 1));
  } else {
    std::size_t e = read_nsnnwn(s);
    if (nroot + e >= total) {
      Bytes bytes = read_open(s);
      if constexpr (D::extensible) v = UnknownAlternative{e, std::move(bytes)};
      return;
    }
    index = nroot + e;
  }
  with_index<total>(index, [&](auto I) {
    using A = typename At<I(), typename D::alternatives>::type;
    auto& alt = alternative<I()>(v);
    if (ext) {
      // (the open type's own faults are the CHOICE's; those of its contents, the alternative's)
      DecodeState in = s;
      Bytes owned;
      if (!open_contents(s, in, owned)) return;
      in.trace_opens = false;
      in.trace_elements = false;
      PathGuard g(*s.path, s.path->name<A>());
      decode_inner<typename A::type>(s, in, alt);
    } else {
      if (read_quietly<typename A::type>(s, alt)) [[likely]]
        return;
      PathGuard g(*s.path, s.path->name<A>());
      decode_part<typename A::type>(s, alt);
    }
  });
}

template <Range r>
long long read_integer(DecodeState& s) {
  if (r.extensible && s.bit()) {
    long long v = read_octets_integer(s, true, 0);
    if (r.contains(v))
      s.warn(Code::NonCanonical, [&] {
        return "value " + std::to_string(v) + " inside the root " + range_text(r) + " encoded as an extension";
      });
    return v;
  }
  if constexpr (r.constrained) {
    return read_constrained(s, r.lower, r.upper, Whole::Value);
  } else if constexpr (r.semi) {
    return read_octets_integer(s, false, r.lower);
  } else {
    return read_octets_integer(s, true, 0);
  }
}

template <class D>
[[gnu::always_inline]] inline void decode_value(DecodeState& s, typename D::value_type& v) {
  if constexpr (D::kind == Kind::Integer) {
    v = read_integer<D::value>(s);
  } else if constexpr (D::kind == Kind::Enumerated) {
    using E = typename D::value_type;
    if constexpr (schema::HasCdd4<D>) {
      // CDD 4.x: an INTEGER whose value is the enumerator's number (one model for both).
      static_assert(D::cdd4::kind == Kind::Integer);
      if (s.cdd4) {
        s.sensitive();
        v = static_cast<E>(read_integer<D::cdd4::value>(s));
        return;
      }
    }
    if constexpr (schema::HasCdd4<D>) {
      // The bits mean the same value in 4.x only with the same width and numbering;
      // anything else (a code that 3.1 cannot read included) depends on the dialect.
      constexpr Range r4 = D::cdd4::value;
      constexpr unsigned width = bits_for_range(D::root.size() - 1);
      if (D::extensible || r4.extensible || !r4.constrained || width != bits_for_range(span_of(r4))) {
        s.sensitive();
      } else {
        s.need(width);
        std::size_t at = s.pos;
        auto k = static_cast<long long>(s.bits(width));
        s.pos = at;
        if (k >= static_cast<long long>(D::root.size()) || D::root[static_cast<std::size_t>(k)].value != r4.lower + k)
          s.sensitive();
      }
    }
    if (D::extensible && s.bit()) {
      std::size_t k = read_nsnnwn(s);
      if (k < D::additions.size())
        v = static_cast<E>(D::additions[k].value);
      else
        v = static_cast<E>(unknown_enumerator(k));
      return;
    }
    constexpr std::size_t nroot = D::root.size();
    const std::size_t at = s.pos;
    auto k = static_cast<std::size_t>(s.bits(bits_for_range(nroot - 1)));
    if (k < nroot) {
      v = static_cast<E>(D::root[k].value);
    } else {
      const std::string bounds = "(0.." + std::to_string(nroot - 1) + ")";
      if (!s.violations) {
        s.pos = at;
        s.fail(Code::ConstraintViolation, "value " + std::to_string(k) + " outside " + bounds);
        v = static_cast<E>(D::root[0].value);
        return;
      }
      // Lenient: the index is kept, to be shown as it is.
      s.violation("index " + std::to_string(k) + " beyond the " + std::to_string(nroot) + " enumerators of " + D::name +
                      (D::extensible ? "'s root" : ""),
                  "ENUMERATED root " + bounds, at);
      v = static_cast<E>(outside_root_enumerator(k));
    }
  } else if constexpr (D::kind == Kind::Boolean) {
    v = s.bit();
  } else if constexpr (D::kind == Kind::Null) {
    (void)v;
  } else if constexpr (D::kind == Kind::BitString) {
    v.size = 0;
    v.bytes.clear();
    for (;;) {
      Length len = read_size<D::size>(s, D::size.extensible);
      if (!s.need(len.n)) return;
      for (std::size_t i = 0; i < len.n; ++i) v.set(v.size, s.bit());
      if (!len.more) break;
    }
  } else if constexpr (D::kind == Kind::OctetString || D::kind == Kind::Utf8String) {
    v.clear();
    for (;;) {
      Length len = read_size<D::size>(s, D::size.extensible);
      if (!s.need(len.n * 8)) return;
      for (std::size_t i = 0; i < len.n; ++i) v.push_back(static_cast<typename D::value_type::value_type>(s.bits(8)));
      if (!len.more) break;
    }
  } else if constexpr (D::kind == Kind::Ia5String) {
    v.clear();
    for (;;) {
      Length len = read_size<D::size>(s, D::size.extensible);
      if (!s.need(len.n * 7)) return;
      for (std::size_t i = 0; i < len.n; ++i) v.push_back(static_cast<char>(s.bits(7)));
      if (!len.more) break;
    }
  } else if constexpr (D::kind == Kind::SequenceOf) {
    if constexpr (schema::HasCdd4<D>) s.sensitive();
    // The elements a reused value already has are decoded into (their storage kept);
    // those beyond the count read are dropped at the end.
    std::size_t count = 0;
    for (;;) {
      Length len = read_list_size<D>(s);
      if (count + len.n > s.max_elements) {
        s.fail(Code::LimitExceeded,
               std::to_string(count + len.n) + " elements (the cap is " + std::to_string(s.max_elements) + ")");
        return;
      }
      std::size_t start = count;
      // Reserve no more than a few elements on the length alone: a hostile length
      // would otherwise cost its full allocation before the input runs out.
      if (v.capacity() < start + len.n)
        v.reserve(start + std::min<std::size_t>({len.n, s.nbits - s.pos + 1, kReserveElements}));
      if (s.trace_elements) [[unlikely]] {
        decode_traced_elements<typename D::element>(s, v, start, len.n);
        count += len.n;
        if (!len.more) break;
        continue;
      }
      for (std::size_t i = 0; i < len.n; ++i) {
        auto& e = element(v, start + i);
        if (read_quietly<typename D::element>(s, e)) [[likely]]
          continue;
        PathGuard g(*s.path, start + i);
        decode_part<typename D::element>(s, e);
      }
      count += len.n;
      if (!len.more) break;
    }
    if (v.size() > count) cut(v, count);
  } else if constexpr (D::kind == Kind::Sequence) {
    decode_sequence<D>(s, v);
  } else if constexpr (D::kind == Kind::Choice) {
    decode_choice<D>(s, v);
  } else {
    static_assert(D::kind != D::kind, "unsupported kind");
  }
}

template <class D>
void decode(DecodeState& s, typename D::value_type& v) {
  if constexpr (DecodeRules<D>::active) {
    if (s.rules) {
      // Keyed in the order the rules' walk would meet it; checked once read.
      const auto key = DecodeRules<D>::enter(s.rules);
      decode_value<D>(s, v);
      DecodeRules<D>::leave(s.rules, key, v, *s.path);
      return;
    }
  }
  decode_value<D>(s, v);
}

// ------------------------------------------------------------------ skimmer
// The CDD 4.x probe (probe_open) needs only whether a reading decodes, not its
// values. skim<D> reads exactly the bits decode<D> reads, with the same PER checks
// (constraints, sizes, the element cap, open-type lengths and trailing octets),
// but keeps no value and no path, so it costs a fraction of decoding. It runs in
// probe mode only: a failure stops the state (DecodeState::fail). Held to decode<D>
// by codec/test/skim_test.cpp; the auto-dialect properties (dialect_test) cover its use.

// The width of every value of D when each bit pattern of that width is a valid value
// (no length, no choice, no extension, only ranges of 2^k values), else -1: the
// probe jumps over such values instead of reading them. (Not a type that 4.x reads
// otherwise.)
template <class D>
constexpr int fixed_bits() {
  if constexpr (schema::HasCdd4<D>) {
    return -1;
  } else if constexpr (D::kind == Kind::Integer) {
    constexpr auto span = span_of(D::value);
    return (span & (span + 1)) == 0 ? leaf_width<D>() : -1;
  } else if constexpr (D::kind == Kind::Enumerated) {
    constexpr std::size_t n = D::root.size();
    return (n & (n - 1)) == 0 ? leaf_width<D>() : -1;
  } else if constexpr (D::kind == Kind::Boolean || D::kind == Kind::Null) {
    return leaf_width<D>();
  } else if constexpr (D::kind == Kind::Sequence) {
    if (D::extensible) return -1;
    return []<class... M>(schema::List<M...>) {
      int sum = 0;
      for (int w : {(M::presence == Presence::Required && !M::extension ? fixed_bits<typename M::type>() : -1)..., 0}) {
        if (w < 0) return -1;
        sum += w;
      }
      return sum;
    }(typename D::members{});
  } else {
    return -1;
  }
}

// An open type's contents, skimmed as type D in place (decode_open's checks).
template <class D>
void skim_open(DecodeState& s) {
  const std::size_t at = s.pos;
  Length len = read_length(s);
  if (s.failed) return;
  if (len.more) {
    // Fragmented (64K octets or more): its contents are not contiguous, so skim a copy.
    s.pos = at;
    Bytes bytes = read_open(s);
    if (s.failed) return;
    DecodeState in = s;
    in.input(bytes.data(), bytes.size());
    in.skip_begin = nullptr;
    skim<D>(in);
    if (in.failed || in.nbits - in.pos >= 8) s.stop();
    return;
  }
  if (len.n == 0) {
    s.fail(Code::InvalidEncoding, "open type of zero octets (at least one is required)");
    return;
  }
  if (!s.need(len.n * 8)) return;
  DecodeState in = s;
  in.nbits = s.pos + len.n * 8;
  in.skip_begin = nullptr;  // (only the lists at the top of the probed open type)
  skim<D>(in);
  if (in.failed || in.nbits - in.pos >= 8) {
    s.stop();
    return;
  }
  s.pos += len.n * 8;
}

template <class D>
void skim_sequence(DecodeState& s) {
  bool ext = false;
  if constexpr (D::extensible) ext = s.bit();
  constexpr unsigned optional_count = []<class... M>(schema::List<M...>) {
    return ((!M::extension && M::presence != Presence::Required ? 1u : 0u) + ... + 0u);
  }(typename D::members{});
  if constexpr (optional_count > 64) {
    s.stop();
    return;
  } else {
    const std::uint64_t preamble = s.bits(optional_count);
    unsigned bit_index = optional_count;
    [&]<class... M>(schema::List<M...>) {
      (
          [&] {
            if constexpr (!M::extension) {
              using T = typename M::type;
              // An open-type member's type follows another member's value, which is not kept.
              static_assert(T::kind != Kind::OpenType, "skim: an open-type member inside a probed open type");
              if (s.failed) return;
              if constexpr (M::presence == Presence::Required) {
                skim<T>(s);
              } else {
                --bit_index;
                if ((preamble >> bit_index) & 1) skim<T>(s);
              }
            }
          }(),
          ...);
    }(typename D::members{});
  }
  if constexpr (D::extensible) {
    if (!ext || s.failed) return;
    // decode_extensions: the bitmap, then one open type per present addition.
    std::size_t n;
    if (!s.bit()) {
      n = static_cast<std::size_t>(s.bits(6)) + 1;
    } else {
      Length len = read_length(s);
      if (len.more || len.n == 0) s.stop();
      n = len.n;
    }
    if (s.failed || !s.need(n)) return;
    const std::size_t map = s.pos;
    s.pos += n;
    auto present = [&](std::size_t i) { return (s.data[(map + i) >> 3] >> (7 - ((map + i) & 7))) & 1; };
    std::size_t idx = 0;
    [&]<class... M>(schema::List<M...>) {
      (
          [&] {
            if constexpr (M::extension) {
              if (idx < n && present(idx) && !s.failed) skim_open<typename M::type>(s);
              ++idx;
            }
          }(),
          ...);
    }(typename D::members{});
    for (std::size_t i = idx; i < n && !s.failed; ++i)
      if (present(i)) skip_open(s);
  }
}

template <class D>
void skim_choice(DecodeState& s) {
  constexpr std::size_t total = D::alternatives::size;
  constexpr std::size_t nroot = []<class... A>(schema::List<A...>) {
    return ((A::extension ? 0u : 1u) + ... + 0u);
  }(typename D::alternatives{});
  bool ext = false;
  if constexpr (D::extensible) ext = s.bit();
  std::size_t index;
  if (!ext) {
    index = static_cast<std::size_t>(read_constrained(s, 0, static_cast<long long>(nroot) - 1));
  } else {
    index = nroot + read_nsnnwn(s);
    if (index >= total) {
      skip_open(s);
      return;
    }
  }
  if (s.failed) return;
  with_index<total>(index, [&](auto I) {
    using A = typename At<I(), typename D::alternatives>::type;
    if (ext)
      skim_open<typename A::type>(s);
    else
      skim<typename A::type>(s);
  });
}

template <class D>
void skim(DecodeState& s) {
  if constexpr (constexpr int width = fixed_bits<D>(); width >= 0) {
    if (s.need(width)) s.pos += width;
  } else if constexpr (D::kind == Kind::Integer) {
    read_integer<D::value>(s);
  } else if constexpr (D::kind == Kind::Enumerated) {
    if constexpr (schema::HasCdd4<D>) {
      if (s.cdd4) {
        read_integer<D::cdd4::value>(s);
        return;
      }
    }
    if (D::extensible && s.bit()) {
      read_nsnnwn(s);  // (any index: an unknown enumerator is kept)
      return;
    }
    constexpr std::size_t nroot = D::root.size();
    const std::size_t at = s.pos;
    if (s.bits(bits_for_range(nroot - 1)) >= nroot) {
      s.pos = at;
      s.stop();
    }
  } else if constexpr (D::kind == Kind::Boolean) {
    s.bit();
  } else if constexpr (D::kind == Kind::Null) {
  } else if constexpr (D::kind == Kind::BitString || D::kind == Kind::OctetString || D::kind == Kind::Utf8String ||
                       D::kind == Kind::Ia5String) {
    constexpr std::size_t unit = D::kind == Kind::BitString ? 1 : D::kind == Kind::Ia5String ? 7 : 8;
    for (;;) {
      Length len = read_size<D::size>(s, D::size.extensible);
      if (!s.need(len.n * unit)) return;
      s.pos += len.n * unit;
      if (!len.more) break;
    }
  } else if constexpr (D::kind == Kind::SequenceOf) {
    using E = typename D::element;
    constexpr bool constructed = E::kind == Kind::Sequence || E::kind == Kind::SequenceOf || E::kind == Kind::Choice;
    std::size_t count = 0;
    for (;;) {
      Length len = read_list_size<D>(s);
      if (s.failed) return;
      if (count + len.n > s.max_elements) {
        s.stop();
        return;
      }
      // The CDD 3.1 reading's ends of these elements, when it decoded them from this bit.
      const CddTrace::End* ends = nullptr;
      std::size_t known = 0;
      if constexpr (constructed) {
        if (count == 0 && s.skip_begin) {
          for (auto* l = s.skip_begin; l != s.skip_end; ++l)
            if (l->start == s.pos && l->type == &type_tag<E>) {
              ends = s.skip_ends + l->first;
              known = std::min(l->count, len.n);
              break;
            }
        }
      }
      if constexpr (constexpr int width = fixed_bits<E>(); width >= 0) {
        if (!s.need(len.n * width)) return;
        s.pos += len.n * width;
        count += len.n;
        if (!len.more) break;
        continue;
      }
      const CddTrace::List* skip_begin = s.skip_begin;
      s.skip_begin = nullptr;  // (only the lists at the top of the open type)
      for (std::size_t i = 0; i < len.n && !s.failed;) {
        if (i < known && !ends[i].sensitive) {
          // An element that read no sensitive value, from the bit where the 3.1 reading
          // read it: the 4.x reading of it, and of the run of such elements, is the same.
          while (i < known && !ends[i].sensitive) ++i;
          s.pos = ends[i - 1].at;
          continue;
        }
        skim<E>(s);
        if (i < known && s.pos != ends[i].at) known = 0;  // out of step: skim the rest
        ++i;
      }
      s.skip_begin = skip_begin;
      if (s.failed) return;
      count += len.n;
      if (!len.more) break;
    }
  } else if constexpr (D::kind == Kind::Sequence) {
    skim_sequence<D>(s);
  } else if constexpr (D::kind == Kind::Choice) {
    skim_choice<D>(s);
  } else {
    static_assert(D::kind != D::kind, "unsupported kind");
  }
}

// ------------------------------------------------------------------ encoder
// The bits are written straight into `out`, whose size is the room in use, not the
// encoding's: every bit from `nbits` on is zero, so a write of up to 57 bits is one
// 64-bit big-endian load, OR and store (put), and the room grows geometrically with
// 8 spare octets. Open types are written in place (write_open_in_place).
struct EncodeState {
  Bytes out;
  std::size_t nbits = 0;
  Path* path = nullptr;
  bool cpm_containers_ext_bit = false;
  bool cdd4 = false;  // write v2 in the CDD 4.x dialect
  // The CPMs of a faulty sender, for testing lenient reading (codec/test only):
  // a value, size or ENUMERATED index outside its constraint is written where the
  // bits of its root form can hold it.
  bool unchecked = false;

  [[noreturn]] void fail(Code code, std::string msg) const {
    throw CodecFailure{Diagnostic{Severity::Error, code, path->str(), std::move(msg), Diagnostic::npos}};
  }
  // Starts an encoding in `out`, reusing its capacity (room for a little more than it held).
  void begin() {
    std::size_t room = std::max<std::size_t>(256, out.size() + out.size() / 2 + 16);
    out.clear();
    out.resize(room);
    nbits = 0;
  }
  // Room for `octets` more octets from the current one, plus the 8 a word access needs.
  [[gnu::always_inline]] void room(std::size_t octets) {
    if ((nbits >> 3) + octets + 8 > out.size()) [[unlikely]]
      grow((nbits >> 3) + octets + 8);
  }
  [[gnu::noinline, gnu::cold]] void grow(std::size_t need) { out.resize(std::max(need, out.size() * 2)); }
  static std::uint64_t load(const std::uint8_t* p) {
    std::uint64_t w;
    std::memcpy(&w, p, 8);
    if constexpr (std::endian::native == std::endian::little) w = __builtin_bswap64(w);
    return w;
  }
  static void store(std::uint8_t* p, std::uint64_t w) {
    if constexpr (std::endian::native == std::endian::little) w = __builtin_bswap64(w);
    std::memcpy(p, &w, 8);
  }
  // The low n bits of v (n <= 64).
  [[gnu::always_inline]] void put(std::uint64_t v, unsigned n) {
    if (n > 57) [[unlikely]] {
      put_short(v >> 32, n - 32);
      n = 32;
    }
    put_short(v, n);
  }
  // n <= 57: the bits fit in one 64-bit window whatever the bit offset.
  [[gnu::always_inline]] void put_short(std::uint64_t v, unsigned n) {
    if (n == 0) return;
    v &= ~std::uint64_t{0} >> (64 - n);
    room(0);
    std::uint8_t* p = out.data() + (nbits >> 3);
    store(p, load(p) | (v << (64 - (nbits & 7) - n)));
    nbits += n;
  }
  [[gnu::always_inline]] void put_bit(bool b) { put_short(b ? 1 : 0, 1); }
  // Overwrites the n <= 57 bits at bit `at` (< nbits) with v.
  void overwrite(std::size_t at, std::uint64_t v, unsigned n) {
    const unsigned shift = 64 - (at & 7) - n;
    const std::uint64_t mask = (~std::uint64_t{0} >> (64 - n)) << shift;
    std::uint8_t* p = out.data() + (at >> 3);
    store(p, (load(p) & ~mask) | ((v << shift) & mask));
  }
  void put_bytes(const std::uint8_t* p, std::size_t n) {
    room(n);
    if ((nbits & 7) == 0) {
      if (n) std::memcpy(out.data() + (nbits >> 3), p, n);
      nbits += n * 8;
      return;
    }
    std::size_t i = 0;
    for (; i + 4 <= n; i += 4)
      put(std::uint64_t{p[i]} << 24 | std::uint64_t{p[i + 1]} << 16 | std::uint64_t{p[i + 2]} << 8 | p[i + 3], 32);
    for (; i < n; ++i) put(p[i], 8);
  }
  // The octets of bits [from, nbits) (from octet-aligned relative to the bits' start).
  Bytes octets_from(std::size_t from) const {
    Bytes b((nbits - from + 7) / 8);
    for (std::size_t i = 0; i < b.size(); ++i) {
      std::size_t at = from + 8 * i;
      b[i] = static_cast<std::uint8_t>(load(out.data() + (at >> 3)) >> (56 - (at & 7)));
    }
    return b;
  }
  // The complete encoding of a value: octet-padded, at least one octet.
  Bytes complete() {
    finish();
    return std::move(out);
  }
  void finish() { out.resize(std::max<std::size_t>(1, (nbits + 7) / 8)); }
};

// Writes a length; returns how many items to write now (< n when fragmenting).
inline std::size_t write_length(EncodeState& s, std::size_t n) {
  if (n < 128) {
    s.put(n, 8);
    return n;
  }
  if (n < 16384) {
    s.put(0x8000 | n, 16);
    return n;
  }
  std::size_t m = std::min<std::size_t>(n / 16384, 4);
  s.put(0xC0 | m, 8);
  return m * 16384;
}

inline void write_nsnnwn(EncodeState& s, std::size_t n) {
  if (n < 64) {
    s.put(n, 7);
    return;
  }
  s.put_bit(true);
  unsigned octets = (std::bit_width(static_cast<std::uint64_t>(n)) + 7) / 8;
  write_length(s, octets);
  s.put(n, 8 * octets);
}

inline void write_octets_integer(EncodeState& s, long long v, bool is_signed, long long lb) {
  unsigned octets;
  std::uint64_t raw;
  if (is_signed) {
    raw = static_cast<std::uint64_t>(v);
    octets = 1;
    while (octets < 8) {
      long long lo = -(1LL << (8 * octets - 1)), hi = (1LL << (8 * octets - 1)) - 1;
      if (v >= lo && v <= hi) break;
      ++octets;
    }
  } else {
    raw = static_cast<std::uint64_t>(v) - static_cast<std::uint64_t>(lb);
    octets = std::max(1u, static_cast<unsigned>((std::bit_width(raw) + 7) / 8));
  }
  write_length(s, octets);
  s.put(octets == 8 ? raw : (raw & ((1ULL << (8 * octets)) - 1)), 8 * octets);
}

// Size of a string / SEQUENCE OF (not fragmenting: CPM sizes are far below 16K).
inline void write_size_slow(EncodeState& s, std::size_t n, const Range& r, bool extensible, const char* what);
[[gnu::always_inline]] inline void write_size(EncodeState& s, std::size_t n, const Range& r, bool extensible,
                                              const char* what) {
  // The common case: a constrained size in its root, as one field (after the extension bit).
  if (r.constrained && r.upper < 65536 && r.lower != r.upper && r.contains(static_cast<long long>(n))) [[likely]] {
    const unsigned width = bits_for_range(span_of(r));
    s.put(static_cast<std::uint64_t>(static_cast<long long>(n) - r.lower), width + (extensible ? 1 : 0));
    return;
  }
  write_size_slow(s, n, r, extensible, what);
}
inline void write_size_slow(EncodeState& s, std::size_t n, const Range& r, bool extensible, const char* what) {
  bool in_root = r.contains(static_cast<long long>(n));
  if (extensible) s.put_bit(!in_root);
  if (!in_root && !extensible && s.unchecked && r.constrained && r.upper < 65536 &&
      static_cast<long long>(n) >= r.lower &&
      static_cast<unsigned long long>(static_cast<long long>(n) - r.lower) >> bits_for_range(span_of(r)) == 0) {
    s.put(static_cast<std::uint64_t>(static_cast<long long>(n) - r.lower), bits_for_range(span_of(r)));
    return;
  }
  if (!in_root && !extensible && s.unchecked && !(r.constrained && r.upper < 65536) && n < 16384) {
    write_length(s, n);
    return;
  }
  if (!in_root) {
    if (!extensible)
      s.fail(Code::ConstraintViolation, std::string(what) + " " + std::to_string(n) + " outside " + range_text(r));
    if (n >= 16384) s.fail(Code::LimitExceeded, std::string(what) + " of 16K or more");
    write_length(s, n);
    return;
  }
  if (r.constrained && r.upper < 65536) {
    if (r.lower != r.upper)
      s.put(static_cast<std::uint64_t>(static_cast<long long>(n) - r.lower), bits_for_range(span_of(r)));
    return;
  }
  if (n >= 16384) s.fail(Code::LimitExceeded, std::string(what) + " of 16K or more");
  write_length(s, n);
}

inline void write_open(EncodeState& s, const Bytes& b) {
  std::size_t done = 0;
  do {
    std::size_t now = write_length(s, b.size() - done);
    s.put_bytes(b.data() + done, now);
    done += now;
    if (now >= 16384 && done == b.size()) write_length(s, 0);  // a fragmented length ends with a final part
  } while (done < b.size());
}

template <class D>
void encode(EncodeState& s, const typename D::value_type& v);

// The complete encoding of v alone (tests: codec/src/uper_v2.cpp encode_v2_containers).
template <class D>
Bytes encode_contained(EncodeState& outer, const typename D::value_type& v) {
  EncodeState in;
  in.path = outer.path;
  in.cpm_containers_ext_bit = outer.cpm_containers_ext_bit;
  in.cdd4 = outer.cdd4;
  in.unchecked = outer.unchecked;
  encode<D>(in, v);
  return in.complete();
}

// An open type whose contents body() writes, in place: a one-octet length is left for
// them, and if they come to 128 octets or more they move up one octet (a whole octet,
// so their bits keep their alignment) for the two-octet form. Contents of 16K octets
// or more are fragmented, so they are taken out and written with write_open.
template <class Body>
void write_open_in_place(EncodeState& s, Body&& body) {
  const std::size_t at = s.nbits;
  s.put(0, 8);
  const std::size_t start = s.nbits;
  body();
  // The complete encoding of a value: octet-padded (the bits after nbits are zero), at least one octet.
  const std::size_t n = std::max<std::size_t>(1, (s.nbits - start + 7) / 8);
  s.nbits = start;
  s.room(n + 1);
  s.nbits = start + 8 * n;
  if (n < 128) {
    s.overwrite(at, n, 8);
  } else if (n < 16384) {
    const std::size_t first = start >> 3, last = (s.nbits + 7) >> 3;
    std::memmove(s.out.data() + first + 1, s.out.data() + first, last - first);
    s.nbits += 8;
    s.overwrite(at, 0x8000 | n, 16);  // (covers the octet left behind)
  } else {
    Bytes contents = s.octets_from(start);
    std::memset(s.out.data() + (at >> 3) + 1, 0, ((s.nbits + 7) >> 3) - (at >> 3) - 1);
    s.nbits = at;
    s.overwrite(at, 0, 8);
    write_open(s, contents);
  }
}

template <class D>
void encode_open_member(EncodeState& s, const typename D::value_type& v, std::int64_t key, const char* key_name) {
  if (auto* opaque = std::get_if<OpaqueValue>(&v)) {
    bool known = false;
    [&]<class... A>(schema::List<A...>) { ((known |= A::id == key), ...); }(typename D::alternatives{});
    if (known)
      s.fail(Code::MismatchedOpenType,
             std::string(key_name) + " " + std::to_string(key) + " names a known type, but the value is opaque bytes");
    if (opaque->bytes.empty()) s.fail(Code::InvalidEncoding, "opaque open type of zero octets");
    write_open(s, opaque->bytes);
    return;
  }
  with_index<D::alternatives::size>(v.index(), [&](auto I) {
    using A = typename At<I(), typename D::alternatives>::type;
    if (A::id != key)
      s.fail(Code::MismatchedOpenType, std::string(key_name) + " is " + std::to_string(key) + " but the value is " +
                                           A::name + " (" + key_name + " " + std::to_string(A::id) + ")");
    write_open_in_place(s, [&] { encode<typename A::type>(s, std::get<I()>(v)); });
  });
}

template <class D>
void encode_sequence(EncodeState& s, const typename D::value_type& v) {
  bool ext = false;
  if constexpr (D::extensible) {
    [&]<class... M>(schema::List<M...>) {
      (
          [&] {
            if constexpr (M::extension) ext |= M::get(v).has_value();
          }(),
          ...);
    }(typename D::members{});
    ext |= !v.unknown_extensions.empty();
  }
  // The extension bit and the preamble (one bit per OPTIONAL/DEFAULT root member), as one field.
  std::uint64_t preamble = ext ? 1 : 0;
  unsigned preamble_bits = D::extensible ? 1 : 0;
  [&]<class... M>(schema::List<M...>) {
    (
        [&] {
          if constexpr (!M::extension && M::presence != Presence::Required) {
            if (preamble_bits == 64) {
              s.put(preamble, 64);
              preamble = 0;
              preamble_bits = 0;
            }
            preamble = preamble << 1 | (M::get(v).has_value() ? 1 : 0);
            ++preamble_bits;
          }
        }(),
        ...);
  }(typename D::members{});
  s.put(preamble, preamble_bits);
  [&]<class... M>(schema::List<M...>) {
    (
        [&] {
          if constexpr (!M::extension) {
            using T = typename M::type;
            if constexpr (M::presence == Presence::Required) {
              PathGuard g(*s.path, s.path->name<M>());
              if constexpr (T::kind == Kind::OpenType)
                encode_open_member<T>(s, M::get(v), M::key(v), M::key_name);
              else
                encode<T>(s, M::get(v));
            } else if (M::get(v)) {
              PathGuard g(*s.path, s.path->name<M>());
              encode<T>(s, *M::get(v));
            }
          }
        }(),
        ...);
  }(typename D::members{});
  if constexpr (D::extensible) {
    if (!ext) return;
    std::size_t known = 0;
    [&]<class... M>(schema::List<M...>) { ((known += M::extension ? 1 : 0), ...); }(typename D::members{});
    std::size_t n = known + v.unknown_extensions.count;
    for (auto& [i, b] : v.unknown_extensions.present)
      if (i >= v.unknown_extensions.count) s.fail(Code::InvalidEncoding, "unknown extension index beyond its count");
    if (n <= 64) {
      s.put(n - 1, 7);
    } else {
      s.put_bit(true);
      write_length(s, n);
    }
    [&]<class... M>(schema::List<M...>) {
      (
          [&] {
            if constexpr (M::extension) s.put_bit(M::get(v).has_value());
          }(),
          ...);
    }(typename D::members{});
    for (std::size_t i = 0; i < v.unknown_extensions.count; ++i) {
      bool p = false;
      for (auto& [k, b] : v.unknown_extensions.present) p |= (k == i);
      s.put_bit(p);
    }
    [&]<class... M>(schema::List<M...>) {
      (
          [&] {
            if constexpr (M::extension) {
              if (M::get(v)) {
                PathGuard g(*s.path, s.path->name<M>());
                write_open_in_place(s, [&] { encode<typename M::type>(s, *M::get(v)); });
              }
            }
          }(),
          ...);
    }(typename D::members{});
    const auto& present = v.unknown_extensions.present;
    auto by_index = [](auto& a, auto& b) { return a.first < b.first; };
    if (std::is_sorted(present.begin(), present.end(), by_index)) {
      for (auto& [k, b] : present) write_open(s, b);
    } else {
      auto sorted = present;
      std::sort(sorted.begin(), sorted.end(), by_index);
      for (auto& [k, b] : sorted) write_open(s, b);
    }
  }
}

template <class D>
void encode_choice(EncodeState& s, const typename D::value_type& v) {
  constexpr std::size_t total = D::alternatives::size;
  std::size_t nroot = 0;
  [&]<class... A>(schema::List<A...>) { ((nroot += A::extension ? 0 : 1), ...); }(typename D::alternatives{});
  std::size_t index = v.index();
  if constexpr (D::extensible) {
    if (index == total) {
      auto& u = std::get<UnknownAlternative>(v);
      if (nroot + u.index < total) s.fail(Code::InvalidEncoding, "unknown alternative with the index of a known one");
      if (u.bytes.empty()) s.fail(Code::InvalidEncoding, "unknown alternative of zero octets");
      s.put_bit(true);
      write_nsnnwn(s, u.index);
      write_open(s, u.bytes);
      return;
    }
  }
  with_index<total>(index, [&](auto I) {
    using A = typename At<I(), typename D::alternatives>::type;
    PathGuard g(*s.path, s.path->name<A>());
    const auto& alt = std::get<I()>(v);
    if constexpr (A::extension) {
      s.put_bit(true);
      write_nsnnwn(s, I() - nroot);
      write_open_in_place(s, [&] { encode<typename A::type>(s, alt); });
    } else {
      if constexpr (D::extensible) s.put_bit(false);
      s.put(I(), bits_for_range(nroot - 1));
      encode<typename A::type>(s, alt);
    }
  });
}

template <Range r>
void write_integer_slow(EncodeState& s, long long v);
template <Range r>
[[gnu::always_inline]] inline void write_integer(EncodeState& s, long long v) {
  if constexpr (r.constrained) {
    // In the root: (the extension bit, 0, and) the offset from the lower bound, as one field.
    if (r.contains(v)) [[likely]] {
      s.put(static_cast<std::uint64_t>(v) - static_cast<std::uint64_t>(r.lower),
            bits_for_range(span_of(r)) + (r.extensible ? 1 : 0));
      return;
    }
  }
  write_integer_slow<r>(s, v);
}
template <Range r>
[[gnu::noinline]] void write_integer_slow(EncodeState& s, long long v) {
  bool in_root = r.contains(v);
  if constexpr (r.extensible) {
    s.put_bit(!in_root);
    if (!in_root) {
      write_octets_integer(s, v, true, 0);
      return;
    }
  }
  if constexpr (r.constrained) {
    if (!in_root && s.unchecked && v >= r.lower &&
        (static_cast<std::uint64_t>(v) - static_cast<std::uint64_t>(r.lower)) >> bits_for_range(span_of(r)) == 0) {
      s.put(static_cast<std::uint64_t>(v) - static_cast<std::uint64_t>(r.lower), bits_for_range(span_of(r)));
      return;
    }
  }
  if (!in_root) s.fail(Code::ConstraintViolation, "value " + std::to_string(v) + " outside " + range_text(r));
  if constexpr (r.constrained) {
    s.put(static_cast<std::uint64_t>(v) - static_cast<std::uint64_t>(r.lower), bits_for_range(span_of(r)));
  } else if constexpr (r.semi) {
    write_octets_integer(s, v, false, r.lower);
  } else {
    write_octets_integer(s, v, true, 0);
  }
}

template <class D>
void encode(EncodeState& s, const typename D::value_type& v) {
  if constexpr (D::kind == Kind::Integer) {
    write_integer<D::value>(s, v);
  } else if constexpr (D::kind == Kind::Enumerated) {
    auto value = static_cast<long long>(v);
    if constexpr (schema::HasCdd4<D>) {
      if (s.cdd4) {
        write_integer<D::cdd4::value>(s, value);
        return;
      }
    }
    for (std::size_t k = 0; k < D::root.size(); ++k)
      if (D::root[k].value == value) {
        if constexpr (D::extensible) s.put_bit(false);
        s.put(k, bits_for_range(D::root.size() - 1));
        return;
      }
    if (s.unchecked && is_outside_root_enumerator(value)) {
      auto k = static_cast<std::uint64_t>(value - outside_root_enumerator(0));
      if (k >> bits_for_range(D::root.size() - 1) == 0) {
        if constexpr (D::extensible) s.put_bit(false);
        s.put(k, bits_for_range(D::root.size() - 1));
        return;
      }
    }
    if constexpr (D::extensible) {
      for (std::size_t k = 0; k < D::additions.size(); ++k)
        if (D::additions[k].value == value) {
          s.put_bit(true);
          write_nsnnwn(s, k);
          return;
        }
      long long k = value - unknown_enumerator(0);
      if (k >= static_cast<long long>(D::additions.size()) && k < (1 << 20)) {
        s.put_bit(true);
        write_nsnnwn(s, static_cast<std::size_t>(k));
        return;
      }
    }
    if constexpr (schema::HasCdd4<D>) {
      if (D::cdd4::value.contains(value)) {
        const char* n = schema::enumerator_or_cdd4_name<D>(value);
        s.fail(Code::ConstraintViolation, "value " + std::to_string(value) + (n ? std::string(" (") + n + ")" : "") +
                                              " exists only in CDD 4.x: " + D::name +
                                              " of CDD 3.1 (TS 102 894-2 V2.1.1) has no such enumerator; encode "
                                              "in CDD 2.4.1");
      }
    }
    s.fail(Code::ConstraintViolation, "value " + std::to_string(value) + " is not an enumerator of " + D::name);
  } else if constexpr (D::kind == Kind::Boolean) {
    s.put_bit(v);
  } else if constexpr (D::kind == Kind::Null) {
    (void)v;
  } else if constexpr (D::kind == Kind::BitString) {
    if (v.bytes.size() < (v.size + 7) / 8) s.fail(Code::InvalidEncoding, "bit string shorter than its size");
    write_size(s, v.size, D::size, D::size.extensible, "size");
    for (std::size_t i = 0; i < v.size; ++i) s.put_bit(v.bit(i));
  } else if constexpr (D::kind == Kind::OctetString || D::kind == Kind::Utf8String) {
    write_size(s, v.size(), D::size, D::size.extensible, "size");
    s.put_bytes(reinterpret_cast<const std::uint8_t*>(v.data()), v.size());
  } else if constexpr (D::kind == Kind::Ia5String) {
    write_size(s, v.size(), D::size, D::size.extensible, "size");
    for (char c : v) {
      if (static_cast<unsigned char>(c) > 127) s.fail(Code::ConstraintViolation, "character outside IA5String");
      s.put(static_cast<unsigned char>(c), 7);
    }
  } else if constexpr (D::kind == Kind::SequenceOf) {
    Range size = D::size;
    if constexpr (schema::HasCdd4<D>) {
      if (s.cdd4) size = D::cdd4::size;
    }
    bool extensible = size.extensible;
    if constexpr (D::interop_size_split) extensible = s.cpm_containers_ext_bit;
    write_size(s, v.size(), size, extensible, "number of elements");
    for (std::size_t i = 0; i < v.size(); ++i) {
      PathGuard g(*s.path, i);
      encode<typename D::element>(s, v[i]);
    }
  } else if constexpr (D::kind == Kind::Sequence) {
    encode_sequence<D>(s, v);
  } else if constexpr (D::kind == Kind::Choice) {
    encode_choice<D>(s, v);
  } else {
    static_assert(D::kind != D::kind, "unsupported kind");
  }
}

}  // namespace cpm::uper

// (after the codec: the rules are written against its Path)
#include "rules_impl.hpp"
