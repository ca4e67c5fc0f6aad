// X.697 JER: identities in both directions, the mapping of each ASN.1 kind,
// and errors that name the JSON member.
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <nlohmann/json.hpp>
#include <random>

#include "cpm/codec.hpp"
#include "cpm/jer.hpp"
#include "cpm/testkit/asn1c_oracle.hpp"
#include "cpm/testkit/bench_scene.hpp"
#include "cpm/testkit/files.hpp"
#include "cpm/testkit/random_message.hpp"

using namespace cpm;
using nlohmann::json;

namespace {

const char* kVectors[] = {"vanetza_cpm_v1_plain.uper",       "vanetza_cpm_v1_one_object.uper",
                          "erlang-checked-v1-2objects.uper", "erlang-checked-v2-3containers.uper",
                          "tshark-checked-v1-empty.uper",    "tshark-checked-v2-vehicle.uper"};

Message decoded(const char* name) {
  auto d = decode(testkit::interop(name));
  EXPECT_TRUE(d) << name;
  return *d.message;
}

// Error of from_jer on `j` after `edit`.
Diagnostic jer_error(const char* vector, const std::function<void(json&)>& edit) {
  json j = json::parse(to_jer(decoded(vector)));
  edit(j);
  auto r = from_jer_json(j);
  EXPECT_FALSE(r) << j.dump();
  return r.error.value_or(Diagnostic{});
}

}  // namespace

TEST(Jer, EveryInteropVectorSurvivesJerAndReencodesToTheSameBytes) {
  for (auto* name : kVectors) {
    Bytes bytes = testkit::interop(name);
    auto d = decode(bytes);
    ASSERT_TRUE(d) << name;
    std::string text = to_jer(*d.message);
    auto back = from_jer(text);
    ASSERT_TRUE(back) << name << ": " << back.error->to_string();
    EXPECT_EQ(*back.message, *d.message) << name;
    auto e = encode(*back.message, EncodeOptions{.cpm_containers_length = d.cpm_containers_length.value_or(
                                                     CpmContainersLength::WithoutExtensionBit)});
    ASSERT_TRUE(e) << name;
    EXPECT_EQ(testkit::hex(*e.bytes), testkit::hex(bytes)) << name;
    EXPECT_EQ(to_jer(*back.message), text) << name;
  }
}

TEST(Jer, ValuesFollowX697) {
  // SOURCES.md: stationID 1337, latitude 480000000, altitudeConfidence unavailable.
  json j = json::parse(to_jer(decoded("vanetza_cpm_v1_plain.uper")));
  EXPECT_EQ(j["header"]["protocolVersion"], 1);
  EXPECT_EQ(j["header"]["messageID"], 255);
  EXPECT_EQ(j["header"]["stationID"], 1337);
  auto& mgmt = j["cpm"]["cpmParameters"]["managementContainer"];
  EXPECT_EQ(mgmt["referencePosition"]["latitude"], 480000000);
  EXPECT_EQ(mgmt["referencePosition"]["altitude"]["altitudeConfidence"], "unavailable");  // ENUMERATED: the name
  EXPECT_EQ(j["cpm"]["generationDeltaTime"], 42);
  // Open type: the inner value itself, not a wrapper or hex.
  json v2 = json::parse(to_jer(decoded("tshark-checked-v2-vehicle.uper")));
  auto& c = v2["payload"]["cpmContainers"];
  ASSERT_TRUE(c.is_array());
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[0]["containerId"], 1);
  EXPECT_TRUE(c[0]["containerData"].contains("orientationAngle")) << c[0].dump();
  EXPECT_EQ(c[1]["containerId"], 5);
  EXPECT_TRUE(c[1]["containerData"].contains("numberOfPerceivedObjects")) << c[1].dump();
}

TEST(Jer, DefaultMembersGivenExplicitlyAreTakenAsDefault) {
  // X.697 lets a sender include a DEFAULT member; the canonical UPER must not change.
  // v1 PerceivedObject.objectRefPoint is ObjectRefPoint DEFAULT 0.
  Bytes bytes = testkit::interop("vanetza_cpm_v1_one_object.uper");
  json j = json::parse(to_jer(*decode(bytes).message));
  auto& obj = j["cpm"]["cpmParameters"]["perceivedObjectContainer"][0];
  ASSERT_FALSE(obj.contains("objectRefPoint"));
  obj["objectRefPoint"] = 0;
  auto r = from_jer_json(j);
  ASSERT_TRUE(r);
  EXPECT_EQ(testkit::hex(*encode(*r.message).bytes), testkit::hex(bytes));
  obj["objectRefPoint"] = 3;  // a non-default value is kept
  r = from_jer_json(j);
  ASSERT_TRUE(r);
  EXPECT_NE(testkit::hex(*encode(*r.message).bytes), testkit::hex(bytes));
}

TEST(Jer, MalformedJsonIsAnErrorWithItsPosition) {
  auto r = from_jer(std::string_view(R"({"header": {"protocolVersion": 1,})"));
  ASSERT_FALSE(r);
  EXPECT_NE(r.error->message.find("malformed JSON"), std::string::npos) << r.error->message;
  EXPECT_NE(r.error->message.find("column"), std::string::npos) << r.error->message;
}

TEST(Jer, ErrorsNameTheMember) {
  auto e = jer_error("erlang-checked-v2-3containers.uper",
                     [](json& j) { j["payload"]["cpmContainers"][0]["containerData"]["foo"] = 1; });
  EXPECT_EQ(e.path, "payload.cpmContainers[0].containerData");
  EXPECT_NE(e.message.find("unknown member \"foo\""), std::string::npos) << e.message;

  e = jer_error("vanetza_cpm_v1_one_object.uper",
                [](json& j) { j["cpm"]["cpmParameters"]["perceivedObjectContainer"][0]["objectID"] = 256; });
  EXPECT_EQ(e.path, "cpm.cpmParameters.perceivedObjectContainer[0].objectID");
  EXPECT_EQ(e.code, Code::ConstraintViolation);
  EXPECT_NE(e.message.find("256 outside (0..255)"), std::string::npos) << e.message;

  e = jer_error("vanetza_cpm_v1_one_object.uper", [](json& j) {
    j["cpm"]["cpmParameters"]["perceivedObjectContainer"][0]["xDistance"]["value"] = "50000";
  });
  EXPECT_EQ(e.path, "cpm.cpmParameters.perceivedObjectContainer[0].xDistance.value");
  EXPECT_NE(e.message.find("expected an integer, got a string"), std::string::npos) << e.message;

  e = jer_error("vanetza_cpm_v1_plain.uper", [](json& j) {
    j["cpm"]["cpmParameters"]["managementContainer"]["referencePosition"]["altitude"]["altitudeConfidence"] = "high";
  });
  EXPECT_EQ(e.path, "cpm.cpmParameters.managementContainer.referencePosition.altitude.altitudeConfidence");
  EXPECT_NE(e.message.find("\"high\" is not one of"), std::string::npos) << e.message;

  e = jer_error("vanetza_cpm_v1_plain.uper", [](json& j) { j["cpm"].erase("generationDeltaTime"); });
  EXPECT_EQ(e.path, "cpm.generationDeltaTime");
  EXPECT_NE(e.message.find("required member missing"), std::string::npos);

  e = jer_error("erlang-checked-v2-3containers.uper",
                [](json& j) { j["payload"]["cpmContainers"][0]["containerId"] = 9; });
  EXPECT_EQ(e.path, "payload.cpmContainers[0].containerData");
  EXPECT_EQ(e.code, Code::MismatchedOpenType);

  e = jer_error("vanetza_cpm_v1_plain.uper", [](json& j) { j["header"]["protocolVersion"] = 3; });
  EXPECT_EQ(e.code, Code::UnsupportedVersion);
  EXPECT_EQ(e.path, "header.protocolVersion");

  e = jer_error("vanetza_cpm_v1_plain.uper", [](json& j) { j["header"]["stationID"] = 1.5; });
  EXPECT_EQ(e.path, "header.stationID");
  EXPECT_NE(e.message.find("non-integer"), std::string::npos);
}

TEST(Jer, StrictRefusesSemanticWarnings) {
  // messageID 255 is valid ASN.1 but not a CPM: a warning, an error with strict.
  std::string text = to_jer(decoded("vanetza_cpm_v1_plain.uper"));
  auto lax = from_jer(text);
  ASSERT_TRUE(lax);
  ASSERT_FALSE(lax.warnings.empty());
  EXPECT_EQ(lax.warnings[0].path, "header.messageID");
  auto strict = from_jer(text, DecodeOptions{.strict = true});
  ASSERT_FALSE(strict);
  EXPECT_EQ(strict.error->path, "header.messageID");
}

namespace {
Message gen(int version) {
  auto seed = *rc::gen::arbitrary<std::uint64_t>();
  std::mt19937_64 rng(seed);
  return testkit::random_message(rng, version);
}
void message_json_message(int version) {
  Message m = gen(version);
  std::string text = to_jer(m);
  auto r = from_jer(text);
  if (!r) RC_FAIL(r.error->to_string() + " in " + text);
  RC_ASSERT(*r.message == m);
  // JSON -> message -> JSON: the text is reproduced exactly (our writer is canonical).
  RC_ASSERT(to_jer(*r.message) == text);
  // and it is well-formed JSON that a generic parser reads back to the same tree
  RC_ASSERT(json::parse(text).dump() == json::parse(to_jer(*r.message)).dump());
}
}  // namespace

RC_GTEST_PROP(JerProperties, V1MessageJsonMessageIsIdentity, ()) { message_json_message(1); }
RC_GTEST_PROP(JerProperties, V2MessageJsonMessageIsIdentity, ()) { message_json_message(2); }

// CPMs of 128 objects as another implementation encodes them: asn1c re-encodes
// the benchmark scene (its own encoder writes the bytes), and JER carries every
// value back to the same bytes.
TEST(Jer, Asn1cEncoded128ObjectCpmsSurviveJer) {
  for (int version : {1, 2}) {
    SCOPED_TRACE(version);
    const auto form = CpmContainersLength::WithExtensionBit;  // the oracle's v2 schema is patched that way
    auto ours = encode(cpm::testkit::bench::make_message(version, 128), EncodeOptions{.cpm_containers_length = form});
    ASSERT_TRUE(ours);
    auto theirs = testkit::Asn1cOracle::get(version).reencode(*ours.bytes);
    ASSERT_TRUE(theirs.has_value());
    auto d = decode(*theirs, DecodeOptions{.cpm_containers_length = form});
    ASSERT_TRUE(d) << d.error->to_string();
    json j = json::parse(to_jer(*d.message));
    const json& objects = version == 1 ? j["cpm"]["cpmParameters"]["perceivedObjectContainer"]
                                       : j["payload"]["cpmContainers"][2]["containerData"]["perceivedObjects"];
    ASSERT_EQ(objects.size(), 128u);
    auto back = from_jer_json(j);
    ASSERT_TRUE(back) << back.error->to_string();
    EXPECT_EQ(*back.message, *d.message);
    auto e = encode(*back.message, EncodeOptions{.cpm_containers_length = form});
    ASSERT_TRUE(e);
    EXPECT_EQ(testkit::hex(*e.bytes), testkit::hex(*theirs));
  }
}
