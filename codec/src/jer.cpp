// Generic X.697 JER over the compile-time schema (see cpm/jer.hpp for the
// mapping). The writer appends to a string directly, without a JSON DOM,
// because cpm-dump prints one line per frame of long captures; the reader
// walks an nlohmann::json value, which is what cpm-craft has in hand.
#include "cpm/jer.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cstring>
#include <nlohmann/json.hpp>

#include "cpm/v1/schema.hpp"
#include "cpm/v2/schema.hpp"
#include "internal.hpp"
#include "marks.hpp"

namespace cpm {
namespace {

using nlohmann::json;
using schema::Kind;
using schema::Presence;

constexpr const char* kHex = "0123456789ABCDEF";

void append_json_string(std::string& out, std::string_view s) {
  out += '"';
  for (unsigned char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += static_cast<char>(c);
    } else if (c < 0x20 || c == 0x7f) {
      out += "\\u00";
      out += kHex[c >> 4];
      out += kHex[c & 15];
    } else {
      out += static_cast<char>(c);
    }
  }
  out += '"';
}

// At most 20 characters (INT64_MIN); most values of a CPM are small: one or two digits are
// written without the general conversion.
constexpr std::size_t kNumberChars = 20;
[[gnu::always_inline]] inline char* put_number(char* p, long long x) {
  unsigned long long u = static_cast<unsigned long long>(x);
  if (x < 0) {
    *p++ = '-';
    u = 0 - u;
  }
  if (u < 10) {
    *p++ = static_cast<char>('0' + u);
  } else if (u < 100) {
    p[0] = static_cast<char>('0' + u / 10);
    p[1] = static_cast<char>('0' + u % 10);
    p += 2;
  } else {
    p = std::to_chars(p, p + kNumberChars, u).ptr;
  }
  return p;
}

// The output of the writer: the caller's string, written through a raw pointer. Every write
// first makes room for what it can take at most (reserve), so the string is grown a few KiB at a
// time rather than character by character; done() cuts it to what was written.
class Sink {
 public:
  explicit Sink(std::string& s) : s_(s) { grow(0); }
  Sink(const Sink&) = delete;
  Sink& operator=(const Sink&) = delete;
  ~Sink() { done(); }

  [[gnu::always_inline]] void reserve(std::size_t n) {
    if (static_cast<std::size_t>(end_ - p_) < n) [[unlikely]]
      grow(n);
  }
  // Each writes `n` characters at most; the caller has reserved them.
  template <std::size_t N>
  [[gnu::always_inline]] void put(const std::array<char, N>& a, bool skip_first) {
    if (skip_first) {
      std::memcpy(p_, a.data() + 1, N - 1);
      p_ += N - 1;
    } else {
      std::memcpy(p_, a.data(), N);
      p_ += N;
    }
  }
  [[gnu::always_inline]] void put(std::string_view v) {
    std::memcpy(p_, v.data(), v.size());
    p_ += v.size();
  }
  [[gnu::always_inline]] void literal(std::string_view v) {  // reserves, then writes
    reserve(v.size());
    put(v);
  }
  void number(long long x) {
    reserve(kNumberChars);
    p_ = put_number(p_, x);
  }
  void hex(const std::uint8_t* b, std::size_t n) {
    reserve(2 * n + 2);
    *p_++ = '"';
    for (std::size_t i = 0; i < n; ++i) {
      p_[0] = kHex[b[i] >> 4];
      p_[1] = kHex[b[i] & 15];
      p_ += 2;
    }
    *p_++ = '"';
  }
  void json_string(std::string_view v) {
    reserve(6 * v.size() + 2);
    *p_++ = '"';
    for (unsigned char c : v) {
      if (c == '"' || c == '\\') {
        *p_++ = '\\';
        *p_++ = static_cast<char>(c);
      } else if (c < 0x20 || c == 0x7f) {
        std::memcpy(p_, "\\u00", 4);
        p_[4] = kHex[c >> 4];
        p_[5] = kHex[c & 15];
        p_ += 6;
      } else {
        *p_++ = static_cast<char>(c);
      }
    }
    *p_++ = '"';
  }
  // For writing a bounded value with a local pointer: where it goes, and where it ended.
  char* position() const { return p_; }
  void advance_to(char* p) { p_ = p; }
  // Cuts the string to what was written (the Sink may not be used afterwards).
  void done() {
    if (p_) s_.resize(static_cast<std::size_t>(p_ - s_.data()));
    p_ = end_ = nullptr;
  }

 private:
  std::string& s_;
  char* p_ = nullptr;
  char* end_ = nullptr;

  [[gnu::noinline]] void grow(std::size_t n) {
    const std::size_t used = p_ ? static_cast<std::size_t>(p_ - s_.data()) : s_.size();
    // resize, not reserve: the characters up to size() are the string's to write (resize fills
    // them first). What is not written is cut again by done(). By 1 KiB at least: rarely, and
    // below the size from which glibc's memset fills byte by byte (rep stosb).
    s_.resize(used + std::max<std::size_t>(n, 1024));
    p_ = s_.data() + used;
    end_ = s_.data() + s_.size();
  }
};

// `,"name":` for a member or alternative name known at compile time (without the comma: from 1).
template <std::size_t N>
constexpr auto key_text(const char* name) {
  std::array<char, N + 4> a{};
  a[0] = ',';
  a[1] = '"';
  for (std::size_t i = 0; i < N; ++i) a[2 + i] = name[i];
  a[N + 2] = '"';
  a[N + 3] = ':';
  return a;
}
template <class M, bool Cdd4>
struct Key {
  static constexpr const char* name = schema::name_in<M>(Cdd4);
  static constexpr auto text = key_text<std::char_traits<char>::length(name)>(name);
};
// The longest `,"name":` of a member in either dialect.
template <class M>
constexpr std::size_t key_chars() {
  return std::max(Key<M, false>::text.size(), Key<M, true>::text.size());
}

// The enumerators of an ENUMERATED type as `"name"` (quoted), with their values.
struct EnumName {
  long long value;
  std::string_view quoted;
};
template <class D>
struct EnumNames {
  static constexpr std::size_t count = D::root.size() + D::additions.size();
  static constexpr std::size_t longest = [] {
    std::size_t n = 0;
    for (auto& e : D::root) n = std::max(n, std::char_traits<char>::length(e.name));
    for (auto& e : D::additions) n = std::max(n, std::char_traits<char>::length(e.name));
    return n;
  }();
  static constexpr std::size_t chars = [] {
    std::size_t n = 0;
    for (auto& e : D::root) n += std::char_traits<char>::length(e.name) + 2;
    for (auto& e : D::additions) n += std::char_traits<char>::length(e.name) + 2;
    return n;
  }();
  static constexpr std::array<char, chars + 1> text = [] {
    std::array<char, chars + 1> a{};
    std::size_t at = 0;
    auto add = [&](const char* s) {
      a[at++] = '"';
      for (; *s; ++s) a[at++] = *s;
      a[at++] = '"';
    };
    for (auto& e : D::root) add(e.name);
    for (auto& e : D::additions) add(e.name);
    return a;
  }();
  static constexpr std::array<EnumName, count> names = [] {
    std::array<EnumName, count> a{};
    std::size_t at = 0, i = 0;
    auto add = [&](const schema::Enumerator& e) {
      const std::size_t n = std::char_traits<char>::length(e.name) + 2;
      a[i++] = {e.value, std::string_view(text.data() + at, n)};
      at += n;
    };
    for (auto& e : D::root) add(e);
    for (auto& e : D::additions) add(e);
    return a;
  }();
  // The same lookup as schema::enumerator_name (root first, then the additions).
  static const EnumName* find(long long x) {
    for (auto& e : names)
      if (e.value == x) return &e;
    return nullptr;
  }
};

// ------------------------------------------------------------------ writer
class Writer {
 public:
  Writer(std::string& out, bool cdd4, detail::Marks* marks = nullptr) : out_(out), cdd4_(cdd4), marks_(marks) {}

  template <class D>
  void value(const typename D::value_type& v) {
    if constexpr (D::kind != Kind::Integer && bound<D>() > 0) {
      // A value whose JER the schema bounds: room for all of it once, then written through a
      // local pointer (stores through the Sink's own would make the compiler reload it after
      // every character). Not for a lenient reading (marks_), nor when the value holds what
      // the schema does not bound (unknown extensions or alternatives): then the general path.
      if (!marks_) {
        out_.reserve(bound<D>());
        if (char* end = fast<D>(out_.position(), v)) return out_.advance_to(end);
      }
    }
    if constexpr (D::kind == Kind::Integer) {
      out_.number(static_cast<long long>(v));
    } else if constexpr (D::kind == Kind::Enumerated) {
      auto x = static_cast<long long>(v);
      if constexpr (schema::HasCdd4<D>) {
        if (cdd4_) return out_.number(x);  // an INTEGER in CDD 4.x
      }
      if (const EnumName* e = EnumNames<D>::find(x)) {
        out_.literal(e->quoted);
      } else if (is_outside_root_enumerator(x)) {  // lenient reading only
        out_.literal("\"_outsideRoot");
        out_.number(x - outside_root_enumerator(0));
        out_.literal("\"");
      } else {
        out_.literal("\"_unknownEnumerator");
        out_.number(x - unknown_enumerator(0));
        out_.literal("\"");
      }
    } else if constexpr (D::kind == Kind::Boolean) {
      if (v)
        out_.literal("true");
      else
        out_.literal("false");
    } else if constexpr (D::kind == Kind::Null) {
      (void)v;
      out_.literal("null");
    } else if constexpr (D::kind == Kind::BitString) {
      constexpr bool fixed = D::size.constrained && D::size.lower == D::size.upper && !D::size.extensible;
      if constexpr (fixed) {
        out_.hex(v.bytes.data(), (v.size + 7) / 8);
      } else {
        out_.literal("{\"value\":");
        out_.hex(v.bytes.data(), (v.size + 7) / 8);
        out_.literal(",\"length\":");
        out_.number(static_cast<long long>(v.size));
        out_.literal("}");
      }
    } else if constexpr (D::kind == Kind::OctetString) {
      out_.hex(v.data(), v.size());
    } else if constexpr (D::kind == Kind::Ia5String || D::kind == Kind::Utf8String) {
      out_.json_string(std::string_view(v.data(), v.size()));
    } else if constexpr (D::kind == Kind::SequenceOf) {
      out_.literal("[");
      bool first = true;
      for (std::size_t i = 0; i < v.size(); ++i) {
        std::optional<uper::PathGuard> g;
        if (marks_) {
          g.emplace(marks_->path, i);
          if (marks_->enter() != detail::Marks::At::Print) continue;
        }
        if (!first) out_.literal(",");
        first = false;
        value<typename D::element>(v[i]);
      }
      out_.literal("]");
    } else if constexpr (D::kind == Kind::Sequence) {
      out_.literal("{");
      bool first = true;
      [&]<class... M>(schema::List<M...>) {
        (
            [&] {
              using T = typename M::type;
              const auto& field = M::get(v);
              if constexpr (M::presence == Presence::Required && !M::extension)
                member<M, T>(field, first);
              else if (field)
                member<M, T>(*field, first);
            }(),
            ...);
      }(typename D::members{});
      if constexpr (D::extensible) {
        if (!v.unknown_extensions.empty()) {
          out_.literal(first ? "\"_unknownExtensions\":" : ",\"_unknownExtensions\":");
          first = false;
          out_.literal("{\"count\":");
          out_.number(static_cast<long long>(v.unknown_extensions.count));
          out_.literal(",\"present\":[");
          bool f2 = true;
          for (auto& [i, b] : v.unknown_extensions.present) {
            if (!f2) out_.literal(",");
            f2 = false;
            out_.literal("{\"index\":");
            out_.number(static_cast<long long>(i));
            out_.literal(",\"uper\":");
            out_.hex(b.data(), b.size());
            out_.literal("}");
          }
          out_.literal("]}");
        }
      }
      out_.literal("}");
    } else if constexpr (D::kind == Kind::Choice) {
      constexpr std::size_t total = D::alternatives::size;
      if constexpr (D::extensible) {
        if (v.index() == total) {
          auto& u = std::get<UnknownAlternative>(v);
          out_.literal("{\"_unknownAlternative\":{\"index\":");
          out_.number(static_cast<long long>(u.index));
          out_.literal(",\"uper\":");
          out_.hex(u.bytes.data(), u.bytes.size());
          out_.literal("}}");
          return;
        }
      }
      uper::with_index<total>(v.index(), [&](auto I) {
        using A = typename uper::At<I(), typename D::alternatives>::type;
        out_.literal("{");
        key<A>(true);
        std::optional<uper::PathGuard> g;
        if (marks_) g.emplace(marks_->path, schema::name_in<A>(cdd4_));
        if (marks_ && marks_->enter() != detail::Marks::At::Print)
          out_.literal("null");  // reading stopped in it
        else
          value<typename A::type>(std::get<I()>(v));
        out_.literal("}");
      });
    } else if constexpr (D::kind == Kind::OpenType) {
      if (auto* opaque = std::get_if<OpaqueValue>(&v)) {
        out_.literal("{\"_opaque\":");
        out_.hex(opaque->bytes.data(), opaque->bytes.size());
        out_.literal("}");
        return;
      }
      uper::with_index<D::alternatives::size>(v.index(), [&](auto I) {
        using A = typename uper::At<I(), typename D::alternatives>::type;
        value<typename A::type>(std::get<I()>(v));
      });
    } else {
      static_assert(D::kind != D::kind, "unsupported kind");
    }
  }

  void done() { out_.done(); }

 private:
  // The most characters the JER of a D can take whatever its value, when the schema bounds it
  // (INTEGERs, ENUMERATEDs, BOOLEANs, NULLs, and SEQUENCEs and CHOICEs of those); 0 when not.
  template <class D>
  static constexpr std::size_t bound() {
    if constexpr (D::kind == Kind::Integer) {
      return kNumberChars;
    } else if constexpr (D::kind == Kind::Enumerated) {
      // a name, a number (CDD 4.x), or "_unknownEnumerator<k>" / "_outsideRoot<k>"
      return std::max<std::size_t>(EnumNames<D>::longest + 2, 2 + 18 + kNumberChars);
    } else if constexpr (D::kind == Kind::Boolean) {
      return 5;
    } else if constexpr (D::kind == Kind::Null) {
      return 4;
    } else if constexpr (D::kind == Kind::Sequence) {
      return []<class... M>(schema::List<M...>) -> std::size_t {
        if constexpr (((bound<typename M::type>() > 0) && ...))
          return 2 + (std::size_t{0} + ... + (key_chars<M>() + bound<typename M::type>()));
        else
          return 0;
      }(typename D::members{});
    } else if constexpr (D::kind == Kind::Choice) {
      return []<class... A>(schema::List<A...>) -> std::size_t {
        if constexpr (((bound<typename A::type>() > 0) && ...))
          return 2 + std::max({std::size_t{0}, (key_chars<A>() + bound<typename A::type>())...});
        else
          return 0;
      }(typename D::alternatives{});
    } else {
      return 0;
    }
  }

  // The JER of a bounded D (bound<D>() characters reserved at p); the end, or nullptr when the
  // value holds what the schema does not bound (the caller then writes it the general way).
  template <class D>
  char* fast(char* p, const typename D::value_type& v) {
    if constexpr (D::kind == Kind::Integer) {
      return put_number(p, static_cast<long long>(v));
    } else if constexpr (D::kind == Kind::Enumerated) {
      auto x = static_cast<long long>(v);
      if constexpr (schema::HasCdd4<D>) {
        if (cdd4_) return put_number(p, x);
      }
      if (const EnumName* e = EnumNames<D>::find(x)) {
        std::memcpy(p, e->quoted.data(), e->quoted.size());
        return p + e->quoted.size();
      }
      if (is_outside_root_enumerator(x)) {
        std::memcpy(p, "\"_outsideRoot", 13);
        p = put_number(p + 13, x - outside_root_enumerator(0));
      } else {
        std::memcpy(p, "\"_unknownEnumerator", 19);
        p = put_number(p + 19, x - unknown_enumerator(0));
      }
      *p++ = '"';
      return p;
    } else if constexpr (D::kind == Kind::Boolean) {
      if (v) {
        std::memcpy(p, "true", 4);
        return p + 4;
      }
      std::memcpy(p, "false", 5);
      return p + 5;
    } else if constexpr (D::kind == Kind::Null) {
      (void)v;
      std::memcpy(p, "null", 4);
      return p + 4;
    } else if constexpr (D::kind == Kind::Sequence) {
      if constexpr (D::extensible) {
        if (!v.unknown_extensions.empty()) return nullptr;
      }
      *p++ = '{';
      bool first = true;
      bool ok = [&]<class... M>(schema::List<M...>) {
        return ([&] {
          using T = typename M::type;
          const auto& field = M::get(v);
          if constexpr (M::presence == Presence::Required && !M::extension) {
            p = put_key<M>(p, first);
            first = false;
            return (p = fast<T>(p, field)) != nullptr;
          } else {
            if (!field) return true;
            p = put_key<M>(p, first);
            first = false;
            return (p = fast<T>(p, *field)) != nullptr;
          }
        }() && ...);
      }(typename D::members{});
      if (!ok) return nullptr;
      *p++ = '}';
      return p;
    } else if constexpr (D::kind == Kind::Choice) {
      constexpr std::size_t total = D::alternatives::size;
      if constexpr (D::extensible) {
        if (v.index() == total) return nullptr;
      }
      uper::with_index<total>(v.index(), [&](auto I) {
        using A = typename uper::At<I(), typename D::alternatives>::type;
        *p++ = '{';
        p = put_key<A>(p, true);
        p = fast<typename A::type>(p, std::get<I()>(v));
        if (p) *p++ = '}';
      });
      return p;
    } else {
      static_assert(D::kind != D::kind, "not a bounded kind");
    }
  }

  template <class M>
  char* put_key(char* p, bool first) {
    if constexpr (requires { M::cdd4_name; }) {
      if (cdd4_) return put_key_text<Key<M, true>>(p, first);
    }
    return put_key_text<Key<M, false>>(p, first);
  }
  template <class K>
  static char* put_key_text(char* p, bool first) {
    constexpr std::size_t n = K::text.size();
    if (first) {
      std::memcpy(p, K::text.data() + 1, n - 1);
      return p + n - 1;
    }
    std::memcpy(p, K::text.data(), n);
    return p + n;
  }

  Sink out_;
  bool cdd4_;
  detail::Marks* marks_;  // lenient reading: leave out what was not read

  template <class M, class T>
  void member(const typename T::value_type& v, bool& first) {
    std::optional<uper::PathGuard> g;
    if (marks_) {
      g.emplace(marks_->path, schema::name_in<M>(cdd4_));
      if (marks_->enter() != detail::Marks::At::Print) return;
    }
    key<M>(first);
    first = false;
    value<T>(v);
  }

  // `"name":` (`,"name":` unless first) in the dialect's name.
  template <class M>
  void key(bool first) {
    if constexpr (requires { M::cdd4_name; }) {
      if (cdd4_) return key_of<Key<M, true>>(first);
    }
    key_of<Key<M, false>>(first);
  }
  template <class K>
  void key_of(bool first) {
    out_.reserve(K::text.size());
    out_.put(K::text, first);
  }
};

// ------------------------------------------------------------------ reader
class Reader {
 public:
  uper::Path path;
  std::size_t max_elements = 4096;
  // Where the input first used a name or value form of only one CDD dialect.
  std::optional<std::string> cdd3_at, cdd4_at;

  template <class D>
  void value(const json& j, typename D::value_type& v) {
    if constexpr (D::kind == Kind::Integer) {
      long long x = integer(j);
      constexpr schema::Range r = D::value;
      if (!r.extensible && !r.contains(x))
        fail(Code::ConstraintViolation, "value " + std::to_string(x) + " outside " + uper::range_text(r));
      v = static_cast<typename D::value_type>(x);
    } else if constexpr (D::kind == Kind::Enumerated) {
      if constexpr (schema::HasCdd4<D>) {
        // CDD 4.x writes these as INTEGERs; CDD 3.1 as ENUMERATED names.
        if (j.is_number()) {
          long long x = integer(j);
          if (!D::cdd4::value.contains(x))
            fail(Code::ConstraintViolation,
                 "value " + std::to_string(x) + " outside " + uper::range_text(D::cdd4::value));
          seen(cdd4_at);
          return void(v = static_cast<typename D::value_type>(x));
        }
        if (j.is_string()) {
          // A name only 4.x has (the bicyclist's roadbike): its meaning is clear.
          for (auto& e : D::cdd4::named)
            if (j.get_ref<const std::string&>() == e.name &&
                std::none_of(D::root.begin(), D::root.end(), [&](auto& r) { return r.value == e.value; })) {
              seen(cdd4_at);
              return void(v = static_cast<typename D::value_type>(e.value));
            }
          seen(cdd3_at);
        }
      }
      if (!j.is_string()) fail(Code::InvalidEncoding, "expected an enumerator name (a string), got " + kind_of(j));
      const auto& name = j.get_ref<const std::string&>();
      if (auto x = schema::enumerator_value<D>(name)) return void(v = static_cast<typename D::value_type>(*x));
      constexpr std::string_view unknown = "_unknownEnumerator";
      if (D::extensible && name.starts_with(unknown)) {
        long long k = -1;
        auto digits = std::string_view(name).substr(unknown.size());
        auto r = std::from_chars(digits.data(), digits.data() + digits.size(), k);
        if (r.ec == std::errc{} && r.ptr == digits.data() + digits.size() && k >= 0 &&
            static_cast<std::size_t>(k) >= D::additions.size() && k < (1 << 20))
          return void(v = static_cast<typename D::value_type>(unknown_enumerator(static_cast<std::size_t>(k))));
      }
      fail(Code::ConstraintViolation, "\"" + name + "\" is not one of " + schema::enumerator_names<D>());
    } else if constexpr (D::kind == Kind::Boolean) {
      if (!j.is_boolean()) fail(Code::InvalidEncoding, "expected true or false, got " + kind_of(j));
      v = j.get<bool>();
    } else if constexpr (D::kind == Kind::Null) {
      if (!j.is_null()) fail(Code::InvalidEncoding, "expected null, got " + kind_of(j));
    } else if constexpr (D::kind == Kind::BitString) {
      constexpr bool fixed = D::size.constrained && D::size.lower == D::size.upper && !D::size.extensible;
      std::size_t nbits;
      const json* hex = &j;
      if constexpr (fixed) {
        nbits = static_cast<std::size_t>(D::size.lower);
      } else {
        if (!j.is_object() || !j.contains("value") || !j.contains("length") || j.size() != 2)
          fail(Code::InvalidEncoding, "expected {\"value\": hex, \"length\": bits}, got " + kind_of(j));
        uper::PathGuard g(path, "length");
        long long n = integer(j["length"]);
        if (n < 0 || n > (1 << 20)) fail(Code::LimitExceeded, "bit string length " + std::to_string(n));
        nbits = static_cast<std::size_t>(n);
        hex = &j["value"];
      }
      v.bytes = hex_bytes(*hex);
      v.size = nbits;
      if (v.bytes.size() != (nbits + 7) / 8)
        fail(Code::InvalidEncoding, std::to_string(v.bytes.size()) + " octet(s) of hex for " + std::to_string(nbits) +
                                        " bit(s) (needs " + std::to_string((nbits + 7) / 8) + ")");
      if (nbits % 8 && (v.bytes.back() & ((1u << (8 - nbits % 8)) - 1)))
        fail(Code::InvalidEncoding, "bits set beyond the bit string's length");
      check_size(D::size, nbits, "bits");
    } else if constexpr (D::kind == Kind::OctetString) {
      v = hex_bytes(j);
      check_size(D::size, v.size(), "octets");
    } else if constexpr (D::kind == Kind::Ia5String || D::kind == Kind::Utf8String) {
      if (!j.is_string()) fail(Code::InvalidEncoding, "expected a string, got " + kind_of(j));
      const auto& s = j.get_ref<const std::string&>();
      if constexpr (D::kind == Kind::Ia5String) {
        for (unsigned char c : s)
          if (c > 127) fail(Code::ConstraintViolation, "IA5String with a character outside ASCII");
        check_size(D::size, s.size(), "characters");
      } else {
        check_size(D::size, s.size(), "octets");
      }
      v.assign(s.begin(), s.end());
    } else if constexpr (D::kind == Kind::SequenceOf) {
      if (!j.is_array()) fail(Code::InvalidEncoding, "expected an array, got " + kind_of(j));
      if (j.size() > max_elements)
        fail(Code::LimitExceeded, std::to_string(j.size()) + " elements (limit " + std::to_string(max_elements) + ")");
      if constexpr (schema::HasCdd4<D>) {
        if (!D::size.contains(static_cast<long long>(j.size()))) seen(cdd4_at);  // only 4.x's size can hold it
        check_size(D::cdd4::size, j.size(), "elements");
      } else {
        check_size(D::size, j.size(), "elements");
      }
      v.clear();
      v.resize(j.size());
      for (std::size_t i = 0; i < j.size(); ++i) {
        uper::PathGuard g(path, i);
        value<typename D::element>(j[i], v[i]);
      }
    } else if constexpr (D::kind == Kind::Sequence) {
      sequence<D>(j, v);
    } else if constexpr (D::kind == Kind::Choice) {
      if (!j.is_object() || j.size() != 1)
        fail(Code::InvalidEncoding, "expected an object with exactly one member (the chosen alternative), got " +
                                        (j.is_object() ? std::to_string(j.size()) + " members" : kind_of(j)));
      // Iterators rather than items(): GCC 12 warns falsely on nlohmann's iteration_proxy.
      auto only = j.begin();
      const std::string& name = only.key();
      const json& inner = only.value();
      bool found = false;
      [&]<class... A>(schema::List<A...>) {
        std::size_t i = 0;
        (
            [&] {
              if (!found && (name == A::name || name == schema::name_in<A>(true))) {
                found = true;
                if (name != schema::name_in<A>(true))
                  seen(cdd3_at);
                else if (name != A::name)
                  seen(cdd4_at);
                uper::PathGuard g(path, name.c_str());
                uper::with_index<sizeof...(A)>(i, [&](auto K) {
                  value<typename uper::At<K(), typename D::alternatives>::type::type>(inner, v.template emplace<K()>());
                });
              }
              ++i;
            }(),
            ...);
      }(typename D::alternatives{});
      if (found) return;
      if constexpr (D::extensible) {
        if (name == "_unknownAlternative") {
          uper::PathGuard g(path, "_unknownAlternative");
          UnknownAlternative u;
          u.index = static_cast<std::size_t>(member_integer(inner, "index", 0, 1 << 20));
          u.bytes = member_hex(inner, "uper");
          v = std::move(u);
          return;
        }
      }
      std::string names;
      [&]<class... A>(schema::List<A...>) {
        ((names += std::string(names.empty() ? "" : ", ") + A::name), ...);
      }(typename D::alternatives{});
      fail(Code::InvalidEncoding, "\"" + name + "\" is not an alternative (" + names + ")");
    } else {
      static_assert(D::kind != D::kind, "unsupported kind");
    }
  }

  [[noreturn]] void fail(Code code, std::string msg) const {
    throw uper::CodecFailure{Diagnostic{Severity::Error, code, path.str(), std::move(msg), Diagnostic::npos}};
  }

 private:
  void seen(std::optional<std::string>& at) {
    if (!at) at = path.str();
    if (cdd3_at && cdd4_at)
      fail(Code::InvalidEncoding,
           "mixes the CDD dialects: " + *cdd3_at + " has CDD 3.1's form, " + *cdd4_at + " CDD 4.x's");
  }

  template <class D>
  void sequence(const json& j, typename D::value_type& v) {
    if (!j.is_object()) fail(Code::InvalidEncoding, "expected an object, got " + kind_of(j));
    std::size_t used = 0;
    [&]<class... M>(schema::List<M...>) {
      (
          [&] {
            using T = typename M::type;
            auto& field = M::get(v);
            auto it = j.find(M::name);
            const char* name = M::name;
            if constexpr (requires { M::cdd4_name; }) {
              auto it4 = j.find(M::cdd4_name);
              if (it != j.end() && it4 != j.end()) {
                uper::PathGuard g(path, M::cdd4_name);
                fail(Code::InvalidEncoding,
                     std::string("the same member under its CDD 3.1 name \"") + M::name + "\" and its CDD 4.x name");
              }
              if (it4 != j.end()) {
                it = it4;
                name = M::cdd4_name;
                uper::PathGuard g(path, name);
                seen(cdd4_at);
              } else if (it != j.end()) {
                uper::PathGuard g(path, name);
                seen(cdd3_at);
              }
            }
            uper::PathGuard g(path, name);
            if constexpr (M::presence == Presence::Required && !M::extension) {
              if (it == j.end()) fail(Code::InvalidEncoding, "required member missing");
              ++used;
              if constexpr (T::kind == Kind::OpenType)
                open<T>(*it, field, M::key(v), M::key_name);
              else
                value<T>(*it, field);
            } else {
              if (it == j.end()) return;
              ++used;
              field.emplace();
              value<T>(*it, *field);
              if constexpr (M::presence == Presence::Default) {
                // X.697 lets the sender give a DEFAULT value; the model holds it as absent.
                if (*field == M::default_value()) field.reset();
              }
            }
          }(),
          ...);
    }(typename D::members{});
    if constexpr (D::extensible) {
      auto it = j.find("_unknownExtensions");
      if (it != j.end()) {
        ++used;
        uper::PathGuard g(path, "_unknownExtensions");
        auto& u = v.unknown_extensions;
        u.count = static_cast<std::size_t>(member_integer(*it, "count", 1, 1 << 16));
        auto p = it->find("present");
        if (p == it->end() || !p->is_array()) fail(Code::InvalidEncoding, "\"present\" must be an array");
        for (std::size_t i = 0; i < p->size(); ++i) {
          uper::PathGuard gp(path, "present");
          uper::PathGuard gi(path, i);
          auto index =
              static_cast<std::size_t>(member_integer((*p)[i], "index", 0, static_cast<long long>(u.count) - 1));
          if (!u.present.empty() && index <= u.present.back().first)
            fail(Code::InvalidEncoding, "indexes must increase");
          u.present.emplace_back(index, member_hex((*p)[i], "uper"));
        }
      }
    }
    if (used != j.size()) {
      for (auto it = j.begin(); it != j.end(); ++it) {
        const std::string& name = it.key();
        bool known = name == "_unknownExtensions" && D::extensible;
        [&]<class... M>(schema::List<M...>) {
          ((known |= name == M::name || name == schema::name_in<M>(true)), ...);
        }(typename D::members{});
        if (!known) {
          std::string names;
          [&]<class... M>(schema::List<M...>) {
            ((names += std::string(names.empty() ? "" : ", ") + M::name), ...);
          }(typename D::members{});
          fail(Code::InvalidEncoding, "unknown member \"" + name + "\" (members: " + names + ")");
        }
      }
    }
  }

  template <class D>
  void open(const json& j, typename D::value_type& v, std::int64_t key, const char* key_name) {
    if (j.is_object() && j.size() == 1 && j.contains("_opaque")) {
      uper::PathGuard g(path, "_opaque");
      bool known = false;
      [&]<class... A>(schema::List<A...>) { ((known |= A::id == key), ...); }(typename D::alternatives{});
      if (known)
        fail(Code::MismatchedOpenType, std::string(key_name) + " " + std::to_string(key) +
                                           " names a known type; give its value, not opaque bytes");
      v = OpaqueValue{hex_bytes(j["_opaque"])};
      if (std::get<OpaqueValue>(v).bytes.empty()) fail(Code::InvalidEncoding, "opaque value of zero octets");
      return;
    }
    bool found = false;
    [&]<class... A>(schema::List<A...>) {
      std::size_t i = 0;
      (
          [&] {
            if (!found && A::id == key) {
              found = true;
              uper::with_index<sizeof...(A)>(i, [&](auto K) {
                value<typename uper::At<K(), typename D::alternatives>::type::type>(j, v.template emplace<K()>());
              });
            }
            ++i;
          }(),
          ...);
    }(typename D::alternatives{});
    if (!found)
      fail(Code::MismatchedOpenType,
           std::string(key_name) + " " + std::to_string(key) +
               " is unknown to this schema; give the value as {\"_opaque\": hex of its UPER}");
  }

  static std::string kind_of(const json& j) {
    switch (j.type()) {
      case json::value_t::null: return "null";
      case json::value_t::object: return "an object";
      case json::value_t::array: return "an array";
      case json::value_t::string: return "a string";
      case json::value_t::boolean: return "a boolean";
      case json::value_t::number_integer:
      case json::value_t::number_unsigned: return "an integer";
      case json::value_t::number_float: return "a non-integer number";
      default: return "an unsupported value";
    }
  }

  long long integer(const json& j) const {
    if (j.is_number_integer() && !j.is_number_unsigned()) return j.get<long long>();
    if (j.is_number_unsigned()) {
      auto u = j.get<unsigned long long>();
      if (u > static_cast<unsigned long long>(INT64_MAX)) fail(Code::LimitExceeded, "integer beyond 64 bits");
      return static_cast<long long>(u);
    }
    fail(Code::InvalidEncoding, "expected an integer, got " + kind_of(j));
  }

  long long member_integer(const json& j, const char* name, long long lo, long long hi) {
    if (!j.is_object() || !j.contains(name)) fail(Code::InvalidEncoding, std::string("missing \"") + name + "\"");
    uper::PathGuard g(path, name);
    long long x = integer(j[name]);
    if (x < lo || x > hi) fail(Code::ConstraintViolation, "value " + std::to_string(x) + " outside its range");
    return x;
  }

  Bytes member_hex(const json& j, const char* name) {
    if (!j.is_object() || !j.contains(name)) fail(Code::InvalidEncoding, std::string("missing \"") + name + "\"");
    uper::PathGuard g(path, name);
    Bytes b = hex_bytes(j[name]);
    if (b.empty()) fail(Code::InvalidEncoding, "zero octets");
    return b;
  }

  Bytes hex_bytes(const json& j) const {
    if (!j.is_string()) fail(Code::InvalidEncoding, "expected a hex string, got " + kind_of(j));
    const auto& s = j.get_ref<const std::string&>();
    if (s.size() % 2) fail(Code::InvalidEncoding, "hex string with an odd number of digits");
    Bytes out(s.size() / 2);
    for (std::size_t i = 0; i < s.size(); ++i) {
      char c = s[i];
      int d = c >= '0' && c <= '9'   ? c - '0'
              : c >= 'a' && c <= 'f' ? c - 'a' + 10
              : c >= 'A' && c <= 'F' ? c - 'A' + 10
                                     : -1;
      if (d < 0) fail(Code::InvalidEncoding, "'" + std::string(1, c) + "' is not a hex digit");
      out[i / 2] = static_cast<std::uint8_t>(out[i / 2] | (i % 2 ? d : d << 4));
    }
    return out;
  }

  void check_size(const schema::Range& r, std::size_t n, const char* what) const {
    if (!r.extensible && !r.contains(static_cast<long long>(n)))
      fail(Code::ConstraintViolation, std::to_string(n) + " " + what + ", outside SIZE" + uper::range_text(r));
  }
};

}  // namespace

void append_jer(std::string& out, const Message& message, Cdd names) {
  Writer w(out, names == Cdd::V2_4_1);
  if (auto* m1 = std::get_if<v1::CPM>(&message))
    w.value<v1::schema::CPM>(*m1);
  else
    w.value<v2::schema::CollectivePerceptionMessage>(std::get<v2::CollectivePerceptionMessage>(message));
  w.done();
}

void append_jer(std::string& out, const LenientResult& r) {
  const bool cdd4 = names_of(r.cdd.value_or(CddReading::Either)) == Cdd::V2_4_1;
  detail::Marks marks(r, cdd4);
  if (r.message && !marks.stopped_at_root()) {
    Writer w(out, cdd4, &marks);
    if (auto* m1 = std::get_if<v1::CPM>(&*r.message))
      w.value<v1::schema::CPM>(*m1);
    else
      w.value<v2::schema::CollectivePerceptionMessage>(std::get<v2::CollectivePerceptionMessage>(*r.message));
    w.done();
  } else {
    out += "{}";
  }
  // What the reading found, under names that no ASN.1 identifier can take.
  out.pop_back();
  bool first = out.back() == '{';
  auto finding = [&](const Diagnostic& d, bool with_rule) {
    out += "{\"path\":";
    append_json_string(out, d.path);
    out += ",\"bit\":";
    out += d.bit_offset == Diagnostic::npos ? std::string("null") : std::to_string(d.bit_offset);
    if (with_rule) {
      out += ",\"rule\":";
      append_json_string(out, d.rule.empty() ? cpm::to_string(d.code) : d.rule);
    }
    out += ",\"message\":";
    append_json_string(out, d.message);
    out += '}';
  };
  if (r.stopped) {
    out += first ? "" : ",";
    first = false;
    out += "\"_stopped\":";
    finding(*r.stopped, false);
  }
  if (!r.violations.empty()) {
    out += first ? "" : ",";
    out += "\"_violations\":[";
    for (std::size_t i = 0; i < r.violations.size(); ++i) {
      if (i) out += ',';
      finding(r.violations[i], true);
    }
    out += ']';
  }
  out += '}';
}

std::string to_jer(const Message& message, Cdd names) {
  std::string s;
  append_jer(s, message, names);
  return s;
}

DecodeResult from_jer_json(const json& j, const DecodeOptions& options) {
  DecodeResult r;
  Reader rd;
  rd.max_elements = options.max_elements;
  try {
    if (!j.is_object()) rd.fail(Code::InvalidEncoding, "a CPM is a JSON object");
    long long version = -1;
    {
      auto h = j.find("header");
      if (h == j.end() || !h->is_object() || !h->contains("protocolVersion") ||
          !(*h)["protocolVersion"].is_number_integer()) {
        uper::PathGuard g(rd.path, "header");
        uper::PathGuard g2(rd.path, "protocolVersion");
        rd.fail(Code::InvalidEncoding, "missing or not an integer; it selects the version (1 or 2)");
      }
      version = (*h)["protocolVersion"].get<long long>();
    }
    if (version == 1) {
      v1::CPM m{};
      rd.value<v1::schema::CPM>(j, m);
      r.message = std::move(m);
    } else if (version == 2) {
      v2::CollectivePerceptionMessage m{};
      rd.value<v2::schema::CollectivePerceptionMessage>(j, m);
      r.message = std::move(m);
      r.cdd = rd.cdd4_at ? CddReading::Cdd4 : rd.cdd3_at ? CddReading::Cdd3 : CddReading::Either;
    } else {
      r.error = Diagnostic{
          Severity::Error, Code::UnsupportedVersion, "header.protocolVersion",
          "protocolVersion " + std::to_string(version) + " is neither 1 (ETSI TR 103 562) nor 2 (ETSI TS 103 324)",
          Diagnostic::npos};
      return r;
    }
  } catch (uper::CodecFailure& f) {
    r.error = std::move(f.diag);
    r.message.reset();
    return r;
  }
  detail::apply_findings(r, validate(*r.message, names_of(r.cdd.value_or(CddReading::Either))), options.strict);
  if (r.error) {
    r.message.reset();
    r.warnings.clear();
  }
  return r;
}

DecodeResult from_jer(std::string_view text, const DecodeOptions& options) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {  // parse_error, and out_of_range for numbers beyond 64 bits
    DecodeResult r;
    // e.what() starts with "[json.exception.parse_error.101] parse error at line 1, column 5: ..."
    std::string what = e.what();
    auto p = what.find("] ");
    r.error = Diagnostic{Severity::Error, Code::InvalidEncoding, "",
                         "malformed JSON: " + (p == std::string::npos ? what : what.substr(p + 2)), Diagnostic::npos};
    return r;
  }
  return from_jer_json(j, options);
}

}  // namespace cpm
