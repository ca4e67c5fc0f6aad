// The text tree over the compile-time schema; units.cpp says what each INTEGER
// DE means physically.
#include "cpm/text.hpp"

#include "cpm/v1/schema.hpp"
#include "cpm/v2/schema.hpp"
#include "marks.hpp"
#include "units.hpp"
#include "uper.hpp"

namespace cpm {
namespace {

using schema::Kind;
using schema::Presence;

constexpr const char* kHex = "0123456789abcdef";

class TextWriter {
 public:
  TextWriter(std::string& out, int version, bool cdd4, detail::Marks* marks = nullptr)
      : out_(out), version_(version), cdd4_(cdd4), marks_(marks) {}

  // One member: "name: value" on a line, or "name" and its children below.
  // `seg`: its path segment (a member name or an element index).
  template <class D, class Seg>
  void member(const char* name, Seg seg, const typename D::value_type& v, int depth) {
    if (!marks_) return member_line<D>(name, v, depth);
    uper::PathGuard g(marks_->path, seg);
    switch (marks_->enter()) {
      case detail::Marks::At::Skip: return;
      case detail::Marks::At::Stop:
        line(depth);
        out_ += name;
        mark();
        out_ += "  <-- reading stopped here: " + marks_->result().stopped->message + " [" +
                detail::rule_and_bit(*marks_->result().stopped) + "]";
        return;
      case detail::Marks::At::Print: return member_line<D>(name, v, depth);
    }
  }

  template <class D>
  void children(const typename D::value_type& v, int depth) {
    [&]<class... M>(schema::List<M...>) {
      (
          [&] {
            using T = typename M::type;
            const auto& field = M::get(v);
            const char* name = schema::name_in<M>(cdd4_);
            if constexpr (M::presence == Presence::Required && !M::extension) {
              member<T>(name, name, field, depth);
            } else if (field) {
              member<T>(name, name, *field, depth);
            } else if constexpr (M::presence == Presence::Default) {
              std::optional<uper::PathGuard> g;
              if (marks_) {
                g.emplace(marks_->path, name);
                if (marks_->enter() != detail::Marks::At::Print) return;
              }
              member_line<T>(name, M::default_value(), depth);
              out_ += "  (DEFAULT, not sent)";
            }
          }(),
          ...);
    }(typename D::members{});
    if constexpr (D::extensible) {
      for (auto& [i, b] : v.unknown_extensions.present) {
        line(depth);
        out_ += "unknown extension addition " + std::to_string(i) + " (UPER " + hex(b) + ")";
      }
    }
  }

  // Lenient reading: the violations no member took (e.g. octets after the PDU).
  void untaken_violations(int depth) {
    if (!marks_) return;
    for (auto* d : marks_->untaken()) {
      line(depth);
      out_ += (d->path.empty() ? "<message>" : d->path) + "  <-- VIOLATION: " + d->message + " [" +
              detail::rule_and_bit(*d) + "]";
    }
  }

 private:
  std::string& out_;
  int version_;
  bool cdd4_;             // CDD 4.x names and value forms (v2)
  detail::Marks* marks_;  // lenient reading: violations inline, nothing after the stop

  // Appends the violations of the member at the current path to its line.
  void mark() {
    if (!marks_) return;
    for (auto* d : marks_->take_here())
      out_ += "  <-- VIOLATION: " + d->message + " [" + detail::rule_and_bit(*d) + "]";
  }

  template <class D>
  void member_line(const char* name, const typename D::value_type& v, int depth) {
    line(depth);
    out_ += name;
    if constexpr (D::kind == Kind::Sequence) {
      mark();
      children<D>(v, depth + 1);
    } else if constexpr (D::kind == Kind::SequenceOf) {
      out_ += " [" + std::to_string(v.size()) + (v.size() == 1 ? " item]" : " items]");
      mark();
      for (std::size_t i = 0; i < v.size(); ++i) member<typename D::element>(index(i).c_str(), i, v[i], depth + 1);
    } else if constexpr (D::kind == Kind::Choice) {
      constexpr std::size_t total = D::alternatives::size;
      if constexpr (D::extensible) {
        if (v.index() == total) {
          auto& u = std::get<UnknownAlternative>(v);
          out_ += ": unknown extension alternative " + std::to_string(u.index) + " (UPER " + hex(u.bytes) + ")";
          return;
        }
      }
      mark();
      uper::with_index<total>(v.index(), [&](auto I) {
        using A = typename uper::At<I(), typename D::alternatives>::type;
        out_ += ": ";
        out_ += schema::name_in<A>(cdd4_);
        std::optional<uper::PathGuard> g;
        if (marks_) {
          g.emplace(marks_->path, schema::name_in<A>(cdd4_));
          if (marks_->enter() != detail::Marks::At::Print) {
            out_ += "  <-- reading stopped here: " + marks_->result().stopped->message + " [" +
                    detail::rule_and_bit(*marks_->result().stopped) + "]";
            return;
          }
        }
        if constexpr (is_leaf<typename A::type>()) {
          out_ += " = ";
          leaf<typename A::type>(std::get<I()>(v));
          mark();
        } else {
          member_body<typename A::type>(std::get<I()>(v), depth + 1);
        }
      });
    } else if constexpr (D::kind == Kind::OpenType) {
      if (auto* opaque = std::get_if<OpaqueValue>(&v)) {
        out_ += ": unknown container (UPER " + hex(opaque->bytes) + ")";
        return;
      }
      uper::with_index<D::alternatives::size>(v.index(), [&](auto I) {
        using A = typename uper::At<I(), typename D::alternatives>::type;
        out_ += ": ";
        out_ += schema::name_in<A>(cdd4_);
        member_body<typename A::type>(std::get<I()>(v), depth + 1);
      });
    } else {
      out_ += ": ";
      leaf<D>(v);
      mark();
    }
  }

  template <class D>
  static constexpr bool is_leaf() {
    return D::kind != Kind::Sequence && D::kind != Kind::SequenceOf && D::kind != Kind::Choice &&
           D::kind != Kind::OpenType;
  }

  // The part after the name for a value whose name is already printed.
  template <class D>
  void member_body(const typename D::value_type& v, int depth) {
    if constexpr (D::kind == Kind::Sequence) {
      mark();
      children<D>(v, depth);
    } else if constexpr (D::kind == Kind::SequenceOf) {
      out_ += " [" + std::to_string(v.size()) + (v.size() == 1 ? " item]" : " items]");
      mark();
      for (std::size_t i = 0; i < v.size(); ++i) member<typename D::element>(index(i).c_str(), i, v[i], depth);
    } else if constexpr (D::kind == Kind::Choice || D::kind == Kind::OpenType) {
      // a CHOICE directly inside a CHOICE: print it as a child line (no path segment of its own)
      member_line<D>(D::xml_tag, v, depth);
    } else {
      out_ += " = ";
      leaf<D>(v);
    }
  }

  template <class D>
  void leaf(const typename D::value_type& v) {
    if constexpr (D::kind == Kind::Integer) {
      auto x = static_cast<long long>(v);
      out_ += std::to_string(x);
      const units::Unit* u = units::find(version_, D::name);
      if (!u && D::xml_tag) u = units::find(version_, D::xml_tag);
      if (u) {
        out_ += "  (";
        out_ += units::describe(*u, x);
        out_ += ')';
      }
    } else if constexpr (D::kind == Kind::Enumerated) {
      auto x = static_cast<long long>(v);
      if constexpr (schema::HasCdd4<D>) {
        if (cdd4_) {  // an INTEGER in CDD 4.x: the number, and its name where 4.x gives one
          const char* n4 = schema::cdd4_name<D>(x);
          out_ += std::to_string(x);
          if (n4) out_ += std::string("  (") + n4 + ")";
          return;
        }
      }
      const char* name = schema::enumerator_name<D>(x);
      if (name) {
        out_ += name;
        out_ += " (" + std::to_string(x) + ")";
      } else if (is_outside_root_enumerator(x)) {  // lenient reading only
        out_ += "index " + std::to_string(x - outside_root_enumerator(0)) + " (no enumerator)";
      } else {
        out_ += "unknown extension enumerator " + std::to_string(x - unknown_enumerator(0));
      }
    } else if constexpr (D::kind == Kind::Boolean) {
      out_ += v ? "true" : "false";
    } else if constexpr (D::kind == Kind::Null) {
      (void)v;
      out_ += "(present)";
    } else if constexpr (D::kind == Kind::BitString) {
      for (std::size_t i = 0; i < v.size; ++i) out_ += v.bit(i) ? '1' : '0';
      if (v.size == 0) out_ += "(empty)";
      named_bits<D>(v);
    } else if constexpr (D::kind == Kind::OctetString) {
      out_ += v.empty() ? "(empty)" : hex(v);
    } else if constexpr (D::kind == Kind::Ia5String || D::kind == Kind::Utf8String) {
      out_ += '"';
      out_.append(v.begin(), v.end());
      out_ += '"';
    }
  }

  template <class D>
  void named_bits(const BitString& v) {
    if constexpr (requires { D::named_bits; }) {
      std::string set;
      for (auto& nb : D::named_bits)
        if (static_cast<std::size_t>(nb.value) < v.size && v.bit(static_cast<std::size_t>(nb.value)))
          set += std::string(set.empty() ? "" : ", ") + nb.name;
      if (!set.empty()) out_ += "  (" + set + ")";
    }
  }

  void line(int depth) {
    if (!out_.empty() && out_.back() != '\n') out_ += '\n';
    out_.append(static_cast<std::size_t>(depth) * 2, ' ');
  }
  static std::string index(std::size_t i) { return "[" + std::to_string(i) + "]"; }
  static std::string hex(const Bytes& b) {
    std::string s;
    for (auto x : b) {
      s += kHex[x >> 4];
      s += kHex[x & 15];
    }
    return s;
  }
};

}  // namespace

void append_text(std::string& out, const Message& message, int indent, Cdd names) {
  std::string body;
  TextWriter w(body, version_of(message), names == Cdd::V2_4_1);
  if (auto* m1 = std::get_if<v1::CPM>(&message))
    w.children<v1::schema::CPM>(*m1, indent);
  else
    w.children<v2::schema::CollectivePerceptionMessage>(std::get<v2::CollectivePerceptionMessage>(message), indent);
  out += body;
  out += '\n';
}

void append_text(std::string& out, const LenientResult& r, int indent) {
  const Cdd names = names_of(r.cdd.value_or(CddReading::Either));
  detail::Marks marks(r, names == Cdd::V2_4_1);
  std::string body;
  if (r.message) {
    TextWriter w(body, version_of(*r.message), names == Cdd::V2_4_1, &marks);
    if (marks.stopped_at_root()) {
      body.append(static_cast<std::size_t>(indent) * 2, ' ');
      body +=
          "<message>  <-- reading stopped here: " + r.stopped->message + " [" + detail::rule_and_bit(*r.stopped) + "]";
    } else if (auto* m1 = std::get_if<v1::CPM>(&*r.message)) {
      w.children<v1::schema::CPM>(*m1, indent);
    } else {
      w.children<v2::schema::CollectivePerceptionMessage>(std::get<v2::CollectivePerceptionMessage>(*r.message),
                                                          indent);
    }
    w.untaken_violations(indent);
  } else if (r.stopped) {
    body.append(static_cast<std::size_t>(indent) * 2, ' ');
    body +=
        "<message>  <-- reading stopped here: " + r.stopped->message + " [" + detail::rule_and_bit(*r.stopped) + "]";
  }
  out += body;
  out += '\n';
}

std::string to_text(const Message& message, Cdd names) {
  std::string s;
  append_text(s, message, 0, names);
  return s;
}

}  // namespace cpm
