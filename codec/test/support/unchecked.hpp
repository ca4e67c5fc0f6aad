// The encoding of a faulty sender: values, sizes and ENUMERATED indexes outside
// their constraints written where the bits of their root form can hold them
// (GenConfig::violations makes such messages). No validation. For testing
// lenient reading; cpm::encode() refuses these messages.
#pragma once
#include "internal.hpp"

namespace cpm::testkit {

inline EncodeResult encode_unchecked(const Message& message, const EncodeOptions& options = {}) {
  EncodeResult r;
  uper::Path path;
  uper::EncodeState s;
  s.path = &path;
  s.unchecked = true;
  s.cpm_containers_ext_bit = options.cpm_containers_length == CpmContainersLength::WithExtensionBit;
  s.cdd4 = options.cdd == Cdd::V2_4_1 && version_of(message) == 2;
  path.cdd4 = s.cdd4;
  try {
    if (auto* m1 = std::get_if<v1::CPM>(&message))
      detail::encode_v1(s, *m1);
    else
      detail::encode_v2(s, std::get<v2::CollectivePerceptionMessage>(message));
  } catch (uper::CodecFailure& f) {
    r.error = std::move(f.diag);
    return r;
  }
  r.bytes = s.complete();
  return r;
}

}  // namespace cpm::testkit
