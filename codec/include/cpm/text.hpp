// A readable tree of a message for people (cpm-dump --format text): one member
// per line, indented, each INTEGER with its physical meaning beside the raw DE
// ("semiMajorAxisLength: 500 (5.00 m)", "altitudeValue: 800001 (unavailable)").
// Not meant to be parsed back: use JER or XER for that.
#pragma once
#include <string>

#include "cpm/codec.hpp"

namespace cpm {

/// `names`: the CDD dialect whose member names and value forms v2 is printed in.
void append_text(std::string& out, const Message& message, int indent = 0, Cdd names = Cdd::V2_1_1);
std::string to_text(const Message& message, Cdd names = Cdd::V2_1_1);
/// A lenient reading (decode_lenient) in the names of the dialect it was read
/// in: each violation marked on its member's line ("  <-- VIOLATION: value 120
/// outside (1..101) [(1..101), bit 345]"), and nothing after the member where
/// reading stopped, which is marked "  <-- reading stopped here: ...".
void append_text(std::string& out, const LenientResult& reading, int indent = 0);

}  // namespace cpm
