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
std::optional<Difference> first_difference_v2(const v2::CollectivePerceptionMessage& cdd3,
                                              const v2::CollectivePerceptionMessage& cdd4) {
  uper::Path path;
  return first_difference<v2::schema::CollectivePerceptionMessage>(cdd3, cdd4, path);
}
}  // namespace cpm::detail
