// Instantiates the generic UPER codec for CPM v2 (TS 103 324).
#include "cpm/v2/schema.hpp"
#include "internal.hpp"

namespace cpm::detail {
void decode_v2(uper::DecodeState& s, v2::CollectivePerceptionMessage& out) {
  uper::decode<v2::schema::CollectivePerceptionMessage>(s, out);
}
void encode_v2(uper::EncodeState& s, const v2::CollectivePerceptionMessage& in) {
  uper::encode<v2::schema::CollectivePerceptionMessage>(s, in);
}
}  // namespace cpm::detail
