// Vocabulary of the compile-time schema that cpm-modelgen emits
// (cpm/v1/schema.hpp, cpm/v2/schema.hpp). Generic code (UPER, XER, test
// generators) is written once against it instead of once per type.
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>

namespace cpm::schema {

enum class Kind { Integer, Enumerated, Boolean, Null, BitString, OctetString, Ia5String, Utf8String, NumericString,
                  Sequence, SequenceOf, Choice, OpenType };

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
concept HasCdd4 = requires { typename D::cdd4; };

/// A member's or alternative's identifier in one dialect (4.x renamed a few).
template <class M>
constexpr const char* name_in(bool cdd4) {
  if constexpr (requires { M::cdd4_name; })
    return cdd4 ? M::cdd4_name : M::name;
  else
    return M::name;
}

/// The name of an ENUMERATED value, or of a named number CDD 4.x gives it; nullptr if none.
template <class D>
constexpr const char* enumerator_name(long long value) {
  for (auto& e : D::root)
    if (e.value == value) return e.name;
  for (auto& e : D::additions)
    if (e.value == value) return e.name;
  if constexpr (HasCdd4<D>) {
    if constexpr (requires { D::cdd4::named; })
      for (auto& e : D::cdd4::named)
        if (e.value == value) return e.name;
  }
  return nullptr;
}

}  // namespace cpm::schema
