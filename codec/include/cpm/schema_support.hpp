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

}  // namespace cpm::schema
