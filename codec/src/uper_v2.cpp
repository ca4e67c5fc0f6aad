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

std::vector<std::pair<std::int64_t, Bytes>> encode_v2_containers(const v2::CollectivePerceptionMessage& m, bool cdd4) {
  std::vector<std::pair<std::int64_t, Bytes>> out;
  uper::Path path;
  uper::EncodeState s;
  s.path = &path;
  s.cdd4 = cdd4;
  for (const auto& c : m.payload.cpmContainers) {
    if (std::holds_alternative<OpaqueValue>(c.containerData)) continue;
    uper::with_index<std::variant_size_v<v2::WrappedCpmContainer_containerData> - 1>(
        c.containerData.index(), [&](auto I) {
          using A = typename uper::At<I(), v2::schema::WrappedCpmContainer_containerData::alternatives>::type;
          out.emplace_back(A::id, uper::encode_contained<typename A::type>(s, std::get<I()>(c.containerData)));
        });
  }
  return out;
}

std::optional<std::size_t> read_v2_container(std::int64_t id, const Bytes& bytes, bool cdd4, bool skim) {
  std::optional<std::size_t> end;
  using Alternatives = v2::schema::WrappedCpmContainer_containerData::alternatives;
  [&]<class... A>(schema::List<A...>) {
    (
        [&] {
          if (A::id != id || bytes.empty()) return;
          uper::Path path;
          uper::DecodeState s;
          s.path = &path;
          s.cdd4 = cdd4;
          s.input(bytes.data(), bytes.size());
          Diagnostics warnings;
          s.warnings = &warnings;
          if (skim) {
            s.probe = true;
            uper::skim<typename A::type>(s);
            if (s.failed) return;
          } else {
            typename A::type::value_type v{};
            try {
              uper::decode<typename A::type>(s, v);
            } catch (const uper::CodecFailure&) {
              return;
            }
          }
          if (s.nbits - s.pos < 8) end = s.pos;
        }(),
        ...);
  }(Alternatives{});
  return end;
}
}  // namespace cpm::detail
