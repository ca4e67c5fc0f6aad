// A readable tree of a message for people (cpm-dump --format text): one member
// per line, indented, each INTEGER with its physical meaning beside the raw DE
// ("semiMajorAxisLength: 500 (5.00 m)", "altitudeValue: 800001 (unavailable)").
// Not meant to be parsed back: use JER or XER for that.
#pragma once
#include <string>

#include "cpm/codec.hpp"

namespace cpm {

void append_text(std::string& out, const Message& message, int indent = 0);
std::string to_text(const Message& message);

}  // namespace cpm
