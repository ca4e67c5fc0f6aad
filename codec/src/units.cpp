// The physical-meaning table of units.hpp. Every entry cites the module text
// it is taken from. v1 modules have no descriptive comments: the citation is
// the ASN.1 named-number list. v2 citations are the ETSI-ITS-CDD.asn comments
// ("The value shall be set to: ..." and "@unit").
//
// Bound rule for saturating codes: the v2 CDD words the regular codes as
// "n: equal to or less than n·s and greater than (n−1)·s", and an upper
// out-of-range code c as "greater than (c−1)·s" (Bound::gt_prev), a lower one
// as "equal to or less than c·s" (Bound::le). The v1 modules only name the
// codes; the same rule is used for them (the largest regular code c−1 stands
// for (c−1)·s).
#include "units.hpp"

#include "cpm/confidence.hpp"
#include "cpm/de.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>

namespace cpm::units {
namespace {

namespace cf = cpm::confidence;

using B = Bound;
constexpr std::span<const Special> kNone{};

// ---------------------------------------------------------------- v1 specials
// Shared lists; each is used only by the DEs that cite it below.
constexpr Special kV1Unavail161[] = {{161, "unavailable"}};  // *AccelerationValue: unavailable(161)
constexpr Special kV1Conf101_102[] = {{101, "outOfRange", B::gt_prev}, {102, "unavailable"}};
constexpr Special kV1Conf126_127[] = {{126, "outOfRange", B::gt_prev}, {127, "unavailable"}};
constexpr Special kV1ConfEqOrWithin126_127[] = {{1, "", B::le}, {126, "outOfRange", B::gt_prev}, {127, "unavailable"}};
constexpr Special kV1Percent[] = {{0, "unknown"}, {101, "unavailable"}};
constexpr Special kV1Angle3601[] = {{3601, "unavailable"}};
constexpr Special kV1Speed[] = {{0, "standstill"}, {16383, "unavailable"}};
constexpr Special kV1SemiAxis[] = {{4094, "outOfRange", B::gt_prev}, {4095, "unavailable"}};
constexpr Special kV1Altitude[] = {{800001, "unavailable"}};
constexpr Special kV1Latitude[] = {{900000001, "unavailable"}};
constexpr Special kV1Longitude[] = {{1800000001, "unavailable"}};
constexpr Special kV1VehicleLength[] = {{1022, "outOfRange", B::gt_prev}, {1023, "unavailable"}};
constexpr Special kV1VehicleWidth[] = {{61, "outOfRange", B::gt_prev}, {62, "unavailable"}};
constexpr Special kV1YawRate[] = {{0, "straight"}, {32767, "unavailable"}};

constexpr Entry kV1[] = {
    // ---- ITS-Container.asn (ETSI TS 102 894-2 V1.3.1) ----
    // AccelerationConfidence ::= INTEGER {pointOneMeterPerSecSquared(1), outOfRange(101), unavailable(102)} (0..102)
    {"AccelerationConfidence", {cf::v1::kAccelerationConfidence.unit, "m/s²", kV1Conf101_102, true}},
    // AltitudeValue ::= INTEGER {referenceEllipsoidSurface(0), oneCentimeter(1), unavailable(800001)} (-100000..800001)
    {"AltitudeValue", {de::v1::kAltitude.unit, "m", kV1Altitude, false}},
    // HeadingConfidence ::= INTEGER {equalOrWithinZeroPointOneDegree (1), equalOrWithinOneDegree (10), outOfRange(126), unavailable(127)} (1..127)
    {"HeadingConfidence", {cf::v1::kHeadingConfidence.unit, "deg", kV1ConfEqOrWithin126_127, true}},
    // HeadingValue ::= INTEGER {wgs84North(0), wgs84East(900), wgs84South(1800), wgs84West(2700), unavailable(3601)} (0..3601)
    {"HeadingValue", {de::v1::kAngle.unit, "deg", kV1Angle3601, false}},
    // LateralAccelerationValue ::= INTEGER {pointOneMeterPerSecSquaredToRight(-1), pointOneMeterPerSecSquaredToLeft(1), unavailable(161)} (-160 .. 161)
    {"LateralAccelerationValue", {de::v1::kAccel.unit, "m/s²", kV1Unavail161, false}},
    // Latitude ::= INTEGER {oneMicrodegreeNorth (10), oneMicrodegreeSouth (-10), unavailable(900000001)} (-900000000..900000001)
    {"Latitude", {de::v1::kLatitude.unit, "deg", kV1Latitude, false}},
    // Longitude ::= INTEGER {oneMicrodegreeEast (10), oneMicrodegreeWest (-10), unavailable(1800000001)} (-1800000000..1800000001)
    {"Longitude", {de::v1::kLongitude.unit, "deg", kV1Longitude, false}},
    // LongitudinalAccelerationValue ::= INTEGER {pointOneMeterPerSecSquaredForward(1), pointOneMeterPerSecSquaredBackward(-1), unavailable(161)} (-160 .. 161)
    {"LongitudinalAccelerationValue", {de::v1::kAccel.unit, "m/s²", kV1Unavail161, false}},
    // SemiAxisLength ::= INTEGER{oneCentimeter(1), outOfRange(4094), unavailable(4095)} (0..4095)
    {"SemiAxisLength", {cf::v1::kSemiAxisLength.unit, "m", kV1SemiAxis, true}},
    // SpeedConfidence ::= INTEGER {equalOrWithinOneCentimeterPerSec(1), equalOrWithinOneMeterPerSec(100), outOfRange(126), unavailable(127)} (1..127)
    {"SpeedConfidence", {cf::v1::kSpeedConfidence.unit, "m/s", kV1ConfEqOrWithin126_127, true}},
    // SpeedValue ::= INTEGER {standstill(0), oneCentimeterPerSec(1), unavailable(16383)} (0..16383)
    // (no outOfRange code in v1, unlike v2's 16382)
    {"SpeedValue", {de::v1::kSpeed.unit, "m/s", kV1Speed, false}},
    // VehicleLengthValue ::= INTEGER {tenCentimeters(1), outOfRange(1022), unavailable(1023)} (1..1023)
    {"VehicleLengthValue", {0.1, "m", kV1VehicleLength, false}},
    // VehicleWidth ::= INTEGER {tenCentimeters(1), outOfRange(61), unavailable(62)} (1..62)
    {"VehicleWidth", {0.1, "m", kV1VehicleWidth, false}},
    // VerticalAccelerationValue ::= INTEGER {pointOneMeterPerSecSquaredUp(1), pointOneMeterPerSecSquaredDown(-1), unavailable(161)} (-160 .. 161)
    {"VerticalAccelerationValue", {de::v1::kAccel.unit, "m/s²", kV1Unavail161, false}},
    // YawRateValue ::= INTEGER {straight(0), degSec-000-01ToRight(-1), degSec-000-01ToLeft(1), unavailable(32767)} (-32766..32767)
    {"YawRateValue", {0.01, "deg/s", kV1YawRate, false}},

    // ---- CAM-PDU-Descriptions.asn ----
    // GenerationDeltaTime ::= INTEGER { oneMilliSec(1) } (0..65535); EN 302 637-2: TimestampIts mod 65 536
    {"GenerationDeltaTime", {de::v1::kGenerationDeltaTime.unit, "ms", kNone, false, Format::delta_time16}},

    // ---- TR103562v211-CPM.asn ----
    // AngleConfidence ::= INTEGER {zeroPointOneDegree (1), oneDegree (10), outOfRange(126), unavailable(127)} (1..127)
    {"AngleConfidence", {cf::v1::kAngleConfidence.unit, "deg", kV1Conf126_127, true}},
    // CartesianAngleValue ::= INTEGER {zeroPointOneDegree(1), oneDegree(10), unavailable(3601)} (0..3601)
    {"CartesianAngleValue", {de::v1::kAngle.unit, "deg", kV1Angle3601, false}},
    // ClassConfidence ::= INTEGER {unknown(0), onePercent(1), oneHundredPercent(100), unavailable(101)} (0..101)
    {"ClassConfidence", {1, "%", kV1Percent, false}},
    // DistanceConfidence ::= INTEGER {zeroPointZeroOneMeter(1), oneMeter(100), outOfRange(101), unavailable(102)} (0..102)
    {"DistanceConfidence", {cf::v1::kDistanceConfidence.unit, "m", kV1Conf101_102, true}},
    // DistanceValue ::= INTEGER {zeroPointZeroOneMeter(1), oneMeter(100)} (-132768..132767)
    {"DistanceValue", {de::v1::kDistance.unit, "m", kNone, false}},
    // FreeSpaceConfidence ::= INTEGER {unknown(0), onePercent(1), oneHundredPercent(100), unavailable(101)} (0..101)
    {"FreeSpaceConfidence", {1, "%", kV1Percent, false}},
    // FrontOverhang ::= INTEGER {zeroPointOneMeter(1), oneMeter(10)} (0..50)
    {"FrontOverhang", {de::v1::kFrontOverhang.unit, "m", kNone, false}},
    // HitchPointOffset ::= INTEGER {zeroPointOneMeter(1), oneMeter(10)} (0..100)
    {"HitchPointOffset", {de::v1::kHitchPointOffset.unit, "m", kNone, false}},
    // LongitudinalLanePositionConfidence ::= INTEGER {zeroPointZeroOneMeter(1), oneMeter(100), outOfRange(101), unavailable(102)} (0..102)
    // (0.01 m in v1; v2's is 0.1 m)
    {"LongitudinalLanePositionConfidence",
     {cf::v1::kLongitudinalLanePositionConfidence.unit, "m", kV1Conf101_102, true}},
    // LongitudinalLanePositionValue ::= INTEGER {zeroPointOneMeter(1)} (0..32767)  (no special codes in v1)
    {"LongitudinalLanePositionValue", {de::v1::kLanePosition.unit, "m", kNone, false}},
    // ObjectAge ::= INTEGER {oneMiliSec(1)} (0..1500)
    {"ObjectAge", {0.001, "s", kNone, false}},
    // ObjectConfidence ::= INTEGER {unknown(0), onePercent(1), oneHundredPercent(100), unavailable(101)} (0..101)
    {"ObjectConfidence", {1, "%", kV1Percent, false}},
    // ObjectDimensionConfidence ::= INTEGER {zeroPointZeroOneMeter(1), oneMeter(100), outOfRange(101), unavailable(102)} (0..102)
    // (0.01 m in v1; v2's is 0.1 m, 1..32)
    {"ObjectDimensionConfidence", {cf::v1::kObjectDimensionConfidence.unit, "m", kV1Conf101_102, true}},
    // ObjectDimensionValue ::= INTEGER {zeroPointOneMeter(1), oneMeter(10)} (0..1023)  (no special codes in v1)
    {"ObjectDimensionValue", {de::v1::kDimension.unit, "m", kNone, false}},
    // Radius ::= INTEGER {zeroPointOneMeter(1), oneMeter(10)} (0..10000)
    {"Radius", {de::v1::kRadius.unit, "m", kNone, false}},
    // Range ::= INTEGER {zeroPointOneMeter(1), oneMeter(10)} (0..10000)
    {"Range", {de::v1::kRange.unit, "m", kNone, false}},
    // RearOverhang ::= INTEGER {zeroPointOneMeter(1), oneMeter(10)} (0..150)
    {"RearOverhang", {de::v1::kRearOverhang.unit, "m", kNone, false}},
    // SemiRangeLength ::= INTEGER {zeroPointOneMeter(1), oneMeter(10)} (0..10000)
    {"SemiRangeLength", {de::v1::kSemiRangeLength.unit, "m", kNone, false}},
    // SensorHeight ::= INTEGER {zeroPointZeroOneMeter(1)} (-5000..5000)
    {"SensorHeight", {de::v1::kSensorHeight.unit, "m", kNone, false}},
    // SpeedValueExtended ::= INTEGER {standstill(0), oneCentimeterPerSec(1),unavailable(16383)} (-16383..16383)
    {"SpeedValueExtended", {de::v1::kSpeedExtended.unit, "m/s", kV1Speed, false}},
    // TimeOfMeasurement ::= INTEGER {oneMilliSecond(1)} (-1500..1500)
    {"TimeOfMeasurement", {0.001, "s", kNone, false}},
    // WGS84AngleValue ::= INTEGER {wgs84North(0), wgs84East(900), wgs84South(1800), wgs84West(2700), unavailable(3601)} (0..3601)
    {"WGS84AngleValue", {de::v1::kAngle.unit, "deg", kV1Angle3601, false}},
    // XSensorOffset ::= INTEGER {negativeZeroPointZeroOneMeter(-1), negativeOneMeter(-100)} (-5000..0)
    {"XSensorOffset", {de::v1::kXSensorOffset.unit, "m", kNone, false}},
    // YSensorOffset ::= INTEGER {zeroPointZeroOneMeter(1), oneMeter(100)} (-1000..1000)
    {"YSensorOffset", {de::v1::kYSensorOffset.unit, "m", kNone, false}},
    // ZSensorOffset ::= INTEGER {zeroPointZeroOneMeter(1), oneMeter(100)} (0..1000)
    {"ZSensorOffset", {de::v1::kZSensorOffset.unit, "m", kNone, false}},

    // ---- ISO_TS_19091_CPM.asn (DSRC subset; no comments in this copy) ----
    // VehicleHeight ::= INTEGER (0..127). Unit not in the shipped subset; ISO TS 19091 /
    // SAE J2735 DE_VehicleHeight: "the height of the vehicle, LSB units of 5 cm, range to 6.35 meters".
    {"VehicleHeight", {0.05, "m", kNone, false}},
    // Offset-B10 ::= INTEGER (-512..511) ... Offset-B16 ::= INTEGER (-32768..32767). No unit in the
    // subset; the CPM module's NodeOffsetPointZ comments ("node-Z1 Offset-B10, -- node is within
    // 5.11m of last node" ... "node-Z6 Offset-B16 -- ... 327.67m") give 1 cm per LSB (as J2735's
    // "a range of +- 5.11 meters"). J2735's "most negative value = unknown" is not in these modules
    // and is not applied. The generator leaves these inline INTEGERs unnamed: look up by xml_tag.
    {"Offset-B10", {de::v1::kNodeOffset.unit, "m", kNone, false}},
    {"Offset-B11", {de::v1::kNodeOffset.unit, "m", kNone, false}},
    {"Offset-B12", {de::v1::kNodeOffset.unit, "m", kNone, false}},
    {"Offset-B13", {de::v1::kNodeOffset.unit, "m", kNone, false}},
    {"Offset-B14", {de::v1::kNodeOffset.unit, "m", kNone, false}},
    {"Offset-B16", {de::v1::kNodeOffset.unit, "m", kNone, false}},
};

// v1 INTEGER types with no physical meaning: identifiers, counts, code lists.
constexpr const char* kV1NotPhysical[] = {
    "AnimalSubclassType",        // {unknown(0)} (0..255): class code
    "DynamicStatus",             // {dynamic(0), hasBeenDynamic(1), static(2)}: code
    "Identifier",                // (0..255): id
    "IntersectionID",            // DSRC (0..65535): id
    "LaneID",                    // DSRC (0..255): id
    "NumberOfPerceivedObjects",  // (0..255): count
    "ObjectRefPoint",            // {mid(0), bottomLeft(1), ...}: code
    "OtherSublassType",          // {unknown(0), roadSideUnit(1)}: class code (module's spelling)
    "PersonSubclassType",        // {unknown(0), pedestrian(1), ...}: class code
    "RefPointId",                // (0..255): id
    "RegionId",                  // DSRC (0..255): id
    "RoadRegulatorID",           // DSRC (0..65535): id
    "RoadSegmentID",             // DSRC (0..65535): id
    "SegmentCount",              // (1..127): count
    "SensorType",                // {undefined(0), radar(1), ...} (0..15): code
    "StationID",                 // (0..4294967295): id
    "StationType",               // {unknown(0), pedestrian(1), ...}: code
    "VehicleSubclassType",       // {unknown(0), moped(1), ...}: class code
};

// ---------------------------------------------------------------- v2 specials
constexpr Special kV2AccelerationConfidence[] = {
    {0, "doNotUse"}, {1, "", B::le}, {101, "outOfRange", B::gt_prev}, {102, "unavailable"}};
constexpr Special kV2AccelerationMagnitude[] = {{160, "outOfRange", B::gt_prev}, {161, "unavailable"}};
constexpr Special kV2Acceleration[] = {
    {-160, "outOfRange", B::le}, {160, "outOfRange", B::gt_prev}, {161, "unavailable"}};
constexpr Special kV2Altitude[] = {
    {-100000, "outOfRange", B::le}, {800000, "outOfRange", B::gt_prev}, {800001, "unavailable"}};
constexpr Special kV2Conf126_127[] = {{1, "", B::le}, {126, "outOfRange", B::gt_prev}, {127, "unavailable"}};
constexpr Special kV2Angle3600_3601[] = {{3600, "doNotUse"}, {3601, "unavailable"}};
constexpr Special kV2AngularVelocity[] = {
    {-255, "outOfRange", B::le}, {255, "outOfRange", B::gt_prev}, {256, "unavailable"}};
constexpr Special kV2Coordinate[] = {{-32768, "outOfRange", B::le}, {32767, "outOfRange", B::gt_prev}};
constexpr Special kV2CoordinateLarge[] = {{-131072, "outOfRange", B::le}, {131071, "outOfRange", B::gt_prev}};
constexpr Special kV2CoordinateSmall[] = {{-3094, "outOfRange", B::le}, {1001, "outOfRange", B::gt_prev}};
constexpr Special kV2ConfidenceLevel[] = {{101, "unavailable"}};
constexpr Special kV2CoordinateConfidence[] = {{1, "", B::le}, {4095, "outOfRange", B::gt_prev}, {4096, "unavailable"}};
constexpr Special kV2Correlation[] = {{101, "unavailable"}};
constexpr Special kV2DeltaTime[] = {{-2048, "", B::le}, {2047, "", B::gt_prev}};
constexpr Special kV2Latitude[] = {{900000001, "unavailable"}};
constexpr Special kV2Longitude[] = {{-1800000000, "doNotUse"}, {1800000001, "unavailable"}};
constexpr Special kV2LanePositionConfidence[] = {
    {1, "", B::le}, {1022, "outOfRange", B::gt_prev}, {1023, "unavailable"}};
constexpr Special kV2LanePosition[] = {{32766, "outOfRange", B::gt_prev}, {32767, "unavailable"}};
constexpr Special kV2ObjectDimensionConfidence[] = {
    {1, "", B::le}, {31, "outOfRange", B::gt_prev}, {32, "unavailable"}};
constexpr Special kV2ObjectDimension[] = {{1, "", B::le}, {255, "outOfRange", B::gt_prev}, {256, "unavailable"}};
constexpr Special kV2PerceptionQuality[] = {{0, "noConfidence"}, {15, "fullConfidence"}};
constexpr Special kV2SemiAxis[] = {
    {0, "doNotUse"}, {1, "", B::le}, {4094, "outOfRange", B::gt_prev}, {4095, "unavailable"}};
constexpr Special kV2Speed[] = {{0, "standstill"}, {16382, "outOfRange", B::gt_prev}, {16383, "unavailable"}};
constexpr Special kV2VehicleWidth[] = {{1, "", B::le}, {61, "outOfRange", B::gt_prev}, {62, "unavailable"}};
constexpr Special kV2Velocity[] = {
    {-16383, "outOfRange", B::le}, {16382, "outOfRange", B::ge_prev}, {16383, "unavailable"}};

constexpr Entry kV2[] = {
    // AccelerationConfidence (0..102): "n (n > 0 and n < 101) if the confidence value is equal to or
    // less than n x 0,1 m/s^2 ...; 101 ... out of range i.e. greater than 10 m/s^2; 102 unavailable;
    // The value 0 shall not be used"; default confidence level 95 %; @unit 0,1 m/s^2
    {"AccelerationConfidence", {cf::v2::kAccelerationConfidence.unit, "m/s²", kV2AccelerationConfidence, true}},
    // AccelerationMagnitudeValue (0..161): "0 no acceleration; n ... n x 0,1 m/s^2; 160 for
    // acceleration values greater than 15,9 m/s^2; 161 unavailable"; @unit 0,1 m/s^2
    {"AccelerationMagnitudeValue", {de::v2::kAccelMagnitude.unit, "m/s²", kV2AccelerationMagnitude, false}},
    // AccelerationValue (-160..161): "-160 for acceleration values equal to or less than -16 m/s^2;
    // 160 ... greater than 15,9 m/s^2; 161 unavailable"; @unit 0,1 m/s^2
    {"AccelerationValue", {de::v2::kAccel.unit, "m/s²", kV2Acceleration, false}},
    // AltitudeValue (-100000..800001): "-100 000 if the altitude is equal to or less than -1 000 m;
    // 800 000 if the altitude greater than 7 999,99 m; 800 001 not available"; @unit 0,01 metre
    // (named numbers negativeOutOfRange, postiveOutOfRange [sic], unavailable)
    {"AltitudeValue", {de::v2::kAltitude.unit, "m", kV2Altitude, false}},
    // AngleConfidence (1..127): "n ... equal to or less than n * 0,1 degrees; 126 out of range,
    // i.e. greater than 12,5 degrees; 127 not available"; 95 %; @unit 0,1 degrees
    {"AngleConfidence", {cf::v2::kAngleConfidence.unit, "deg", kV2Conf126_127, true}},
    // CartesianAngleValue (0..3601): "n (n >= 0 and n < 3600) ... n x 0,1 degrees; `36001` [sic,
    // named number unavailable(3601)] not available; The value 3600 shall not be used"; @unit 0,1 degrees
    {"CartesianAngleValue", {de::v2::kAngle.unit, "deg", kV2Angle3600_3601, false}},
    // CartesianAngularVelocityComponentValue (-255..256): "-255 ... equal to or less than
    // -255 degrees/s; n ... n x 1 degree/s; 255 ... greater than 254 degrees/s; 256 unavailable"; @unit degree/s
    {"CartesianAngularVelocityComponentValue", {de::v2::kAngularVelocity.unit, "deg/s", kV2AngularVelocity, false}},
    // CartesianCoordinate (-32768..32767): "-32 768 ... out of range, i.e. less than or equal to
    // -327,68 metres; 32 767 ... greater than + 327,66 metres"; @unit 0,01 m
    {"CartesianCoordinate", {de::v2::kCoordinate.unit, "m", kV2Coordinate, false}},
    // CartesianCoordinateLarge (-131072..131071): "-131072 ... less than or equal to -1 310,72
    // metres; 131 071 ... greater than + 1 310,70 metres"; @unit 0,01 m
    {"CartesianCoordinateLarge", {de::v2::kCoordinateLarge.unit, "m", kV2CoordinateLarge, false}},
    // CartesianCoordinateSmall (-3094..1001): "`3094` [sic, negativeOutOfRange(-3094)] ... less
    // than or equal to -30,94 metres; 1001 ... greater than 10 metres"; @unit 0,01 m
    {"CartesianCoordinateSmall", {de::v2::kCoordinateSmall.unit, "m", kV2CoordinateSmall, false}},
    // ConfidenceLevel (1..101): "n (n > 0 and n < 101) : for the confidence level in %;
    // 101 : not available"; @unit Percent
    {"ConfidenceLevel", {1, "%", kV2ConfidenceLevel, false}},
    // CoordinateConfidence (1..4096): "n ... equal to or less than n x 0,01 metre; 4095 ... greater
    // than 40,94 metres; 4096 not available"; 95 %; @unit 0,01 m
    {"CoordinateConfidence", {cf::v2::kCoordinateConfidence.unit, "m", kV2CoordinateConfidence, true}},
    // CorrelationCellValue (-100..101): "-100 full negative correlation; n ... equal to n x 100
    // [i.e. n/100]; 0 no correlation; 100 full positive correlation; 101 unavailable";
    // @unit: the value is scaled by 100 (dimensionless, printed as the coefficient)
    {"CorrelationCellValue", {0.01, "", kV2Correlation, false}},
    // DeltaTimeMilliSecondSigned (-2048..2047): "-2048 for time values equal to or less than
    // -2,048 s; n ... n x 0,001 s; 2047 for time values greater than 2,046 s"; @unit 0,001 s.
    // (No named numbers. PerceivedObject.objectAge uses it as (0..2047), with the field comment
    // "Value 1500 indicates that the object has been observed for more than 1.5s" - field-level,
    // not applied here.)
    {"DeltaTimeMilliSecondSigned", {0.001, "s", kV2DeltaTime, false}},
    // HeadingValue (0..3601): "When the information is not available, the DE shall be set to 3 601.
    // The value 3600 shall not be used"; Unit: 0,1 degree (doNotUse(3600), unavailable(3601))
    {"HeadingValue", {de::v2::kAngle.unit, "deg", kV2Angle3600_3601, false}},
    // Latitude (-900000000..900000001): "n x 10^-7 degree ...; 900 000 001 when the information
    // is unavailable"; @unit: 10^-7 degree
    {"Latitude", {de::v2::kLatitude.unit, "deg", kV2Latitude, false}},
    // Longitude (-1800000000..1800000001): "1 800 000 001 when the information is unavailable;
    // The value -1 800 000 000 shall not be used" (valueNotUsed); @unit: 10^-7 degree
    {"Longitude", {de::v2::kLongitude.unit, "deg", kV2Longitude, false}},
    // LongitudinalLanePositionConfidence (0..1023): "n (n > 0 and n < 1 022) ... equal to or less
    // than n x 0,1 m; 1 022 ... out of range i.e. greater than 102,1 m; 1 023 unavailable";
    // 95 %; @unit 0,1 metre (0 is in the range but not described)
    {"LongitudinalLanePositionConfidence",
     {cf::v2::kLongitudinalLanePositionConfidence.unit, "m", kV2LanePositionConfidence, true}},
    // LongitudinalLanePositionValue (0..32767): "n (n >= 0 and n < 32766) ... n x 0,1 metre;
    // 32 766 ... out of range, i.e. greater than 3276,5 m; 32 767 not available"; @unit 0,1 metre
    {"LongitudinalLanePositionValue", {de::v2::kLanePosition.unit, "m", kV2LanePosition, false}},
    // ObjectDimensionConfidence (1..32): "n (n > 0 and n < 31) ... equal to or less than n x 0,1
    // metre; 31 ... out of range i.e. greater than 3,0 m; 32 unavailable"; 95 %; @unit 0,1 m
    {"ObjectDimensionConfidence", {cf::v2::kObjectDimensionConfidence.unit, "m", kV2ObjectDimensionConfidence, true}},
    // ObjectDimensionValue (1..256): "n (n > 0 and n < 255) if the accuracy [sic] is equal to or
    // less than n x 0,1 m; 255 ... out of range i.e. greater than 25,4 m; 256 unavailable"; @unit 0,1 m
    {"ObjectDimensionValue", {de::v2::kDimension.unit, "m", kV2ObjectDimension, false}},
    // ObjectPerceptionQuality (0..15): "0 : no confidence ...; n (n > 0 and n < 15) : for the
    // applicable confidence value; 15 : full confidence"; @unit n/a (printed as the bare level)
    {"ObjectPerceptionQuality", {1, "", kV2PerceptionQuality, false}},
    // SemiAxisLength (0..4095): "n (n > 0 and n < 4 094) if the accuracy is equal to or less than
    // n * 0,01 metre; 4 094 ... out of range, i.e. greater than 4,093 m [sic: 40,93 m at 0,01 m];
    // 4 095 unavailable; The value 0 shall not be used" (doNotUse(0)); 95 %; @unit 0,01 metre
    {"SemiAxisLength", {cf::v2::kSemiAxisLength.unit, "m", kV2SemiAxis, true}},
    // SpeedConfidence (1..127): "n ... equal to or less than n * 0,01 m/s; 126 ... out of range,
    // i.e. greater than 1,25 m/s; 127 not available"; 95 %; @unit: 0,01 m/s
    {"SpeedConfidence", {cf::v2::kSpeedConfidence.unit, "m/s", kV2Conf126_127, true}},
    // SpeedValue (0..16383): "0 in a standstill situation; n ... n x 0,01 m/s; 16 382 for speed
    // values greater than 163,81 m/s; 16 383 ... not available"; @unit: 0,01 m/s
    {"SpeedValue", {de::v2::kSpeed.unit, "m/s", kV2Speed, false}},
    // StandardLength12b ::= INTEGER (0..4095); @unit: 0,1 metre (no special codes)
    {"StandardLength12b", {de::v2::kStandardLength12b.unit, "m", kNone, false}},
    // StandardLength1B ::= INTEGER (0..255); @unit: 0,1 metre (no special codes)
    {"StandardLength1B", {de::v2::kStandardLength1B.unit, "m", kNone, false}},
    // TimestampIts (0..4398046511103): "number of elapsed (TAI) milliseconds since the ITS Epoch
    // 00:00:00.000 UTC, 1 January 2004 ... not altered by leap seconds"; @unit: 0,001 s
    {"TimestampIts", {0.001, "s", kNone, false, Format::its_time}},
    // VehicleWidth (1..62): "n (n > 0 and n < 61) ... equal to or less than n x 0,1 metre; 61 ...
    // greater than 6,0 metres; 62 ... unavailable"; @unit: 0,1 metre
    {"VehicleWidth", {0.1, "m", kV2VehicleWidth, false}},
    // VelocityComponentValue (-16383..16383): "-16 383 if the velocity is equal to or smaller than
    // -163,83 m/s; n ... n x 0,01 m/s; 16 382 for velocity values equal to or greater than
    // 163,81 m/s; 16 383 ... not available"; @unit: 0,01 m/s
    {"VelocityComponentValue", {de::v2::kVelocity.unit, "m/s", kV2Velocity, false}},
    // Wgs84AngleConfidence (1..127): "n (n >= 1 and n < 126) ... equal to or less than n x 0,1
    // degrees; 126 ... out of range, i.e. greater than 12,5 degrees; 127 not available"; 95 %;
    // @unit 0,1 degrees
    {"Wgs84AngleConfidence", {cf::v2::kWgs84AngleConfidence.unit, "deg", kV2Conf126_127, true}},
    // Wgs84AngleValue (0..3601): "When the information is not available, the DE shall be set to
    // 3 601. The value 3600 shall not be used"; @unit 0,1 degrees
    {"Wgs84AngleValue", {de::v2::kAngle.unit, "deg", kV2Angle3600_3601, false}},
};

// v2 INTEGER types with no physical meaning: identifiers, counts, code lists.
constexpr const char* kV2NotPhysical[] = {
    "CardinalNumber1B",        // (0..255): "counts the size of a set"
    "CardinalNumber3b",        // (1..8): count
    "CpmContainerId",          // (1..16): container type identifier (CPM-PDU-Descriptions)
    "Identifier1B",            // (0..255): "general identifier"
    "Identifier2B",            // (0..65535): "general identifier"
    "MessageId",               // {denm(1), cam(2), ..., cpm(14), ...} (0..255): code
    "OrdinalNumber1B",         // (0..255): "position of an element in a set"
    "OrdinalNumber3b",         // (1..8): position
    "OtherSubClass",           // {unknown(0), singleObject(1), ...}: class code
    "SensorType",              // {undefined(0), radar(1), ...} (0..31): code
    "StationId",               // (0..4294967295): ITS-S identifier
    "TrafficParticipantType",  // {unknown(0), pedestrian(1), ...} (0..255): code
};

// ------------------------------------------------------------------- helpers
int decimals(double scale) {
  for (int d = 0; d < 10; ++d) {
    double scaled = scale * std::pow(10.0, d);
    if (std::fabs(scaled - std::round(scaled)) < 1e-9 * std::max(1.0, scaled)) return d;
  }
  return 10;
}

std::string number(const Unit& u, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals(u.scale), v);
  std::string s = buf;
  if (s.find_first_not_of("-0.") == std::string::npos && s[0] == '-') s.erase(0, 1);  // no "-0.00"
  if (*u.unit) {
    s += ' ';
    s += u.unit;
  }
  return s;
}

std::string bound_text(const Unit& u, const Special& sp) {
  switch (sp.bound) {
    case Bound::le: return "≤ " + number(u, static_cast<double>(sp.code) * u.scale);
    case Bound::gt_prev: return "> " + number(u, static_cast<double>(sp.code - 1) * u.scale);
    case Bound::ge_prev: return "≥ " + number(u, static_cast<double>(sp.code - 1) * u.scale);
    case Bound::none: break;
  }
  return {};
}

// Days since 1970-01-01 -> civil date (H. Hinnant's algorithm), and back.
constexpr long long days_from_civil(long long y, unsigned m, unsigned d) {
  y -= m <= 2;
  const long long era = (y >= 0 ? y : y - 399) / 400;
  const unsigned yoe = static_cast<unsigned>(y - era * 400);
  const unsigned doy = (153 * (m + (m > 2 ? -3 : 9)) + 2) / 5 + d - 1;
  const unsigned doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
  return era * 146097 + static_cast<long long>(doe) - 719468;
}

void civil_from_days(long long z, long long& y, unsigned& m, unsigned& d) {
  z += 719468;
  const long long era = (z >= 0 ? z : z - 146096) / 146097;
  const unsigned doe = static_cast<unsigned>(z - era * 146097);
  const unsigned yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365;
  const unsigned doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
  const unsigned mp = (5 * doy + 2) / 153;
  d = doy - (153 * mp + 2) / 5 + 1;
  m = mp < 10 ? mp + 3 : mp - 9;
  y = static_cast<long long>(yoe) + era * 400 + (m <= 2);
}

constexpr long long kItsEpochDays = days_from_civil(2004, 1, 1);
constexpr long long kMsPerDay = 86'400'000;

// UTC midnights directly after each leap second inserted since the ITS epoch (IERS Bulletin C).
constexpr long long kLeapMidnights[] = {
    days_from_civil(2006, 1, 1), days_from_civil(2009, 1, 1), days_from_civil(2012, 7, 1),
    days_from_civil(2015, 7, 1), days_from_civil(2017, 1, 1),
};

std::string its_time(long long ms) {
  // Elapsed ms at which leap second i starts: the following midnight on the leap-free scale plus
  // the i leap seconds already inserted before it.
  long long leaps = 0;
  bool in_leap = false;
  for (std::size_t i = 0; i < std::size(kLeapMidnights); ++i) {
    const long long start = (kLeapMidnights[i] - kItsEpochDays) * kMsPerDay + static_cast<long long>(i) * 1000;
    if (ms >= start + 1000) {
      leaps = static_cast<long long>(i) + 1;
    } else {
      in_leap = ms >= start;  // leaps stays i: the one in progress is not yet complete
      break;
    }
  }
  long long utc = ms - leaps * 1000;      // leap-free ms since the epoch; in a leap second: 00:00:00.xxx
  if (in_leap) utc -= 1000;               // ... shown as 23:59:59.xxx, relabelled 23:59:60.xxx below
  const long long day = utc / kMsPerDay;  // utc >= 0: TimestampIts is non-negative
  long long rem = utc % kMsPerDay;
  long long y;
  unsigned m, d;
  civil_from_days(kItsEpochDays + day, y, m, d);
  const long long h = rem / 3'600'000;
  rem %= 3'600'000;
  const long long mi = rem / 60'000;
  rem %= 60'000;
  const long long s = rem / 1000 + (in_leap ? 1 : 0);
  const long long frac = rem % 1000;
  char buf[64];
  std::snprintf(buf, sizeof buf, "%04lld-%02u-%02uT%02lld:%02lld:%02lld.%03lldZ", y, m, d, h, mi, s, frac);
  return buf;
}

}  // namespace

std::span<const Entry> entries(int version) {
  if (version == 1) return kV1;
  if (version == 2) return kV2;
  return {};
}

std::span<const char* const> not_physical(int version) {
  if (version == 1) return kV1NotPhysical;
  if (version == 2) return kV2NotPhysical;
  return {};
}

const Unit* find(int version, std::string_view type_name) {
  for (const Entry& e : entries(version))
    if (type_name == e.name) return &e.unit;
  return nullptr;
}

std::string describe(const Unit& u, long long raw) {
  for (const Special& sp : u.specials) {
    if (sp.code != raw) continue;
    if (sp.bound == Bound::none) return sp.meaning;
    std::string b = bound_text(u, sp);
    if (!*sp.meaning) return b;
    return std::string(sp.meaning) + " (" + b + ")";
  }
  switch (u.format) {
    case Format::its_time:
      if (raw < 0) break;
      return its_time(raw);
    case Format::delta_time16: return std::to_string(raw) + " ms (TimestampIts mod 65536)";
    case Format::linear: break;
  }
  return number(u, static_cast<double>(raw) * u.scale);
}

}  // namespace cpm::units
