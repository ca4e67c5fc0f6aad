// Value types shared by the generated models of both CPM versions.
#pragma once
#include <compare>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace cpm {

using Bytes = std::vector<std::uint8_t>;

/// ASN.1 NULL.
struct Null {
  bool operator==(const Null&) const = default;
};

/// ASN.1 BIT STRING: `size` bits, first bit in the MSB of bytes[0].
struct BitString {
  Bytes bytes;
  std::size_t size = 0;
  bool bit(std::size_t i) const { return (bytes[i / 8] >> (7 - i % 8)) & 1; }
  void set(std::size_t i, bool v) {
    if (bytes.size() <= i / 8) bytes.resize(i / 8 + 1);
    if (size <= i) size = i + 1;
    auto mask = static_cast<std::uint8_t>(0x80u >> (i % 8));
    bytes[i / 8] = v ? (bytes[i / 8] | mask) : (bytes[i / 8] & ~mask);
  }
  bool operator==(const BitString&) const = default;
};

/// Extension additions of a SEQUENCE that this schema does not know (they come
/// from a newer version of the standard). Kept so re-encoding loses nothing.
struct UnknownExtensions {
  /// Number of additions the sender's schema has beyond ours (bitmap length).
  std::size_t count = 0;
  /// Present ones: index among the unknown additions, and the open-type bytes.
  std::vector<std::pair<std::size_t, Bytes>> present;
  bool empty() const { return count == 0; }
  bool operator==(const UnknownExtensions&) const = default;
};

/// A CHOICE alternative added by a newer version: its extension index and bytes.
struct UnknownAlternative {
  std::size_t index = 0;
  Bytes bytes;
  bool operator==(const UnknownAlternative&) const = default;
};

/// An open type value whose key (e.g. a v2 containerId) this schema does not
/// know: the complete encoding of the inner value, re-encoded unchanged.
struct OpaqueValue {
  Bytes bytes;
  bool operator==(const OpaqueValue&) const = default;
};

/// An ENUMERATED extension value this schema does not know is kept as this
/// value (k = its extension index), so it re-encodes unchanged.
constexpr std::int64_t unknown_enumerator(std::size_t k) { return INT64_MIN / 2 + static_cast<std::int64_t>(k); }

/// An ENUMERATED index beyond the root of its type, which no valid encoding
/// has: only decode_lenient() reads one, as this value (k = the index), so the
/// writers can show it. encode() refuses it.
constexpr std::int64_t outside_root_enumerator(std::size_t k) { return INT64_MIN / 4 + static_cast<std::int64_t>(k); }
constexpr bool is_outside_root_enumerator(std::int64_t v) {
  return v >= INT64_MIN / 4 && v < INT64_MIN / 4 + (std::int64_t{1} << 20);
}

}  // namespace cpm
