// The value DEs of both CPM versions: scale, SI unit, regular range, special
// codes and how a value is rounded to a code. The one table the SI view
// (view.cpp), the physical model (codec/physical) and the text annotations
// (units.cpp) read; the confidence DEs are in cpm/confidence.hpp.
//
// v1: TR 103 562 V2.1.1 with ITS-Container V1.3.1 and CAM V1.4.1. The modules
// only name numbers, so a value is rounded to the nearest code and a value
// beyond the range has no code (an error for the physical model).
// v2: ETSI-ITS-CDD V2.1.1 as TS 103 324 V2.1.1 uses it. Most value DEs are
// bins ("n if the value is equal to or less than n x unit and greater than
// (n-1) x unit": rounded up) with out-of-range codes beyond the regular ones.
#pragma once
#include <cstdint>
#include <optional>

namespace cpm::de {

enum class Round { nearest, ceil };

struct Value {
  const char* de;  ///< ASN.1 type name
  const char* si;  ///< SI unit of `unit` ("deg" for angles)
  double unit;     ///< SI size of one code step
  Round round;
  std::int64_t min, max;  ///< regular codes
  /// Codes for values below / above the regular ones (v2 "out of range"); none: no code.
  std::optional<std::int64_t> below{}, above{};
  std::optional<std::int64_t> unavailable{};
  constexpr double si_of(std::int64_t code) const { return static_cast<double>(code) * unit; }
  constexpr bool regular(std::int64_t code) const { return code >= min && code <= max; }
  constexpr bool out_of_range(std::int64_t code) const { return code == below || code == above; }
};

namespace v1 {
inline constexpr Value kLatitude{"Latitude", "deg", 1e-7, Round::nearest, -900000000, 900000000, {}, {}, 900000001};
inline constexpr Value kLongitude{"Longitude", "deg", 1e-7, Round::nearest, -1800000000,
                                  1800000000,  {},    {},   1800000001};
inline constexpr Value kAltitude{"AltitudeValue", "m", 0.01, Round::nearest, -100000, 800000, {}, {}, 800001};
/// HeadingValue, WGS84AngleValue, CartesianAngleValue: 0.1 deg, 3601 unavailable; 3600 is in the range but
/// unnamed (read as unavailable, never written: angles are wrapped into [0, 360)).
inline constexpr Value kAngle{"HeadingValue / CartesianAngleValue", "deg", 0.1, Round::nearest, 0, 3599, {}, {}, 3601};
inline constexpr Value kDistance{"DistanceValue", "m", 0.01, Round::nearest, -132768, 132767};
inline constexpr Value kSpeedExtended{"SpeedValueExtended", "m/s", 0.01, Round::nearest, -16383, 16382, {}, {}, 16383};
inline constexpr Value kSpeed{"SpeedValue", "m/s", 0.01, Round::nearest, 0, 16382, {}, {}, 16383};
inline constexpr Value kAccel{
    "Longitudinal/Lateral/VerticalAccelerationValue", "m/s^2", 0.1, Round::nearest, -160, 160, {}, {}, 161};
inline constexpr Value kDimension{"ObjectDimensionValue", "m", 0.1, Round::nearest, 0, 1023};
/// Positive: before generationDeltaTime (the opposite sign of v2's measurementDeltaTime).
inline constexpr Value kTimeOfMeasurement{"TimeOfMeasurement", "ms", 1, Round::nearest, -1500, 1500};
inline constexpr Value kObjectAge{"ObjectAge", "ms", 1, Round::nearest, 0, 1500};
inline constexpr Value kGenerationDeltaTime{"GenerationDeltaTime", "ms", 1, Round::nearest, 0, 65535};
inline constexpr Value kRange{"Range", "m", 0.1, Round::nearest, 0, 10000};
inline constexpr Value kXSensorOffset{"XSensorOffset", "m", 0.01, Round::nearest, -5000, 0};
inline constexpr Value kYSensorOffset{"YSensorOffset", "m", 0.01, Round::nearest, -1000, 1000};
inline constexpr Value kZSensorOffset{"ZSensorOffset", "m", 0.01, Round::nearest, 0, 1000};
inline constexpr Value kSensorHeight{"SensorHeight", "m", 0.01, Round::nearest, -5000, 5000};
/// OffsetPoint node-XY / node-Z (DSRC Offset-B10 .. Offset-B16; the writer picks the narrowest).
inline constexpr Value kNodeOffset{"Offset-B16", "m", 0.01, Round::nearest, -32768, 32767};
/// Sensor and free space areas.
inline constexpr Value kRadius{"Radius", "m", 0.1, Round::nearest, 0, 10000};
inline constexpr Value kSemiRangeLength{"SemiRangeLength", "m", 0.1, Round::nearest, 0, 10000};
/// TrailerData.
inline constexpr Value kHitchPointOffset{"HitchPointOffset", "m", 0.1, Round::nearest, 0, 100};
inline constexpr Value kFrontOverhang{"FrontOverhang", "m", 0.1, Round::nearest, 0, 50};
inline constexpr Value kRearOverhang{"RearOverhang", "m", 0.1, Round::nearest, 0, 150};
/// MatchedPosition: no special codes in v1.
inline constexpr Value kLanePosition{"LongitudinalLanePositionValue", "m", 0.1, Round::nearest, 0, 32767};
}  // namespace v1

namespace v2 {
inline constexpr Value kLatitude{"Latitude", "deg", 1e-7, Round::nearest, -900000000, 900000000, {}, {}, 900000001};
/// -1800000000 is valueNotUsed (the same meridian as 1800000000).
inline constexpr Value kLongitude{"Longitude", "deg", 1e-7, Round::nearest, -1800000000,
                                  1800000000,  {},    {},   1800000001};
inline constexpr Value kAltitude{"AltitudeValue", "m", 0.01, Round::ceil, -99999, 799999, -100000, 800000, 800001};
/// Wgs84AngleValue, CartesianAngleValue: 0.1 deg, 3600 doNotUse / valueNotUsed, 3601 unavailable.
inline constexpr Value kAngle{"Wgs84AngleValue / CartesianAngleValue", "deg", 0.1, Round::ceil, 0, 3599, {}, {}, 3601};
inline constexpr Value kCoordinateLarge{
    "CartesianCoordinateLarge", "m", 0.01, Round::ceil, -131071, 131070, -131072, 131071};
inline constexpr Value kCoordinate{"CartesianCoordinate", "m", 0.01, Round::ceil, -32767, 32766, -32768, 32767};
inline constexpr Value kCoordinateSmall{"CartesianCoordinateSmall", "m", 0.01, Round::ceil, -3093, 1000, -3094, 1001};
inline constexpr Value kVelocity{
    "VelocityComponentValue", "m/s", 0.01, Round::ceil, -16382, 16381, -16383, 16382, 16383};
/// Polar velocity magnitude.
inline constexpr Value kSpeed{"SpeedValue", "m/s", 0.01, Round::ceil, 0, 16381, {}, 16382, 16383};
inline constexpr Value kAccel{"AccelerationValue", "m/s^2", 0.1, Round::ceil, -159, 159, -160, 160, 161};
/// Polar acceleration magnitude.
inline constexpr Value kAccelMagnitude{"AccelerationMagnitudeValue", "m/s^2", 0.1, Round::ceil, 0, 159, {}, 160, 161};
inline constexpr Value kDimension{"ObjectDimensionValue", "m", 0.1, Round::ceil, 1, 254, {}, 255, 256};
inline constexpr Value kAngularVelocity{
    "CartesianAngularVelocityComponentValue", "deg/s", 1, Round::ceil, -254, 254, -255, 255, 256};
inline constexpr Value kDeltaTime{"DeltaTimeMilliSecondSigned", "ms", 1, Round::ceil, -2047, 2046, -2048, 2047};
/// PerceivedObject.objectAge is DeltaTimeMilliSecondSigned (0..2047): a negative age is an error.
inline constexpr Value kObjectAge{
    "objectAge (DeltaTimeMilliSecondSigned (0..2047))", "ms", 1, Round::ceil, 0, 2046, {}, 2047};
inline constexpr Value kTimestampIts{"TimestampIts", "ms", 1, Round::nearest, 0, 4398046511103};
inline constexpr Value kStandardLength12b{"StandardLength12b", "m", 0.1, Round::nearest, 0, 4095};
inline constexpr Value kStandardLength1B{"StandardLength1B", "m", 0.1, Round::nearest, 0, 255};
/// MapPosition: 32766 outOfRange (> 3276.5 m), 32767 unavailable.
inline constexpr Value kLanePosition{
    "LongitudinalLanePositionValue", "m", 0.1, Round::ceil, 0, 32765, {}, 32766, 32767};
}  // namespace v2

// The position and angle DEs of both versions in degrees, nullopt for every code that is no
// value (the SI view and the conformance judge read them alike). Latitude / Longitude: the same
// DEs in both; -1800000000 is v2's valueNotUsed.
constexpr std::optional<double> latitude_deg(std::int64_t code) {
  if (!v2::kLatitude.regular(code)) return std::nullopt;
  return v2::kLatitude.si_of(code);
}
constexpr std::optional<double> longitude_deg(std::int64_t code) {
  if (!v2::kLongitude.regular(code) || code == v2::kLongitude.min) return std::nullopt;
  return v2::kLongitude.si_of(code);
}
/// HeadingValue, Wgs84AngleValue, CartesianAngleValue (0.1 deg in both): 3601 unavailable; 3600
/// is "doNotUse"/"valueNotUsed" in v2 and unnamed in v1: not an angle either.
constexpr std::optional<double> angle_deg(std::int64_t code) {
  if (!v2::kAngle.regular(code)) return std::nullopt;
  return v2::kAngle.si_of(code);
}

/// A percentage DE (ConfidenceLevel, FreeSpaceConfidence, ObjectConfidence, ClassConfidence) as
/// 0..1: 1..100; 0 "unknown" and 101 "unavailable" give nullopt.
constexpr std::optional<double> percent(std::int64_t code) {
  if (code < 1 || code > 100) return std::nullopt;
  return static_cast<double>(code) / 100.0;
}

}  // namespace cpm::de
