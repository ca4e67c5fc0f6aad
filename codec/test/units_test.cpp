// The physical-meaning table (codec/src/units.hpp): every INTEGER type
// reachable from both root PDUs is described or explicitly listed as not
// physical, special codes lie inside the type's range, and describe() spot
// checks against the module text.
#include "units.hpp"

#include <gtest/gtest.h>

#include <climits>
#include <map>
#include <set>
#include <string>
#include <typeindex>
#include <vector>

#include "cpm/confidence.hpp"
#include "cpm/de.hpp"
#include "cpm/v1/schema.hpp"
#include "cpm/v2/schema.hpp"

namespace {

using cpm::schema::Kind;

struct Seen {
  long long lower = LLONG_MAX;  // widest range over all occurrences of the name
  long long upper = LLONG_MIN;
  int occurrences = 0;
};

struct Collector {
  std::map<std::string, Seen> integers;
  std::set<std::type_index> visited;
  int anonymous = 0;  // inline INTEGERs without a type name (xml_tag "INTEGER")
};

template <class D>
void collect(Collector& c);

template <class... X>
void collect_types(Collector& c, cpm::schema::List<X...>) {
  (collect<typename X::type>(c), ...);
}

template <class D>
void collect(Collector& c) {
  if (!c.visited.insert(std::type_index(typeid(D))).second) return;
  if constexpr (D::kind == Kind::Integer) {
    std::string key = D::name;
    if (key.empty()) key = D::xml_tag;  // unnamed inline INTEGER of a referenced type (Offset-B10 ...)
    if (key == "INTEGER") {
      ++c.anonymous;
      return;
    }
    Seen& s = c.integers[key];
    const auto r = D::value;
    s.lower = std::min(s.lower, r.constrained || r.semi ? r.lower : LLONG_MIN);
    s.upper = std::max(s.upper, r.constrained ? r.upper : LLONG_MAX);
    ++s.occurrences;
  } else if constexpr (D::kind == Kind::Sequence) {
    collect_types(c, typename D::members{});
  } else if constexpr (D::kind == Kind::SequenceOf) {
    collect<typename D::element>(c);
  } else if constexpr (D::kind == Kind::Choice || D::kind == Kind::OpenType) {
    collect_types(c, typename D::alternatives{});
  }
}

template <class Root>
Collector walk_schema() {
  Collector c;
  collect<Root>(c);
  return c;
}

const Collector& v1() {
  static const Collector c = walk_schema<cpm::v1::schema::CPM>();
  return c;
}
const Collector& v2() {
  static const Collector c = walk_schema<cpm::v2::schema::CollectivePerceptionMessage>();
  return c;
}
const Collector& schema(int version) { return version == 1 ? v1() : v2(); }

bool listed_not_physical(int version, const std::string& name) {
  for (const char* n : cpm::units::not_physical(version))
    if (name == n) return true;
  return false;
}

std::set<std::string> names(const Collector& c) {
  std::set<std::string> out;
  for (const auto& [name, seen] : c.integers) out.insert(name);
  return out;
}

// The INTEGER type names of the generated schemas as given in the task brief, plus
// the DSRC Offset-B* that the generator leaves unnamed (found by xml_tag).
const std::set<std::string> kV1Names = {
    "AccelerationConfidence", "AltitudeValue", "AngleConfidence", "AnimalSubclassType", "CartesianAngleValue",
    "ClassConfidence", "DistanceConfidence", "DistanceValue", "DynamicStatus", "FreeSpaceConfidence", "FrontOverhang",
    "GenerationDeltaTime", "HeadingConfidence", "HeadingValue", "HitchPointOffset", "Identifier", "IntersectionID",
    "LaneID", "LateralAccelerationValue", "Latitude", "Longitude", "LongitudinalAccelerationValue",
    "LongitudinalLanePositionConfidence", "LongitudinalLanePositionValue", "NumberOfPerceivedObjects", "ObjectAge",
    "ObjectConfidence", "ObjectDimensionConfidence", "ObjectDimensionValue", "ObjectRefPoint", "OtherSublassType",
    "PersonSubclassType", "Radius", "Range", "RearOverhang", "RefPointId", "RegionId", "RoadRegulatorID",
    "RoadSegmentID", "SegmentCount", "SemiAxisLength", "SemiRangeLength", "SensorHeight", "SensorType",
    "SpeedConfidence", "SpeedValue", "SpeedValueExtended", "StationID", "StationType", "TimeOfMeasurement",
    "VehicleHeight", "VehicleLengthValue", "VehicleSubclassType", "VehicleWidth", "VerticalAccelerationValue",
    "WGS84AngleValue", "XSensorOffset", "YSensorOffset", "YawRateValue", "ZSensorOffset",
    // unnamed in schema.hpp, xml_tag only
    "Offset-B10", "Offset-B11", "Offset-B12", "Offset-B13", "Offset-B14", "Offset-B16"};
const std::set<std::string> kV2Names = {"AccelerationConfidence",
                                        "AccelerationMagnitudeValue",
                                        "AccelerationValue",
                                        "AltitudeValue",
                                        "AngleConfidence",
                                        "CardinalNumber1B",
                                        "CardinalNumber3b",
                                        "CartesianAngleValue",
                                        "CartesianAngularVelocityComponentValue",
                                        "CartesianCoordinate",
                                        "CartesianCoordinateLarge",
                                        "CartesianCoordinateSmall",
                                        "ConfidenceLevel",
                                        "CoordinateConfidence",
                                        "CorrelationCellValue",
                                        "CpmContainerId",
                                        "DeltaTimeMilliSecondSigned",
                                        "HeadingValue",
                                        "Identifier1B",
                                        "Identifier2B",
                                        "Latitude",
                                        "Longitude",
                                        "LongitudinalLanePositionConfidence",
                                        "LongitudinalLanePositionValue",
                                        "MessageId",
                                        "ObjectDimensionConfidence",
                                        "ObjectDimensionValue",
                                        "ObjectPerceptionQuality",
                                        "OrdinalNumber1B",
                                        "OrdinalNumber3b",
                                        "OtherSubClass",
                                        "SemiAxisLength",
                                        "SensorType",
                                        "SpeedConfidence",
                                        "SpeedValue",
                                        "StandardLength12b",
                                        "StandardLength1B",
                                        "StationId",
                                        "TimestampIts",
                                        "TrafficParticipantType",
                                        "VehicleWidth",
                                        "VelocityComponentValue",
                                        "Wgs84AngleConfidence",
                                        "Wgs84AngleValue"};

class PerVersion : public ::testing::TestWithParam<int> {};

TEST_P(PerVersion, WalkFindsTheExpectedIntegerTypes) {
  const int v = GetParam();
  EXPECT_EQ(names(schema(v)), v == 1 ? kV1Names : kV2Names);
  // v1: ItsPduHeader protocolVersion/messageID; v2: MessageRateHz mantissa/exponent.
  EXPECT_EQ(schema(v).anonymous, 2);
}

TEST_P(PerVersion, EveryReachableIntegerIsDescribedOrListedAsNotPhysical) {
  const int v = GetParam();
  for (const auto& [name, seen] : schema(v).integers) {
    const bool described = cpm::units::find(v, name) != nullptr;
    const bool listed = listed_not_physical(v, name);
    EXPECT_TRUE(described != listed) << "v" << v << " " << name << (described ? " is in both lists" : " is in neither");
  }
}

TEST_P(PerVersion, EveryTableNameIsReachableAndUnique) {
  const int v = GetParam();
  const auto& ints = schema(v).integers;
  std::set<std::string> seen;
  for (const auto& e : cpm::units::entries(v)) {
    EXPECT_TRUE(ints.contains(e.name)) << "v" << v << " stale entry " << e.name;
    EXPECT_TRUE(seen.insert(e.name).second) << "v" << v << " duplicate " << e.name;
  }
  for (const char* n : cpm::units::not_physical(v)) {
    EXPECT_TRUE(ints.contains(n)) << "v" << v << " stale not-physical name " << n;
    EXPECT_TRUE(seen.insert(n).second) << "v" << v << " duplicate " << n;
  }
  EXPECT_EQ(seen.size(), ints.size());
}

TEST_P(PerVersion, SpecialCodesLieInsideTheTypeRange) {
  const int v = GetParam();
  const auto& ints = schema(v).integers;
  for (const auto& e : cpm::units::entries(v)) {
    auto it = ints.find(e.name);
    ASSERT_NE(it, ints.end()) << e.name;
    std::set<long long> codes;
    for (const auto& sp : e.unit.specials) {
      EXPECT_GE(sp.code, it->second.lower) << "v" << v << " " << e.name;
      EXPECT_LE(sp.code, it->second.upper) << "v" << v << " " << e.name;
      EXPECT_TRUE(codes.insert(sp.code).second) << "v" << v << " " << e.name << " repeats " << sp.code;
    }
    EXPECT_GT(e.unit.scale, 0) << e.name;
  }
}

INSTANTIATE_TEST_SUITE_P(Cpm, PerVersion, ::testing::Values(1, 2),
                         [](const auto& info) { return "v" + std::to_string(info.param); });

std::string d(int version, const char* type, long long raw) {
  const cpm::units::Unit* u = cpm::units::find(version, type);
  if (!u) return std::string("<no unit for ") + type + ">";
  return cpm::units::describe(*u, raw);
}

TEST(Describe, V2AgainstTheCdd) {
  EXPECT_EQ(d(2, "SemiAxisLength", 500), "5.00 m");
  EXPECT_EQ(d(2, "SemiAxisLength", 4095), "unavailable");
  EXPECT_EQ(d(2, "SemiAxisLength", 4094), "outOfRange (> 40.93 m)");
  EXPECT_EQ(d(2, "SemiAxisLength", 1), "≤ 0.01 m");
  EXPECT_EQ(d(2, "SemiAxisLength", 0), "doNotUse");
  EXPECT_EQ(d(2, "HeadingValue", 3601), "unavailable");
  EXPECT_EQ(d(2, "HeadingValue", 3600), "doNotUse");
  EXPECT_EQ(d(2, "HeadingValue", 900), "90.0 deg");
  EXPECT_EQ(d(2, "VelocityComponentValue", 16383), "unavailable");
  EXPECT_EQ(d(2, "VelocityComponentValue", 16382), "outOfRange (≥ 163.81 m/s)");
  EXPECT_EQ(d(2, "VelocityComponentValue", -16383), "outOfRange (≤ -163.83 m/s)");
  EXPECT_EQ(d(2, "VelocityComponentValue", -150), "-1.50 m/s");
  EXPECT_EQ(d(2, "SpeedValue", 16382), "outOfRange (> 163.81 m/s)");
  EXPECT_EQ(d(2, "SpeedValue", 0), "standstill");
  EXPECT_EQ(d(2, "AltitudeValue", 800000), "outOfRange (> 7999.99 m)");
  EXPECT_EQ(d(2, "AltitudeValue", -100000), "outOfRange (≤ -1000.00 m)");
  EXPECT_EQ(d(2, "AltitudeValue", 800001), "unavailable");
  EXPECT_EQ(d(2, "AccelerationValue", -160), "outOfRange (≤ -16.0 m/s²)");
  EXPECT_EQ(d(2, "AccelerationConfidence", 101), "outOfRange (> 10.0 m/s²)");
  EXPECT_EQ(d(2, "CartesianCoordinateSmall", -3094), "outOfRange (≤ -30.94 m)");
  EXPECT_EQ(d(2, "CartesianCoordinateSmall", 1001), "outOfRange (> 10.00 m)");
  EXPECT_EQ(d(2, "CartesianCoordinateLarge", 131071), "outOfRange (> 1310.70 m)");
  EXPECT_EQ(d(2, "CoordinateConfidence", 4095), "outOfRange (> 40.94 m)");
  EXPECT_EQ(d(2, "ObjectDimensionConfidence", 31), "outOfRange (> 3.0 m)");
  EXPECT_EQ(d(2, "ObjectDimensionValue", 255), "outOfRange (> 25.4 m)");
  EXPECT_EQ(d(2, "LongitudinalLanePositionConfidence", 1022), "outOfRange (> 102.1 m)");
  EXPECT_EQ(d(2, "LongitudinalLanePositionValue", 32766), "outOfRange (> 3276.5 m)");
  EXPECT_EQ(d(2, "VehicleWidth", 61), "outOfRange (> 6.0 m)");
  EXPECT_EQ(d(2, "Wgs84AngleConfidence", 126), "outOfRange (> 12.5 deg)");
  EXPECT_EQ(d(2, "CartesianAngularVelocityComponentValue", 255), "outOfRange (> 254 deg/s)");
  EXPECT_EQ(d(2, "DeltaTimeMilliSecondSigned", -2048), "≤ -2.048 s");
  EXPECT_EQ(d(2, "DeltaTimeMilliSecondSigned", 2047), "> 2.046 s");
  EXPECT_EQ(d(2, "DeltaTimeMilliSecondSigned", 100), "0.100 s");
  EXPECT_EQ(d(2, "ConfidenceLevel", 95), "95 %");
  EXPECT_EQ(d(2, "ConfidenceLevel", 101), "unavailable");
  EXPECT_EQ(d(2, "CorrelationCellValue", -50), "-0.50");
  EXPECT_EQ(d(2, "CorrelationCellValue", 101), "unavailable");
  EXPECT_EQ(d(2, "ObjectPerceptionQuality", 15), "fullConfidence");
  EXPECT_EQ(d(2, "Longitude", 134000000), "13.4000000 deg");
  EXPECT_EQ(d(2, "Longitude", -1800000000), "doNotUse");
  EXPECT_EQ(d(2, "StandardLength12b", 4095), "409.5 m");
}

TEST(Describe, V1AgainstTheNamedNumbers) {
  EXPECT_EQ(d(1, "Latitude", 900000001), "unavailable");
  EXPECT_EQ(d(1, "Latitude", 525200000), "52.5200000 deg");
  EXPECT_EQ(d(1, "Latitude", -1), "-0.0000001 deg");
  EXPECT_EQ(d(1, "Longitude", 1800000001), "unavailable");
  EXPECT_EQ(d(1, "SpeedValue", 16382), "163.82 m/s");  // no outOfRange code in v1
  EXPECT_EQ(d(1, "SpeedValue", 16383), "unavailable");
  EXPECT_EQ(d(1, "SemiAxisLength", 4094), "outOfRange (> 40.93 m)");
  EXPECT_EQ(d(1, "SemiAxisLength", 0), "0.00 m");  // v2 only forbids 0
  EXPECT_EQ(d(1, "ClassConfidence", 0), "unknown");
  EXPECT_EQ(d(1, "ClassConfidence", 101), "unavailable");
  EXPECT_EQ(d(1, "ClassConfidence", 57), "57 %");
  EXPECT_EQ(d(1, "ObjectDimensionConfidence", 101), "outOfRange (> 1.00 m)");  // 0.01 m in v1
  EXPECT_EQ(d(1, "ObjectDimensionConfidence", 102), "unavailable");
  EXPECT_EQ(d(1, "LongitudinalLanePositionConfidence", 50), "0.50 m");
  EXPECT_EQ(d(1, "HeadingConfidence", 1), "≤ 0.1 deg");
  EXPECT_EQ(d(1, "HeadingConfidence", 127), "unavailable");
  EXPECT_EQ(d(1, "AccelerationConfidence", 101), "outOfRange (> 10.0 m/s²)");
  EXPECT_EQ(d(1, "YawRateValue", -100), "-1.00 deg/s");
  EXPECT_EQ(d(1, "YawRateValue", 32767), "unavailable");
  EXPECT_EQ(d(1, "VehicleLengthValue", 1022), "outOfRange (> 102.1 m)");
  EXPECT_EQ(d(1, "LongitudinalAccelerationValue", 161), "unavailable");
  EXPECT_EQ(d(1, "ObjectAge", 1500), "1.500 s");
  EXPECT_EQ(d(1, "TimeOfMeasurement", -25), "-0.025 s");
  EXPECT_EQ(d(1, "VehicleHeight", 40), "2.00 m");
  EXPECT_EQ(d(1, "Offset-B10", -511), "-5.11 m");
  EXPECT_EQ(d(1, "XSensorOffset", -5000), "-50.00 m");
  EXPECT_EQ(d(1, "GenerationDeltaTime", 12345), "12345 ms (TimestampIts mod 65536)");
}

TEST(Describe, TimestampIts) {
  EXPECT_EQ(d(2, "TimestampIts", 0), "2004-01-01T00:00:00.000Z");
  // The CDD's example: "The value for TimestampIts for 1 January 2007 00:00:00.000 UTC is
  // 94 694 401 000 milliseconds, which includes one leap second insertion since the ITS epoch."
  EXPECT_EQ(d(2, "TimestampIts", 94694401000), "2007-01-01T00:00:00.000Z");
  // Around the leap second at the end of 2016 (4 earlier ones since 2004).
  EXPECT_EQ(d(2, "TimestampIts", 410313603999), "2016-12-31T23:59:59.999Z");
  EXPECT_EQ(d(2, "TimestampIts", 410313604500), "2016-12-31T23:59:60.500Z");
  EXPECT_EQ(d(2, "TimestampIts", 410313605500), "2017-01-01T00:00:00.500Z");
  // "As of 1 January, 2022, TimestampIts is 5 seconds ahead of UTC".
  EXPECT_EQ(d(2, "TimestampIts", 641649605000), "2024-05-01T12:00:00.000Z");
}

TEST(Find, NotPhysicalAndUnknownNamesGiveNullptr) {
  EXPECT_EQ(cpm::units::find(2, "StationId"), nullptr);
  EXPECT_EQ(cpm::units::find(2, "Identifier1B"), nullptr);
  EXPECT_EQ(cpm::units::find(2, "CpmContainerId"), nullptr);
  EXPECT_EQ(cpm::units::find(2, "SensorType"), nullptr);
  EXPECT_EQ(cpm::units::find(1, "StationID"), nullptr);
  EXPECT_EQ(cpm::units::find(1, "StationId"), nullptr);  // v2 spelling
  EXPECT_EQ(cpm::units::find(1, "TimestampIts"), nullptr);
  EXPECT_EQ(cpm::units::find(3, "SpeedValue"), nullptr);
  ASSERT_NE(cpm::units::find(1, "SemiAxisLength"), nullptr);
  EXPECT_TRUE(cpm::units::find(1, "SemiAxisLength")->confidence95);
  EXPECT_FALSE(cpm::units::find(2, "SpeedValue")->confidence95);
}

// ------------------------------------------ the value and confidence tables --
// cpm/de.hpp (value DEs) and cpm/confidence.hpp (confidence DEs) are what the view and the
// physical model read; units.cpp prints the same DEs. They must agree on the scale, and every
// code the tables give a meaning (unavailable, out of range) must be one units.cpp names.

bool names_code(const cpm::units::Unit& u, long long code) {
  for (const auto& sp : u.specials)
    if (sp.code == code) return true;
  return false;
}

TEST(DeTables, UnitsAgreeWithTheValueTable) {
  namespace de = cpm::de;
  struct Row {
    int version;
    const char* name;
    const de::Value& d;
  };
  const Row rows[] = {
      {1, "Latitude", de::v1::kLatitude},
      {1, "Longitude", de::v1::kLongitude},
      {1, "AltitudeValue", de::v1::kAltitude},
      {1, "HeadingValue", de::v1::kAngle},
      {1, "CartesianAngleValue", de::v1::kAngle},
      {1, "WGS84AngleValue", de::v1::kAngle},
      {1, "DistanceValue", de::v1::kDistance},
      {1, "SpeedValueExtended", de::v1::kSpeedExtended},
      {1, "SpeedValue", de::v1::kSpeed},
      {1, "LongitudinalAccelerationValue", de::v1::kAccel},
      {1, "LateralAccelerationValue", de::v1::kAccel},
      {1, "VerticalAccelerationValue", de::v1::kAccel},
      {1, "ObjectDimensionValue", de::v1::kDimension},
      {1, "TimeOfMeasurement", de::v1::kTimeOfMeasurement},
      {1, "ObjectAge", de::v1::kObjectAge},
      {1, "GenerationDeltaTime", de::v1::kGenerationDeltaTime},
      {1, "Range", de::v1::kRange},
      {1, "XSensorOffset", de::v1::kXSensorOffset},
      {1, "YSensorOffset", de::v1::kYSensorOffset},
      {1, "ZSensorOffset", de::v1::kZSensorOffset},
      {1, "SensorHeight", de::v1::kSensorHeight},
      {1, "Offset-B16", de::v1::kNodeOffset},
      {1, "Radius", de::v1::kRadius},
      {1, "SemiRangeLength", de::v1::kSemiRangeLength},
      {1, "HitchPointOffset", de::v1::kHitchPointOffset},
      {1, "FrontOverhang", de::v1::kFrontOverhang},
      {1, "RearOverhang", de::v1::kRearOverhang},
      {1, "LongitudinalLanePositionValue", de::v1::kLanePosition},
      {2, "Latitude", de::v2::kLatitude},
      {2, "Longitude", de::v2::kLongitude},
      {2, "AltitudeValue", de::v2::kAltitude},
      {2, "Wgs84AngleValue", de::v2::kAngle},
      {2, "CartesianAngleValue", de::v2::kAngle},
      {2, "HeadingValue", de::v2::kAngle},
      {2, "CartesianCoordinateLarge", de::v2::kCoordinateLarge},
      {2, "CartesianCoordinate", de::v2::kCoordinate},
      {2, "CartesianCoordinateSmall", de::v2::kCoordinateSmall},
      {2, "VelocityComponentValue", de::v2::kVelocity},
      {2, "SpeedValue", de::v2::kSpeed},
      {2, "AccelerationValue", de::v2::kAccel},
      {2, "AccelerationMagnitudeValue", de::v2::kAccelMagnitude},
      {2, "ObjectDimensionValue", de::v2::kDimension},
      {2, "CartesianAngularVelocityComponentValue", de::v2::kAngularVelocity},
      {2, "DeltaTimeMilliSecondSigned", de::v2::kDeltaTime},
      {2, "TimestampIts", de::v2::kTimestampIts},
      {2, "StandardLength12b", de::v2::kStandardLength12b},
      {2, "StandardLength1B", de::v2::kStandardLength1B},
      {2, "LongitudinalLanePositionValue", de::v2::kLanePosition},
  };
  for (const auto& r : rows) {
    SCOPED_TRACE(std::string(r.name) + " v" + std::to_string(r.version));
    const auto* u = cpm::units::find(r.version, r.name);
    ASSERT_NE(u, nullptr);
    // units.cpp prints milliseconds as seconds.
    const double scale = std::string(r.d.si) == "ms" && std::string(u->unit) == "s" ? u->scale * 1000 : u->scale;
    EXPECT_NEAR(scale, r.d.unit, 1e-12 * r.d.unit);
    for (auto code : {r.d.unavailable, r.d.below, r.d.above}) {
      if (code) {
        EXPECT_TRUE(names_code(*u, *code)) << "code " << *code;
      }
    }
  }
}

TEST(DeTables, UnitsAgreeWithTheConfidenceTable) {
  int checked = 0;
  for (const auto* s : cpm::confidence::all_scales()) {
    if (s->bins) continue;  // ENUMERATED bins: not INTEGER types, units.cpp has no entry
    SCOPED_TRACE(std::string(s->de) + " v" + std::to_string(s->version));
    const auto* u = cpm::units::find(s->version, s->de);
    ASSERT_NE(u, nullptr);
    EXPECT_TRUE(u->confidence95);
    EXPECT_NEAR(u->scale, s->unit, 1e-12 * s->unit);
    EXPECT_TRUE(names_code(*u, s->out_of_range));
    EXPECT_TRUE(names_code(*u, s->unavailable));
    ++checked;
  }
  EXPECT_GE(checked, 16);
}

}  // namespace
