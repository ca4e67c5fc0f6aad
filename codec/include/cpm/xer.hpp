// X.693 basic XER of a message (the text format cpm-dump prints).
#pragma once
#include <string>

#include "cpm/codec.hpp"

namespace cpm {

/// Open types (the v2 containerData) are printed as the XER of their decoded
/// inner value, never as raw hex; absent DEFAULT members are printed with their
/// default value, as X.693 decoders would infer it. Unknown extensions, which
/// XER cannot express for a schema that does not know them, become XML comments.
/// `names`: the CDD dialect whose member names and value forms v2 is printed in.
std::string to_xer(const Message& message, Cdd names = Cdd::V2_1_1);

}  // namespace cpm
