// Visits the values of a decoded message together with their schema type and
// field path; validate() runs the semantic rules (rules_impl.hpp) over a message with it.
// A visitor F may say which types it looks at (F::template visits<D>()): the walk
// then enters only the values that hold such a type somewhere, decided at compile
// time, so the rules cost what the few types they check cost, not a second pass
// over every field. Without it, every value is visited.
#pragma once
#include "uper.hpp"

namespace cpm::walk {

template <class D, class F>
constexpr bool visits() {
  if constexpr (requires { F::template visits<D>(); })
    return F::template visits<D>();
  else
    return true;
}

template <class D, class F>
constexpr bool enters();
template <class D, class F>
inline constexpr bool enters_v = enters<D, F>();

// Whether F visits D or a type inside it.
template <class D, class F>
constexpr bool enters() {
  using schema::Kind;
  if constexpr (visits<D, F>()) {
    return true;
  } else if constexpr (D::kind == Kind::Sequence) {
    return []<class... M>(schema::List<M...>) {
      return (enters_v<typename M::type, F> || ... || false);
    }(typename D::members{});
  } else if constexpr (D::kind == Kind::SequenceOf) {
    return enters_v<typename D::element, F>;
  } else if constexpr (D::kind == Kind::Choice || D::kind == Kind::OpenType) {
    return []<class... A>(schema::List<A...>) {
      return (enters_v<typename A::type, F> || ... || false);
    }(typename D::alternatives{});
  } else {
    return false;
  }
}

template <class D, class F>
void walk(const typename D::value_type& v, uper::Path& path, F& f) {
  using schema::Kind;
  if constexpr (enters_v<D, F>) {
    if constexpr (visits<D, F>()) f.template node<D>(v, path);
    if constexpr (D::kind == Kind::Sequence) {
      [&]<class... M>(schema::List<M...>) {
        (
            [&] {
              using T = typename M::type;
              if constexpr (enters_v<T, F>) {
                const auto& field = M::get(v);
                if constexpr (M::presence == schema::Presence::Required && !M::extension) {
                  uper::PathGuard g(path, path.name<M>());
                  walk<T>(field, path, f);
                } else if (field) {
                  uper::PathGuard g(path, path.name<M>());
                  walk<T>(*field, path, f);
                }
              }
            }(),
            ...);
      }(typename D::members{});
    } else if constexpr (D::kind == Kind::SequenceOf) {
      if constexpr (enters_v<typename D::element, F>) {
        for (std::size_t i = 0; i < v.size(); ++i) {
          uper::PathGuard g(path, i);
          walk<typename D::element>(v[i], path, f);
        }
      }
    } else if constexpr (D::kind == Kind::Choice) {
      uper::with_index<D::alternatives::size>(v.index(), [&](auto I) {
        using A = typename uper::At<I(), typename D::alternatives>::type;
        if constexpr (enters_v<typename A::type, F>) {
          uper::PathGuard g(path, path.name<A>());
          walk<typename A::type>(std::get<I()>(v), path, f);
        }
      });
    } else if constexpr (D::kind == Kind::OpenType) {
      uper::with_index<D::alternatives::size>(v.index(), [&](auto I) {
        using A = typename uper::At<I(), typename D::alternatives>::type;
        if constexpr (enters_v<typename A::type, F>) walk<typename A::type>(std::get<I()>(v), path, f);
      });
    }
  }
}

}  // namespace cpm::walk
