// The first place where two values of one schema type differ, with each
// value as short text. Used to name what a CPM v2 message means in one CDD
// dialect and in the other when it decodes in both (codec.cpp).
#pragma once
#include <optional>
#include <string>

#include "uper.hpp"

namespace cpm::detail {

struct Difference {
  std::string path;
  std::string a, b;  // the two values, each in its own dialect's terms
};

// A leaf value as text; `cdd4` chooses how a type that differs by dialect is shown.
template <class D>
std::string value_text(const typename D::value_type& v, bool cdd4) {
  using schema::Kind;
  if constexpr (D::kind == Kind::Integer) {
    return std::to_string(v);
  } else if constexpr (D::kind == Kind::Enumerated) {
    auto n = static_cast<long long>(v);
    const char* name = schema::enumerator_or_cdd4_name<D>(n);
    if constexpr (schema::HasCdd4<D>) {
      if (cdd4) return std::to_string(n) + (name ? std::string(" (") + name + ")" : "");
    }
    return name ? std::string(name) : std::to_string(n);
  } else if constexpr (D::kind == Kind::Boolean) {
    return v ? "TRUE" : "FALSE";
  } else if constexpr (D::kind == Kind::SequenceOf) {
    return std::to_string(v.size()) + " element(s)";
  } else if constexpr (D::kind == Kind::Choice || D::kind == Kind::OpenType) {
    std::string out = "other";
    uper::with_index<D::alternatives::size>(v.index(), [&](auto I) {
      using A = typename uper::At<I(), typename D::alternatives>::type;
      out = schema::name_in<A>(cdd4);
    });
    return out;
  } else {
    return "a different value";
  }
}

template <class D>
std::optional<Difference> first_difference(const typename D::value_type& a, const typename D::value_type& b,
                                           uper::Path& path) {
  using schema::Kind;
  std::optional<Difference> d;
  auto here = [&](std::string ta, std::string tb) { d = Difference{path.str(), std::move(ta), std::move(tb)}; };
  if constexpr (D::kind == Kind::Sequence) {
    [&]<class... M>(schema::List<M...>) {
      (
          [&] {
            if (d) return;
            using T = typename M::type;
            const auto& fa = M::get(a);
            const auto& fb = M::get(b);
            uper::PathGuard g(path, path.name<M>());
            if constexpr (M::presence == schema::Presence::Required && !M::extension) {
              d = first_difference<T>(fa, fb, path);
            } else {
              if (fa.has_value() != fb.has_value())
                here(fa ? "present" : "absent", fb ? "present" : "absent");
              else if (fa)
                d = first_difference<T>(*fa, *fb, path);
            }
          }(),
          ...);
    }(typename D::members{});
    if constexpr (D::extensible) {
      if (!d && !(a.unknown_extensions == b.unknown_extensions)) here("other extensions", "other extensions");
    }
  } else if constexpr (D::kind == Kind::SequenceOf) {
    std::size_t n = std::min(a.size(), b.size());
    for (std::size_t i = 0; i < n && !d; ++i) {
      uper::PathGuard g(path, i);
      d = first_difference<typename D::element>(a[i], b[i], path);
    }
    if (!d && a.size() != b.size()) here(value_text<D>(a, false), value_text<D>(b, true));
  } else if constexpr (D::kind == Kind::Choice || D::kind == Kind::OpenType) {
    if (a.index() != b.index()) {
      here(value_text<D>(a, false), value_text<D>(b, true));
    } else {
      uper::with_index<D::alternatives::size>(a.index(), [&](auto I) {
        using A = typename uper::At<I(), typename D::alternatives>::type;
        if constexpr (D::kind == Kind::Choice) {
          uper::PathGuard g(path, path.name<A>());
          d = first_difference<typename A::type>(std::get<I()>(a), std::get<I()>(b), path);
        } else {
          d = first_difference<typename A::type>(std::get<I()>(a), std::get<I()>(b), path);
        }
      });
      if (!d && !(a == b)) here("other bytes", "other bytes");  // unknown alternatives / opaque values
    }
  } else {
    if (!(a == b)) here(value_text<D>(a, false), value_text<D>(b, true));
  }
  return d;
}

}  // namespace cpm::detail
