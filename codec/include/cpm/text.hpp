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

}  // namespace cpm
