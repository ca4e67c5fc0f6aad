// The encoding of a faulty sender: values, sizes and ENUMERATED indexes outside
// their constraints written where the bits of their root form can hold them
// (GenConfig::violations makes such messages). No validation. For testing
// lenient reading; cpm::encode() refuses these messages.
#pragma once
#include "internal.hpp"

namespace cpm::testkit {

inline EncodeResult encode_unchecked(const Message& message, const EncodeOptions& options = {}) {
  return detail::encode_unvalidated(message, options, true);
}

}  // namespace cpm::testkit
