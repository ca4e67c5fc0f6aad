// Visits every value of a decoded message together with its schema type and
// field path; the semantic rules (semantics.cpp) are written against it.
#pragma once
#include "uper.hpp"

namespace cpm::walk {

template <class D, class F>
void walk(const typename D::value_type& v, uper::Path& path, F& f) {
  using schema::Kind;
  f.template node<D>(v, path);
  if constexpr (D::kind == Kind::Sequence) {
    [&]<class... M>(schema::List<M...>) {
      (
          [&] {
            using T = typename M::type;
            const auto& field = M::get(v);
            uper::PathGuard g(path, path.name<M>());
            if constexpr (M::presence == schema::Presence::Required && !M::extension) {
              walk<T>(field, path, f);
            } else {
              if (field) walk<T>(*field, path, f);
            }
          }(),
          ...);
    }(typename D::members{});
  } else if constexpr (D::kind == Kind::SequenceOf) {
    for (std::size_t i = 0; i < v.size(); ++i) {
      uper::PathGuard g(path, i);
      walk<typename D::element>(v[i], path, f);
    }
  } else if constexpr (D::kind == Kind::Choice) {
    uper::with_index<D::alternatives::size>(v.index(), [&](auto I) {
      using A = typename uper::At<I(), typename D::alternatives>::type;
      uper::PathGuard g(path, path.name<A>());
      walk<typename A::type>(std::get<I()>(v), path, f);
    });
  } else if constexpr (D::kind == Kind::OpenType) {
    uper::with_index<D::alternatives::size>(v.index(), [&](auto I) {
      using A = typename uper::At<I(), typename D::alternatives>::type;
      walk<typename A::type>(std::get<I()>(v), path, f);
    });
  }
}

}  // namespace cpm::walk
