// Vocabulary of the compile-time schema that cpm-modelgen emits
// (cpm/v1/schema.hpp, cpm/v2/schema.hpp). Generic code (UPER, XER, test
// generators) is written once against it instead of once per type.
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace cpm::schema {

enum class Kind {
  Integer,
  Enumerated,
  Boolean,
  Null,
  BitString,
  OctetString,
  Ia5String,
  Utf8String,
  NumericString,
  Sequence,
  SequenceOf,
  Choice,
  OpenType
};

/// A PER-visible value or size constraint.
struct Range {
  bool constrained;  // lower and upper bound
  bool semi;         // lower bound only
  bool extensible;   // "..." in the constraint
  long long lower;
  long long upper;
  constexpr bool contains(long long v) const {
    if (constrained) return v >= lower && v <= upper;
    if (semi) return v >= lower;
    return true;
  }
};

enum class Presence { Required, Optional, Default };

struct Enumerator {
  long long value;
  const char* name;
};

template <class... T>
struct List {
  static constexpr std::size_t size = sizeof...(T);
};

/// A type whose bits differ in the CDD 4.x dialect of CPM v2 has a nested
/// `cdd4` (its kind there, and its range or size); cpm-modelgen derives them
/// from the 4.x modules (CDD-EDITIONS.md).
template <class D>
concept HasCdd4 = requires {
  typename D::cdd4;
};

/// A member's or alternative's identifier in one dialect (4.x renamed a few).
template <class M>
constexpr const char* name_in(bool cdd4) {
  if constexpr (requires { M::cdd4_name; })
    return cdd4 ? M::cdd4_name : M::name;
  else
    return M::name;
}

// The one lookup of ENUMERATED identifiers (JER, XER, text, view and the encoder's
// messages all name values through these).

/// The identifier of an ENUMERATED value of this schema (root or extension
/// additions); nullptr if none.
template <class D>
constexpr const char* enumerator_name(long long value) {
  for (auto& e : D::root)
    if (e.value == value) return e.name;
  for (auto& e : D::additions)
    if (e.value == value) return e.name;
  return nullptr;
}

/// The name CDD 4.x gives the number `value` of a type that is an INTEGER there; nullptr if none.
template <class D>
constexpr const char* cdd4_name(long long value) {
  if constexpr (HasCdd4<D>) {
    if constexpr (requires { D::cdd4::named; })
      for (auto& e : D::cdd4::named)
        if (e.value == value) return e.name;
  }
  return nullptr;
}

/// The name of a value in either dialect: the enumerator, else the number CDD 4.x names.
template <class D>
constexpr const char* enumerator_or_cdd4_name(long long value) {
  const char* n = enumerator_name<D>(value);
  return n ? n : cdd4_name<D>(value);
}

/// The value of an enumerator identifier (root or additions).
template <class D>
constexpr std::optional<long long> enumerator_value(std::string_view name) {
  for (auto& e : D::root)
    if (name == e.name) return e.value;
  for (auto& e : D::additions)
    if (name == e.name) return e.value;
  return std::nullopt;
}

/// "a, b, c": the identifiers of the root, then of the additions.
template <class D>
std::string enumerator_names() {
  std::string out;
  for (auto& e : D::root) out += std::string(out.empty() ? "" : ", ") + e.name;
  for (auto& e : D::additions) out += std::string(", ") + e.name;
  return out;
}

}  // namespace cpm::schema
