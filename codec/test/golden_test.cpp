// The interop vectors of ../shared/interop (encoded by other encoders): the
// values SOURCES.md lists, byte-identical re-encoding, truncation and bit flips.
#include <gtest/gtest.h>

#include "cpm/codec.hpp"
#include "cpm/testkit/asn1c_oracle.hpp"
#include "cpm/testkit/files.hpp"
#include "cpm/xer.hpp"

using namespace cpm;
using cpm::testkit::interop;

namespace {

const char* kVectors[] = {"vanetza_cpm_v1_plain.uper",       "vanetza_cpm_v1_one_object.uper",
                          "erlang-checked-v1-2objects.uper", "erlang-checked-v2-3containers.uper",
                          "tshark-checked-v1-empty.uper",    "tshark-checked-v2-vehicle.uper"};

const v1::CPM& as_v1(const DecodeResult& r) { return std::get<v1::CPM>(*r.message); }
const v2::CollectivePerceptionMessage& as_v2(const DecodeResult& r) {
  return std::get<v2::CollectivePerceptionMessage>(*r.message);
}

}  // namespace

TEST(Golden, VanetzaPlainValues) {
  auto r = decode(interop("vanetza_cpm_v1_plain.uper"));
  ASSERT_TRUE(r) << r.error->to_string();
  auto& m = as_v1(r);
  EXPECT_EQ(m.header.protocolVersion, 1);
  EXPECT_EQ(m.header.messageID, 255);
  EXPECT_EQ(m.header.stationID, 1337);
  EXPECT_EQ(m.cpm.generationDeltaTime, 42);
  auto& mc = m.cpm.cpmParameters.managementContainer;
  EXPECT_EQ(mc.stationType, 1);
  EXPECT_EQ(mc.referencePosition.latitude, 480000000);
  EXPECT_EQ(mc.referencePosition.longitude, 110000000);
  EXPECT_EQ(mc.referencePosition.positionConfidenceEllipse.semiMajorConfidence, 500);
  EXPECT_EQ(mc.referencePosition.positionConfidenceEllipse.semiMinorConfidence, 250);
  EXPECT_EQ(mc.referencePosition.positionConfidenceEllipse.semiMajorOrientation, 900);
  EXPECT_EQ(mc.referencePosition.altitude.altitudeValue, 800001);
  EXPECT_EQ(mc.referencePosition.altitude.altitudeConfidence, v1::AltitudeConfidence::unavailable);
  EXPECT_EQ(m.cpm.cpmParameters.numberOfPerceivedObjects, 3);
  EXPECT_FALSE(m.cpm.cpmParameters.perceivedObjectContainer);
}

TEST(Golden, VanetzaOneObjectValues) {
  auto r = decode(interop("vanetza_cpm_v1_one_object.uper"));
  ASSERT_TRUE(r) << r.error->to_string();
  auto& poc = as_v1(r).cpm.cpmParameters.perceivedObjectContainer;
  ASSERT_TRUE(poc);
  ASSERT_EQ(poc->size(), 1u);
  auto& o = (*poc)[0];
  EXPECT_EQ(o.objectID, 12);
  EXPECT_EQ(o.timeOfMeasurement, 300);
  EXPECT_EQ(o.objectAge, 500);
  EXPECT_EQ(o.objectConfidence, 20);
  EXPECT_EQ(o.xDistance.value, 50000);
  EXPECT_EQ(o.xDistance.confidence, 100);
  EXPECT_EQ(o.yDistance.value, 25000);
  EXPECT_EQ(o.yDistance.confidence, 50);
  EXPECT_FALSE(o.zDistance);
  EXPECT_EQ(o.xSpeed.value, 15);
  EXPECT_EQ(o.xSpeed.confidence, 127);
  EXPECT_EQ(o.ySpeed.value, 30);
  EXPECT_EQ(o.ySpeed.confidence, 127);
}

TEST(Golden, TsharkV1EmptyValues) {
  auto r = decode(interop("tshark-checked-v1-empty.uper"));
  ASSERT_TRUE(r) << r.error->to_string();
  auto& m = as_v1(r);
  EXPECT_EQ(m.header.messageID, 14);
  EXPECT_EQ(m.header.stationID, 12345);
  EXPECT_EQ(m.cpm.cpmParameters.managementContainer.stationType, 5);
  EXPECT_EQ(m.cpm.cpmParameters.managementContainer.referencePosition.latitude, 481234567);
  EXPECT_EQ(m.cpm.cpmParameters.numberOfPerceivedObjects, 0);
  EXPECT_TRUE(r.warnings.empty());
}

TEST(Golden, TsharkV2VehicleValues) {
  auto r = decode(interop("tshark-checked-v2-vehicle.uper"));
  ASSERT_TRUE(r) << r.error->to_string();
  auto& m = as_v2(r);
  EXPECT_EQ(m.header.protocolVersion, 2);
  EXPECT_EQ(m.header.messageId, 14);
  EXPECT_EQ(m.header.stationId, 12345);
  ASSERT_EQ(m.payload.cpmContainers.size(), 2u);
  EXPECT_EQ(m.payload.cpmContainers[0].containerId, 1);
  EXPECT_TRUE(std::holds_alternative<v2::OriginatingVehicleContainer>(m.payload.cpmContainers[0].containerData));
  EXPECT_EQ(m.payload.cpmContainers[1].containerId, 5);
  auto& poc = std::get<v2::PerceivedObjectContainer>(m.payload.cpmContainers[1].containerData);
  EXPECT_TRUE(poc.perceivedObjects.empty());
  EXPECT_EQ(r.cpm_containers_length, CpmContainersLength::WithoutExtensionBit);
}

TEST(Golden, ErlangV2ThreeContainers) {
  auto r = decode(interop("erlang-checked-v2-3containers.uper"));
  ASSERT_TRUE(r) << r.error->to_string();
  EXPECT_EQ(as_v2(r).payload.cpmContainers.size(), 3u);
  EXPECT_EQ(r.cpm_containers_length, CpmContainersLength::WithoutExtensionBit);
}

TEST(Golden, ErlangV1TwoObjects) {
  auto r = decode(interop("erlang-checked-v1-2objects.uper"));
  ASSERT_TRUE(r) << r.error->to_string();
  auto& p = as_v1(r).cpm.cpmParameters;
  ASSERT_TRUE(p.stationDataContainer);
  EXPECT_TRUE(std::holds_alternative<v1::OriginatingVehicleContainer>(*p.stationDataContainer));
  ASSERT_TRUE(p.sensorInformationContainer);
  EXPECT_EQ(p.sensorInformationContainer->size(), 2u);
  ASSERT_TRUE(p.perceivedObjectContainer);
  EXPECT_EQ(p.perceivedObjectContainer->size(), 2u);
}

TEST(Golden, EveryVectorReencodesByteIdentically) {
  for (const char* name : kVectors) {
    SCOPED_TRACE(name);
    Bytes in = interop(name);
    auto r = decode(in);
    ASSERT_TRUE(r) << r.error->to_string();
    EncodeOptions eo;
    if (r.cpm_containers_length) eo.cpm_containers_length = *r.cpm_containers_length;
    auto e = encode(*r.message, eo);
    ASSERT_TRUE(e) << e.error->to_string();
    EXPECT_EQ(cpm::testkit::hex(*e.bytes), cpm::testkit::hex(in));
  }
}

TEST(Golden, MessageId255IsAWarningAndAnErrorWhenStrict) {
  Bytes in = interop("vanetza_cpm_v1_plain.uper");
  auto r = decode(in);
  ASSERT_TRUE(r);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_EQ(r.warnings[0].path, "header.messageID");
  EXPECT_EQ(r.warnings[0].code, Code::SemanticRule);
  auto s = decode(in, DecodeOptions{.strict = true});
  ASSERT_FALSE(s);
  EXPECT_EQ(s.error->path, "header.messageID");
  EXPECT_EQ(s.error->severity, Severity::Error);
}

TEST(Golden, V2VectorsDecodeInBothCpmContainersForms) {
  for (const char* name : {"erlang-checked-v2-3containers.uper", "tshark-checked-v2-vehicle.uper"}) {
    SCOPED_TRACE(name);
    auto r = decode(interop(name));
    ASSERT_TRUE(r);
    auto with = encode(*r.message, EncodeOptions{.cpm_containers_length = CpmContainersLength::WithExtensionBit});
    ASSERT_TRUE(with);
    EXPECT_NE(*with.bytes, interop(name));
    auto back = decode(*with.bytes);
    ASSERT_TRUE(back) << back.error->to_string();
    EXPECT_EQ(back.cpm_containers_length, CpmContainersLength::WithExtensionBit);
    EXPECT_EQ(*back.message, *r.message);
    // Forcing the wrong form fails cleanly.
    auto wrong = decode(*with.bytes, DecodeOptions{.cpm_containers_length = CpmContainersLength::WithoutExtensionBit});
    if (wrong) EXPECT_NE(*wrong.message, *r.message);
  }
}

TEST(Golden, EveryTruncationIsAnError) {
  for (const char* name : kVectors) {
    Bytes in = interop(name);
    for (std::size_t n = 0; n < in.size(); ++n) {
      SCOPED_TRACE(std::string(name) + " cut to " + std::to_string(n));
      auto r = decode(std::span(in.data(), n));
      ASSERT_FALSE(r);
      EXPECT_FALSE(r.error->message.empty());
    }
  }
}

TEST(Golden, TrailingOctetIsAnError) {
  Bytes in = interop("tshark-checked-v1-empty.uper");
  in.push_back(0);
  auto r = decode(in);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error->code, Code::TrailingData);
}

TEST(Golden, SingleBitFlipsNeverCrashAndStayConsistent) {
  std::size_t decoded = 0, rejected = 0;
  for (const char* name : kVectors) {
    Bytes in = interop(name);
    for (std::size_t bit = 0; bit < in.size() * 8; ++bit) {
      Bytes b = in;
      b[bit / 8] ^= static_cast<std::uint8_t>(0x80 >> (bit % 8));
      auto r = decode(b);
      if (!r) {
        ++rejected;
        EXPECT_FALSE(r.error->to_string().empty());
        continue;
      }
      ++decoded;
      // Whatever decodes re-encodes, and decodes again to the same value.
      EncodeOptions eo;
      if (r.cpm_containers_length) eo.cpm_containers_length = *r.cpm_containers_length;
      auto e = encode(*r.message, eo);
      ASSERT_TRUE(e) << name << " bit " << bit << ": " << e.error->to_string();
      auto again = decode(*e.bytes, DecodeOptions{.cpm_containers_length = r.cpm_containers_length});
      ASSERT_TRUE(again) << name << " bit " << bit << ": " << again.error->to_string();
      EXPECT_EQ(*again.message, *r.message) << name << " bit " << bit;
      bool canonical =
          std::none_of(r.warnings.begin(), r.warnings.end(), [](auto& w) { return w.code == Code::NonCanonical; });
      if (canonical) EXPECT_EQ(*e.bytes, b) << name << " bit " << bit;
    }
  }
  EXPECT_GT(decoded, 0u);
  EXPECT_GT(rejected, 0u);
}

TEST(Golden, XerOfV1VectorsMatchesAsn1c) {
  for (const char* name : {"vanetza_cpm_v1_plain.uper", "vanetza_cpm_v1_one_object.uper",
                           "erlang-checked-v1-2objects.uper", "tshark-checked-v1-empty.uper"}) {
    SCOPED_TRACE(name);
    auto r = decode(interop(name));
    ASSERT_TRUE(r);
    auto theirs = cpm::testkit::Asn1cOracle::get(1).xer(interop(name));
    ASSERT_TRUE(theirs);
    EXPECT_EQ(to_xer(*r.message), *theirs);
  }
}

TEST(Golden, XerPrintsV2ContainersAsTheirDecodedValue) {
  auto r = decode(interop("tshark-checked-v2-vehicle.uper"));
  ASSERT_TRUE(r);
  std::string x = to_xer(*r.message);
  EXPECT_NE(x.find("<containerData>\n                    <OriginatingVehicleContainer>"), std::string::npos) << x;
  EXPECT_NE(x.find("<PerceivedObjectContainer>"), std::string::npos) << x;
  EXPECT_NE(x.find("<stationId>12345</stationId>"), std::string::npos) << x;
}
