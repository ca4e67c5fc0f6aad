// Instantiates the generic UPER codec for CPM v1 (TR 103 562).
#include "cpm/v1/schema.hpp"
#include "internal.hpp"

namespace cpm::detail {
void decode_v1(uper::DecodeState& s, v1::CPM& out) { uper::decode<v1::schema::CPM>(s, out); }
void encode_v1(uper::EncodeState& s, const v1::CPM& in) { uper::encode<v1::schema::CPM>(s, in); }
}  // namespace cpm::detail
