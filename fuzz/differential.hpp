// Schema walks of fuzz_differential over a decoded message:
// - has_unknowns(): values that only a newer schema defines (unknown extension
//   additions of a SEQUENCE, an unknown CHOICE alternative, an unknown ENUMERATED
//   extension value). asn1c 0.9.28 drops or refuses them, so such messages are
//   compared for acceptance only (difference B). An open type of an unknown key
//   (cpm::OpaqueValue) is not among them: asn1c sees those as OCTET STRINGs and
//   keeps the octets as we do.
// - drop_explicit_defaults(): a DEFAULT member present with its default value
//   (an input that sends it; we warn NonCanonical and keep it, asn1c drops it)
//   made absent, for the comparison only (difference C); but not a BOOLEAN
//   DEFAULT, whose default asn1c 0.9.28 does not know, so it keeps it too.
#pragma once
#include <cstddef>
#include <cstdint>
#include <tuple>
#include <utility>
#include <variant>

#include "cpm/codec.hpp"
#include "cpm/v1/schema.hpp"
#include "cpm/v2/schema.hpp"

namespace cpm::fuzz {

namespace detail {

template <std::size_t I, class L>
struct Nth;
template <std::size_t I, class... A>
struct Nth<I, schema::List<A...>> {
  using type = std::tuple_element_t<I, std::tuple<A...>>;
};

// Calls f(std::integral_constant<size_t, I>) for I = index when index < N.
template <std::size_t N, class F>
bool with_alternative(std::size_t index, F&& f) {
  return [&]<std::size_t... I>(std::index_sequence<I...>) {
    bool r = false;
    ((index == I ? (r = f(std::integral_constant<std::size_t, I>{}), true) : false) || ...);
    return r;
  }
  (std::make_index_sequence<N>{});
}

template <class D>
bool unknowns(const typename D::value_type& v) {
  using schema::Kind;
  if constexpr (D::kind == Kind::Enumerated) {
    const auto x = static_cast<std::int64_t>(v);
    return x >= unknown_enumerator(0) && x < unknown_enumerator(std::size_t{1} << 20);
  } else if constexpr (D::kind == Kind::Sequence) {
    bool any = false;
    if constexpr (D::extensible) any = !v.unknown_extensions.empty();
    [&]<class... M>(schema::List<M...>) {
      (
          [&] {
            if (any) return;
            using T = typename M::type;
            const auto& field = M::get(v);
            if constexpr (T::kind == Kind::OpenType) {
              any = unknowns<T>(field);
            } else if constexpr (M::presence == schema::Presence::Required && !M::extension) {
              any = unknowns<T>(field);
            } else {
              if (field) any = unknowns<T>(*field);
            }
          }(),
          ...);
    }(typename D::members{});
    return any;
  } else if constexpr (D::kind == Kind::SequenceOf) {
    for (const auto& e : v)
      if (unknowns<typename D::element>(e)) return true;
    return false;
  } else if constexpr (D::kind == Kind::Choice) {
    constexpr std::size_t n = D::alternatives::size;
    if (v.index() >= n) return true;  // cpm::UnknownAlternative
    return with_alternative<n>(v.index(), [&](auto I) {
      using A = typename Nth<I(), typename D::alternatives>::type;
      return unknowns<typename A::type>(std::get<I()>(v));
    });
  } else if constexpr (D::kind == Kind::OpenType) {
    constexpr std::size_t n = D::alternatives::size;
    if (v.index() >= n) return false;  // cpm::OpaqueValue: octets on both sides
    return with_alternative<n>(v.index(), [&](auto I) {
      using A = typename Nth<I(), typename D::alternatives>::type;
      return unknowns<typename A::type>(std::get<I()>(v));
    });
  } else {
    (void)v;
    return false;
  }
}

template <class D>
void drop_defaults(typename D::value_type& v) {
  using schema::Kind;
  if constexpr (D::kind == Kind::Sequence) {
    [&]<class... M>(schema::List<M...>) {
      (
          [&] {
            using T = typename M::type;
            auto& field = M::get(v);
            if constexpr (T::kind == Kind::OpenType) {
              drop_defaults<T>(field);
            } else if constexpr (M::presence == schema::Presence::Required && !M::extension) {
              drop_defaults<T>(field);
            } else {
              // asn1c 0.9.28 has no default value for a BOOLEAN DEFAULT (v1
              // FreeSpaceAddendum.shadowingApplies DEFAULT TRUE; property_test.cpp's
              // V1XerMatchesAsn1c): it keeps an explicit TRUE, as we do.
              if constexpr (M::presence == schema::Presence::Default && T::kind != Kind::Boolean) {
                if (field && *field == M::default_value()) field.reset();
              }
              if (field) drop_defaults<T>(*field);
            }
          }(),
          ...);
    }(typename D::members{});
  } else if constexpr (D::kind == Kind::SequenceOf) {
    for (auto& e : v) drop_defaults<typename D::element>(e);
  } else if constexpr (D::kind == Kind::Choice || D::kind == Kind::OpenType) {
    constexpr std::size_t n = D::alternatives::size;
    if (v.index() >= n) return;
    with_alternative<n>(v.index(), [&](auto I) {
      using A = typename Nth<I(), typename D::alternatives>::type;
      drop_defaults<typename A::type>(std::get<I()>(v));
      return false;
    });
  } else {
    (void)v;
  }
}

}  // namespace detail

inline void drop_explicit_defaults(Message& m) {
  if (auto* m1 = std::get_if<v1::CPM>(&m)) return detail::drop_defaults<v1::schema::CPM>(*m1);
  detail::drop_defaults<v2::schema::CollectivePerceptionMessage>(std::get<v2::CollectivePerceptionMessage>(m));
}

inline bool has_unknowns(const Message& m) {
  if (auto* m1 = std::get_if<v1::CPM>(&m)) return detail::unknowns<v1::schema::CPM>(*m1);
  return detail::unknowns<v2::schema::CollectivePerceptionMessage>(std::get<v2::CollectivePerceptionMessage>(m));
}

}  // namespace cpm::fuzz
