// Generic XER writer over the compile-time schema. Layout follows asn1c's
// basic XER (4-space indentation, one element per line) so that the two can be
// compared text for text in the tests.
#include "cpm/xer.hpp"

#include "cpm/v1/schema.hpp"
#include "cpm/v2/schema.hpp"
#include "uper.hpp"

namespace cpm {
namespace {

using schema::Kind;

class Writer {
 public:
  std::string out;
  bool cdd4 = false;  // CDD 4.x names and value forms

  template <class D>
  void value(const typename D::value_type& v, int depth) {
    if constexpr (D::kind == Kind::Integer) {
      out += std::to_string(v);
    } else if constexpr (D::kind == Kind::Enumerated) {
      auto x = static_cast<long long>(v);
      if constexpr (schema::HasCdd4<D>) {
        if (cdd4) return void(out += std::to_string(x));  // an INTEGER in CDD 4.x
      }
      const char* name = schema::enumerator_name<D>(x);
      if (name) {
        out += '<';
        out += name;
        out += "/>";
      } else {
        out += "<!-- unknown extension enumerator " + std::to_string(x - unknown_enumerator(0)) + " -->";
      }
    } else if constexpr (D::kind == Kind::Boolean) {
      out += v ? "<true/>" : "<false/>";
    } else if constexpr (D::kind == Kind::Null) {
      (void)v;
    } else if constexpr (D::kind == Kind::BitString) {
      for (std::size_t i = 0; i < v.size; ++i) out += v.bit(i) ? '1' : '0';
    } else if constexpr (D::kind == Kind::OctetString) {
      hex(v);
    } else if constexpr (D::kind == Kind::Ia5String || D::kind == Kind::Utf8String) {
      escape(v);
    } else if constexpr (D::kind == Kind::SequenceOf) {
      for (auto& e : v) {
        newline(depth + 1);
        using E = typename D::element;
        element<E>(E::xml_tag, e, depth + 1);
      }
      newline(depth);
    } else if constexpr (D::kind == Kind::Sequence) {
      [&]<class... M>(schema::List<M...>) {
        (
            [&] {
              using T = typename M::type;
              const auto& field = M::get(v);
              if constexpr (M::presence == schema::Presence::Required && !M::extension) {
                newline(depth + 1);
                if constexpr (T::kind == Kind::OpenType)
                  open<T>(schema::name_in<M>(cdd4), field, depth + 1);
                else
                  element<T>(schema::name_in<M>(cdd4), field, depth + 1);
              } else if (field) {
                newline(depth + 1);
                element<T>(schema::name_in<M>(cdd4), *field, depth + 1);
              } else if constexpr (M::presence == schema::Presence::Default) {
                newline(depth + 1);
                element<T>(schema::name_in<M>(cdd4), M::default_value(), depth + 1);
              }
            }(),
            ...);
      }(typename D::members{});
      if constexpr (D::extensible) {
        for (auto& [i, b] : v.unknown_extensions.present) {
          newline(depth + 1);
          out += "<!-- unknown extension addition " + std::to_string(i) + ": ";
          hex(b);
          out += " -->";
        }
      }
      newline(depth);
    } else if constexpr (D::kind == Kind::Choice) {
      newline(depth + 1);
      constexpr std::size_t total = D::alternatives::size;
      if constexpr (D::extensible) {
        if (v.index() == total) {
          auto& u = std::get<UnknownAlternative>(v);
          out += "<!-- unknown extension alternative " + std::to_string(u.index) + ": ";
          hex(u.bytes);
          out += " -->";
          newline(depth);
          return;
        }
      }
      uper::with_index<total>(v.index(), [&](auto I) {
        using A = typename uper::At<I(), typename D::alternatives>::type;
        element<typename A::type>(schema::name_in<A>(cdd4), std::get<I()>(v), depth + 1);
      });
      newline(depth);
    }
  }

 private:
  template <class D>
  void element(const char* tag, const typename D::value_type& v, int depth) {
    if constexpr (D::kind == Kind::Null) {
      out += '<';
      out += tag;
      out += "/>";
      return;
    }
    out += '<';
    out += tag;
    out += '>';
    value<D>(v, depth);
    out += "</";
    out += tag;
    out += '>';
  }

  template <class D>
  void open(const char* tag, const typename D::value_type& v, int depth) {
    out += '<';
    out += tag;
    out += '>';
    newline(depth + 1);
    if (auto* opaque = std::get_if<OpaqueValue>(&v)) {
      out += "<!-- unknown container: ";
      hex(opaque->bytes);
      out += " -->";
    } else {
      uper::with_index<D::alternatives::size>(v.index(), [&](auto I) {
        using A = typename uper::At<I(), typename D::alternatives>::type;
        element<typename A::type>(schema::name_in<A>(cdd4), std::get<I()>(v), depth + 1);
      });
    }
    newline(depth);
    out += "</";
    out += tag;
    out += '>';
  }

  void newline(int depth) {
    out += '\n';
    out.append(static_cast<std::size_t>(depth) * 4, ' ');
  }
  void hex(const Bytes& b) {
    static const char* d = "0123456789ABCDEF";
    for (auto x : b) {
      out += d[x >> 4];
      out += d[x & 15];
    }
  }
  void escape(const std::string& s) {
    for (char c : s) {
      switch (c) {
        case '<': out += "&lt;"; break;
        case '>': out += "&gt;"; break;
        case '&': out += "&amp;"; break;
        default: out += c;
      }
    }
  }
};

template <class D>
std::string write(const typename D::value_type& v, bool cdd4) {
  Writer w;
  w.cdd4 = cdd4;
  w.out += '<';
  w.out += D::name;
  w.out += '>';
  w.value<D>(v, 0);
  w.out += "</";
  w.out += D::name;
  w.out += ">\n";
  return std::move(w.out);
}

}  // namespace

std::string to_xer(const Message& message, Cdd names) {
  if (auto* m1 = std::get_if<v1::CPM>(&message)) return write<v1::schema::CPM>(*m1, false);
  return write<v2::schema::CollectivePerceptionMessage>(std::get<v2::CollectivePerceptionMessage>(message),
                                                        names == Cdd::V2_4_1);
}

}  // namespace cpm
