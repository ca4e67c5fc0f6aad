// Physical meaning of every INTEGER DE type of the two CPM schemas, for
// `cpm-dump --format text`: scale and unit of the raw value and its special
// codes ("unavailable", "outOfRange", ...). Internal to the codec library.
//
// Keys are the ASN.1 type names as cpm-modelgen writes them into the `name`
// field of cpm/{v1,v2}/schema.hpp. Inline INTEGERs of a referenced type that
// the generator leaves unnamed (v1: the DSRC Offset-B10..Offset-B16 under
// NodeOffsetPointXY/NodeOffsetPointZ) carry the type name in `xml_tag`
// instead; look those up by xml_tag. Truly anonymous INTEGERs (xml_tag
// "INTEGER": v1 ItsPduHeader protocolVersion/messageID, v2 MessageRateHz
// mantissa/exponent) have no entry.
//
// Sources: the ETSI modules (CPM_ETSI_ASN1_DIR; v1: TR103562v211-CPM.asn,
// ITS-Container.asn, CAM-PDU-Descriptions.asn, ISO_TS_19091_CPM.asn; v2:
// ETSI-ITS-CDD.asn and the CPM-*.asn). The v1 modules carry no descriptive
// comments, only named numbers (e.g. `oneCentimeter(1), outOfRange(4094),
// unavailable(4095)`); the v1 entries follow those names. Each entry in
// units.cpp cites what it relies on.
#pragma once
#include <span>
#include <string>
#include <string_view>

namespace cpm::units {

/// How the bound of a saturating code is printed after its meaning.
/// c = the code, s = Unit::scale.
enum class Bound {
  none,  // just the meaning: "unavailable"
  le,    // "≤ c·s"        e.g. -160 AccelerationValue: "≤ -16.0 m/s²"; lowest code of a confidence: "≤ 0.01 m"
  gt_prev,  // "> (c−1)·s"    e.g. 4094 SemiAxisLength: "> 40.93 m"
  ge_prev,  // "≥ (c−1)·s"    e.g. 16382 VelocityComponentValue: "≥ 163.81 m/s"
};

/// A raw value with a meaning of its own. An empty meaning prints the bound
/// alone ("≤ 0.01 m"); otherwise "meaning (bound)" or just "meaning".
struct Special {
  long long code;
  const char* meaning;
  Bound bound = Bound::none;
};

/// How a non-special raw value is turned into text.
enum class Format {
  linear,        // raw·scale with the digits of the scale, then the unit: "5.00 m"
  its_time,      // TimestampIts: ms since 2004-01-01T00:00:00.000 UTC counted in TAI -> ISO 8601 UTC
  delta_time16,  // GenerationDeltaTime: TimestampIts mod 65536, in ms
};

struct Unit {
  double scale;      // physical value of one LSB, in `unit`
  const char* unit;  // "m", "m/s", "m/s²", "deg", "deg/s", "s", "ms", "%", or "" (dimensionless)
  std::span<const Special> specials;
  bool confidence95;  // the DE is a 95 % confidence half-width (accuracy) of another DE
  Format format = Format::linear;
};

struct Entry {
  const char* name;
  Unit unit;
};

/// The Unit of INTEGER type `type_name` in CPM `version` (1 or 2), or nullptr
/// for identifiers, counts and codes without physical meaning (listed in
/// not_physical()) and for unknown names.
const Unit* find(int version, std::string_view type_name);

/// Every described type of a version, and every INTEGER type of that version
/// deliberately left without a Unit (identifiers, counts, code lists).
std::span<const Entry> entries(int version);
std::span<const char* const> not_physical(int version);

/// Text for raw value `raw`:
///  - a special code: "unavailable", "outOfRange (> 40.93 m)", "≤ 0.01 m", "standstill";
///  - Format::linear: "5.00 m", "52.5200000 deg", "95 %" (decimals from the scale:
///    0.01 -> 2, 1e-7 -> 7, 0.05 -> 2);
///  - Format::its_time: UTC in ISO 8601 with ms, e.g. 94694401000 ->
///    "2007-01-01T00:00:00.000Z". The leap seconds inserted since the ITS epoch
///    (end of 2005-12, 2008-12, 2012-06, 2015-06, 2016-12) are subtracted, as in
///    the CDD's own example; a leap second itself prints as hh:59:60.xxx. Leap
///    seconds announced after 2016 would be missing from the table (none so far);
///  - Format::delta_time16: "12345 ms (TimestampIts mod 65536)".
std::string describe(const Unit& u, long long raw);

}  // namespace cpm::units
