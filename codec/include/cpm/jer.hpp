// ITU-T X.697 JSON Encoding Rules (JER) of a CPM, both versions, in both
// directions. One generic implementation over the compile-time schema.
//
// Mapping (X.697): SEQUENCE -> object (absent OPTIONAL members and absent
// DEFAULT members omitted), SEQUENCE OF -> array, CHOICE -> object with one
// member named by the alternative, INTEGER -> number, ENUMERATED -> string,
// BOOLEAN -> true/false, NULL -> null, OCTET STRING -> hex string, BIT STRING
// -> hex string when its size is fixed, else {"value": hex, "length": bits}.
// Open types (v2 WrappedCpmContainer.containerData) are the JER of their inner
// value, selected by the sibling containerId.
//
// What X.697 cannot say about values this schema does not know (they come from
// a newer version of the standard) is kept under member names that no ASN.1
// identifier can have (they start with '_'), so nothing is lost in a round trip:
//   "_unknownExtensions": {"count": n, "present": [{"index": i, "uper": hex}]}
//   {"_unknownAlternative": {"index": i, "uper": hex}}  (a CHOICE)
//   {"_opaque": hex}            (an open type whose containerId is unknown)
//   "_unknownEnumerator<k>"     (an ENUMERATED extension value)
#pragma once
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <string_view>

#include "cpm/codec.hpp"

namespace cpm {

/// The JER of `message` on one line (no white space), appended to `out`, with
/// the member names and value forms of the CDD dialect `names` (v2; 4.x writes
/// e.g. `horizontalOpeningAngleStart` and a numeric pedestrian sub-profile).
void append_jer(std::string& out, const Message& message, Cdd names = Cdd::V2_1_1);
std::string to_jer(const Message& message, Cdd names = Cdd::V2_1_1);
/// The JER of a lenient reading (decode_lenient), in the names of the dialect it
/// was read in: the members read (none after the point where reading stopped),
/// an ENUMERATED index beyond its root as "_outsideRoot<k>", and in the message's
/// object two members that no ASN.1 identifier can be:
///   "_stopped":    {"path", "bit", "message"}            (where reading stopped)
///   "_violations": [{"path", "bit", "rule", "message"}]  (every violation)
/// ("bit" is null where no bit offset applies). Still one line of valid JSON.
void append_jer(std::string& out, const LenientResult& reading);

/// Decodes JER text. The version comes from header.protocolVersion. Errors
/// carry the path of the offending member ("payload.cpmContainers[1].
/// containerData.perceivedObjects[0].objectId"); malformed JSON gives the byte
/// offset. The semantic rules are applied as in decode() (warnings, or errors
/// with `strict`). Only `strict` and `max_elements` of the options are used.
/// The names and value forms of either CDD dialect are accepted (not mixed in
/// one message); `DecodeResult::cdd` says which the input used (Either: none
/// that only one dialect has).
DecodeResult from_jer(std::string_view text, const DecodeOptions& options = {});
/// The same for a value already parsed (e.g. the "cpm" member of a JSON line).
DecodeResult from_jer_json(const nlohmann::json& value, const DecodeOptions& options = {});

}  // namespace cpm
