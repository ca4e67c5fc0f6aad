// Hand-built messages per container: encodings, errors with their field
// paths, the semantic warnings, opaque containers, the cpmContainers split.
#include <gtest/gtest.h>

#include "cpm/codec.hpp"
#include "cpm/testkit/files.hpp"
#include "cpm/testkit/messages.hpp"

using namespace cpm;

namespace {

v1::CPM base_v1() {
  v1::CPM m;
  m.header = {1, 14, 4242};
  m.cpm.generationDeltaTime = 100;
  auto& mc = m.cpm.cpmParameters.managementContainer;
  mc.stationType = 15;
  mc.referencePosition.latitude = 481234567;
  mc.referencePosition.longitude = 115678901;
  mc.referencePosition.positionConfidenceEllipse = {100, 50, 900};
  mc.referencePosition.altitude = {50000, v1::AltitudeConfidence::alt_001_00};
  m.cpm.cpmParameters.numberOfPerceivedObjects = 0;
  return m;
}

v1::PerceivedObject object_v1(std::int64_t id) {
  v1::PerceivedObject o;
  o.objectID = id;
  o.timeOfMeasurement = 10;
  o.xDistance = {1000, 20};
  o.yDistance = {-2000, 30};
  o.xSpeed = {150, 5};
  o.ySpeed = {-50, 5};
  return o;
}

v2::CollectivePerceptionMessage base_v2() {
  v2::CollectivePerceptionMessage m = testkit::v2_station();
  v2::PerceivedObjectContainer poc;
  poc.numberOfPerceivedObjects = 0;
  m.payload.cpmContainers.push_back({5, poc});
  return m;
}

v2::PerceivedObject object_v2(std::int64_t id) { return testkit::v2_object(id); }

v2::PerceivedObjectContainer& objects(v2::CollectivePerceptionMessage& m) {
  return std::get<v2::PerceivedObjectContainer>(m.payload.cpmContainers.back().containerData);
}

bool has_warning(const Diagnostics& ws, const std::string& path) {
  for (auto& w : ws)
    if (w.path == path) return true;
  return false;
}

}  // namespace

TEST(V1, MinimalMessageRoundTrips) {
  auto m = base_v1();
  auto e = encode(m);
  ASSERT_TRUE(e) << e.error->to_string();
  auto d = decode(*e.bytes);
  ASSERT_TRUE(d) << d.error->to_string();
  EXPECT_EQ(std::get<v1::CPM>(*d.message), m);
  EXPECT_TRUE(d.warnings.empty());
}

TEST(V1, OutOfRangeValueNamesTheField) {
  auto m = base_v1();
  m.cpm.cpmParameters.perceivedObjectContainer = {object_v1(1), object_v1(2)};
  m.cpm.cpmParameters.numberOfPerceivedObjects = 2;
  (*m.cpm.cpmParameters.perceivedObjectContainer)[1].xDistance.value = 132768;  // (-132768..132767)
  auto e = encode(m);
  ASSERT_FALSE(e);
  EXPECT_EQ(e.error->code, Code::ConstraintViolation);
  EXPECT_EQ(e.error->path, "cpm.cpmParameters.perceivedObjectContainer[1].xDistance.value");
}

TEST(V1, TooManyObjectsIsASizeError) {
  auto m = base_v1();
  m.cpm.cpmParameters.perceivedObjectContainer.emplace();  // SIZE(1..128, ...) is extensible: 129 encodes
  for (int i = 0; i < 129; ++i) m.cpm.cpmParameters.perceivedObjectContainer->push_back(object_v1(i % 256));
  m.cpm.cpmParameters.numberOfPerceivedObjects = 129;
  auto e = encode(m);
  ASSERT_TRUE(e);
  auto d = decode(*e.bytes);
  ASSERT_TRUE(d);
  // ObjectClassDescription ::= SEQUENCE (SIZE(1..8)) OF ObjectClass is not extensible.
  auto& o = (*m.cpm.cpmParameters.perceivedObjectContainer)[5];
  o.classification.emplace(9, v1::ObjectClass{50, v1::PersonSubclass{1, 90}});
  auto e9 = encode(m);
  ASSERT_FALSE(e9);
  EXPECT_EQ(e9.error->code, Code::ConstraintViolation);
  EXPECT_EQ(e9.error->path, "cpm.cpmParameters.perceivedObjectContainer[5].classification");
}

TEST(V1, FewerObjectsCountedThanListedIsAWarning) {
  auto m = base_v1();
  m.cpm.cpmParameters.perceivedObjectContainer = {object_v1(1), object_v1(2), object_v1(2)};
  m.cpm.cpmParameters.numberOfPerceivedObjects = 2;
  auto e = encode(m);
  ASSERT_TRUE(e) << e.error->to_string();
  EXPECT_TRUE(has_warning(e.warnings, "cpm.cpmParameters.numberOfPerceivedObjects"));
  EXPECT_TRUE(has_warning(e.warnings, "cpm.cpmParameters.perceivedObjectContainer[2].objectID"));
  auto d = decode(*e.bytes);
  ASSERT_TRUE(d);
  EXPECT_TRUE(has_warning(d.warnings, "cpm.cpmParameters.numberOfPerceivedObjects"));
  EXPECT_FALSE(encode(m, EncodeOptions{.strict = true}));
  EXPECT_FALSE(decode(*e.bytes, DecodeOptions{.strict = true}));
}

TEST(V1, ExplicitDefaultIsNonCanonical) {
  auto m = base_v1();
  auto o = object_v1(3);
  o.objectConfidence = 0;  // DEFAULT 0, encoded explicitly
  m.cpm.cpmParameters.perceivedObjectContainer = {o};
  m.cpm.cpmParameters.numberOfPerceivedObjects = 1;
  auto e = encode(m);
  ASSERT_TRUE(e);
  auto d = decode(*e.bytes);
  ASSERT_TRUE(d);
  ASSERT_EQ(d.warnings.size(), 1u);
  EXPECT_EQ(d.warnings[0].code, Code::NonCanonical);
  EXPECT_EQ(d.warnings[0].path, "cpm.cpmParameters.perceivedObjectContainer[0].objectConfidence");
}

TEST(V1, LatLonOffsetPointBreaksWithComponents) {
  auto m = base_v1();
  v1::AreaPolygon poly;
  for (int i = 0; i < 3; ++i) poly.polyPointList.push_back({v1::NodeOffsetPointXY_node_XY1{i, i}, std::nullopt});
  poly.polyPointList[2].nodeOffsetPointxy = v1::NodeOffsetPointXY_node_LatLon{10, 20};
  v1::SensorInformation s;
  s.sensorID = 1;
  s.type = 2;
  s.detectionArea = poly;
  m.cpm.cpmParameters.sensorInformationContainer = {s};
  auto e = encode(m);
  ASSERT_FALSE(e);
  EXPECT_EQ(e.error->path,
            "cpm.cpmParameters.sensorInformationContainer[0].detectionArea.stationarySensorPolygon.polyPointList[2]."
            "nodeOffsetPointxy.node-LatLon");
}

TEST(V1, WrongProtocolVersionIsRefused) {
  auto m = base_v1();
  m.header.protocolVersion = 2;
  auto e = encode(m);
  ASSERT_FALSE(e);
  EXPECT_EQ(e.error->path, "header.protocolVersion");
}

TEST(Decode, UnknownProtocolVersion) {
  Bytes b = {3, 14, 0, 0, 0, 1, 0, 0};
  auto d = decode(b);
  ASSERT_FALSE(d);
  EXPECT_EQ(d.error->code, Code::UnsupportedVersion);
  EXPECT_EQ(d.error->path, "header.protocolVersion");
}

TEST(Decode, OutOfRangeBitsAreAConstraintError) {
  auto m = base_v1();
  auto e = encode(m);
  ASSERT_TRUE(e);
  // longitude (-1800000000..1800000001) sits after header (48 bits), generationDeltaTime (16),
  // the CpmParameters extension bit + 4 presence bits, stationType (8), the management
  // container's extension/presence bits (2) and latitude (31): set all its 32 bits.
  Bytes b = *e.bytes;
  std::size_t start = 48 + 16 + 1 + 4 + 1 + 1 + 8 + 31;
  for (std::size_t i = start; i < start + 32; ++i) b[i / 8] |= static_cast<std::uint8_t>(0x80 >> (i % 8));
  auto d = decode(b);
  ASSERT_FALSE(d);
  EXPECT_EQ(d.error->code, Code::ConstraintViolation);
  EXPECT_EQ(d.error->path, "cpm.cpmParameters.managementContainer.referencePosition.longitude");
}

TEST(V2, MinimalMessageRoundTripsInBothForms) {
  auto m = base_v2();
  objects(m).perceivedObjects = {object_v2(1), object_v2(2)};
  objects(m).numberOfPerceivedObjects = 2;
  for (auto form : {CpmContainersLength::WithoutExtensionBit, CpmContainersLength::WithExtensionBit}) {
    auto e = encode(m, EncodeOptions{.cpm_containers_length = form});
    ASSERT_TRUE(e) << e.error->to_string();
    auto d = decode(*e.bytes);
    ASSERT_TRUE(d) << d.error->to_string();
    EXPECT_EQ(d.cpm_containers_length, form);
    EXPECT_EQ(std::get<v2::CollectivePerceptionMessage>(*d.message), m);
    EXPECT_TRUE(d.warnings.empty());
  }
}

TEST(V2, ContainerIdMustMatchContent) {
  auto m = base_v2();
  m.payload.cpmContainers[0].containerId = 3;
  auto e = encode(m);
  ASSERT_FALSE(e);
  EXPECT_EQ(e.error->code, Code::MismatchedOpenType);
  EXPECT_EQ(e.error->path, "payload.cpmContainers[0].containerData");
}

TEST(V2, UnknownContainerSurvivesAsOpaqueBytes) {
  auto m = base_v2();
  m.payload.cpmContainers.push_back({9, OpaqueValue{{0xde, 0xad, 0xbe, 0xef}}});
  auto e = encode(m);
  ASSERT_TRUE(e) << e.error->to_string();
  auto d = decode(*e.bytes);
  ASSERT_TRUE(d);
  auto& back = std::get<v2::CollectivePerceptionMessage>(*d.message);
  ASSERT_EQ(back.payload.cpmContainers.size(), 2u);
  EXPECT_EQ(std::get<OpaqueValue>(back.payload.cpmContainers[1].containerData).bytes, (Bytes{0xde, 0xad, 0xbe, 0xef}));
  EXPECT_EQ(*encode(back).bytes, *e.bytes);
}

TEST(V2, ObjectIdIsRequiredInTheObjectContainer) {
  auto m = base_v2();
  objects(m).perceivedObjects = {object_v2(1), object_v2(2)};
  objects(m).perceivedObjects[1].objectId.reset();
  objects(m).numberOfPerceivedObjects = 2;
  auto e = encode(m);
  ASSERT_FALSE(e);
  EXPECT_EQ(e.error->path, "payload.cpmContainers[0].containerData.perceivedObjects[1].objectId");
}

TEST(V2, SemanticWarnings) {
  auto m = base_v2();
  objects(m).perceivedObjects = {object_v2(7), object_v2(7)};
  objects(m).numberOfPerceivedObjects = 1;
  v2::OriginatingVehicleContainer ovc;
  ovc.orientationAngle = {900, 10};
  m.payload.cpmContainers.insert(m.payload.cpmContainers.begin(), {1, ovc});
  m.payload.cpmContainers.insert(m.payload.cpmContainers.begin(), {2, v2::OriginatingRsuContainer{}});
  m.payload.cpmContainers.push_back({5, v2::PerceivedObjectContainer{}});
  m.header.messageId = 2;
  auto e = encode(m);
  ASSERT_TRUE(e) << e.error->to_string();
  auto d = decode(*e.bytes);
  ASSERT_TRUE(d);
  EXPECT_TRUE(has_warning(d.warnings, "header.messageId"));
  EXPECT_TRUE(has_warning(d.warnings, "payload.cpmContainers"));
  EXPECT_TRUE(has_warning(d.warnings, "payload.cpmContainers[3].containerId"));
  EXPECT_TRUE(has_warning(d.warnings, "payload.cpmContainers[2].containerData.numberOfPerceivedObjects"));
  EXPECT_TRUE(has_warning(d.warnings, "payload.cpmContainers[2].containerData.perceivedObjects[1].objectId"));
}

TEST(V2, InnerDecodeErrorNamesThePathThroughTheOpenType) {
  auto m = base_v2();
  objects(m).perceivedObjects = {object_v2(1)};
  objects(m).numberOfPerceivedObjects = 1;
  auto e = encode(m);
  ASSERT_TRUE(e);
  Bytes b = *e.bytes;
  b.pop_back();  // the open type's length now claims more than is there
  auto d = decode(b);
  ASSERT_FALSE(d);
  EXPECT_EQ(d.error->code, Code::Truncated);
  EXPECT_NE(d.error->path.find("payload.cpmContainers[0]"), std::string::npos) << d.error->path;
}
