// Entry points shared by the codec's translation units (not installed).
#pragma once
#include "cpm/codec.hpp"
#include "difference.hpp"
#include "uper.hpp"

namespace cpm::detail {

void decode_v1(uper::DecodeState& s, v1::CPM& out);
void encode_v1(uper::EncodeState& s, const v1::CPM& in);
void decode_v2(uper::DecodeState& s, v2::CollectivePerceptionMessage& out);
void encode_v2(uper::EncodeState& s, const v2::CollectivePerceptionMessage& in);

/// PER encoding without validate(); `unchecked`: EncodeState::unchecked (the
/// test corpora of faulty senders, cpm/testkit/unchecked.hpp).
EncodeResult encode_unvalidated(const Message& message, const EncodeOptions& options, bool unchecked);

void validate_v1(const v1::CPM& m, Diagnostics& out);
/// `breaks_cdd4_rules` (optional, with cdd4 false): set when a rule only CDD 4.x has
/// is broken, i.e. the message is valid in 3.1 only.
void validate_v2(const v2::CollectivePerceptionMessage& m, Diagnostics& out, bool cdd4,
                 bool* breaks_cdd4_rules = nullptr);

/// The first field where two readings of one v2 message differ: path in CDD
/// 3.1's names, `a` as CDD 3.1 shows it, `b` as CDD 4.x does.
struct Difference;
std::optional<Difference> first_difference_v2(const v2::CollectivePerceptionMessage& cdd3,
                                              const v2::CollectivePerceptionMessage& cdd4);

/// For the tests of skim<D> (codec/test/skim_test.cpp), the contents of each known
/// cpmContainers open type of `m` encoded in a dialect, with its containerId, and
/// the reading of such contents by decode<T> (`skim` false) or skim<T>: the bit where
/// it ends, none if it fails (trailing octets included).
std::vector<std::pair<std::int64_t, Bytes>> encode_v2_containers(const v2::CollectivePerceptionMessage& m, bool cdd4);
std::optional<std::size_t> read_v2_container(std::int64_t id, const Bytes& bytes, bool cdd4, bool skim);

// Splits semantic findings into the result; errors and (strict) warnings fail it.
template <class R>
inline bool apply_findings(R& r, Diagnostics findings, bool strict) {
  for (auto& d : findings) {
    if (d.severity == Severity::Error || strict) {
      if (!r.error) {
        d.severity = Severity::Error;
        r.error = d;
      }
    } else {
      r.warnings.push_back(std::move(d));
    }
  }
  return !r.error;
}

}  // namespace cpm::detail
