// decode_lenient (cpm-dump --lenient): reading past constraint violations whose
// bits still fix the value, stopping only where the structure is lost, and the
// JER and text that show such a reading.
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <random>

#include "cpm/codec.hpp"
#include "cpm/jer.hpp"
#include "cpm/testkit/messages.hpp"
#include "cpm/testkit/random_message.hpp"
#include "cpm/testkit/unchecked.hpp"
#include "cpm/text.hpp"

using namespace cpm;

namespace {

using testkit::v2_object;
using testkit::v2_station;

// A v2 message with one perceived object whose classification confidence is `confidence`.
v2::CollectivePerceptionMessage with_confidence(std::int64_t confidence) {
  auto m = v2_station();
  auto o = v2_object(7);
  o.classification = v2::ObjectClassDescription{{v2::ObjectClass{std::in_place_index<0>, 5}, confidence}};
  m.payload.cpmContainers.push_back({5, v2::PerceivedObjectContainer{1, {o}, {}}});
  return m;
}

Bytes unchecked(const Message& m, Cdd cdd = Cdd::V2_1_1) {
  auto e = testkit::encode_unchecked(m, EncodeOptions{.cdd = cdd});
  EXPECT_TRUE(e.bytes.has_value()) << (e.error ? e.error->to_string() : "");
  return e.bytes.value_or(Bytes{});
}

const char* kConfidencePath = "payload.cpmContainers[0].containerData.perceivedObjects[0].classification[0].confidence";

}  // namespace

// A member of a flat SEQUENCE (VelocityComponent: value, confidence; read with one load)
// outside its constraint: read member by member, the same diagnostic as any other.
TEST(Lenient, OutOfRangeMemberOfFlatSequenceIsKeptWithPathBitAndRule) {
  auto m = v2_station();
  auto o = v2_object(7);
  o.velocity = v2::VelocityCartesian{{-300, 128}, {16383, 127}, v2::VelocityComponent{-16383, 1}};
  m.payload.cpmContainers.push_back({5, v2::PerceivedObjectContainer{1, {o}, {}}});
  auto bytes = unchecked(m);
  const std::string path = "payload.cpmContainers[0].containerData.perceivedObjects[0].velocity.cartesianVelocity";
  auto strict = decode(bytes, DecodeOptions{.cdd = Cdd::V2_1_1});
  ASSERT_FALSE(strict);
  EXPECT_EQ(strict.error->path, path + ".xVelocity.confidence");
  EXPECT_EQ(strict.error->message, "value 128 outside (1..127)");
  auto l = decode_lenient(bytes);
  ASSERT_TRUE(l.message);
  ASSERT_EQ(l.violations.size(), 1u);
  EXPECT_EQ(l.violations[0].path, path + ".xVelocity.confidence");
  EXPECT_EQ(l.violations[0].bit_offset, strict.error->bit_offset);
  EXPECT_EQ(*l.message, Message{m});  // the members around it read as well
  // In range, the same bits one apart: the flat read's edges.
  o.velocity = v2::VelocityCartesian{{-300, 127}, {16383, 127}, v2::VelocityComponent{-16383, 1}};
  auto ok = v2_station();
  ok.payload.cpmContainers.push_back({5, v2::PerceivedObjectContainer{1, {o}, {}}});
  auto good = decode(encode(Message{ok}).bytes.value(), DecodeOptions{.cdd = Cdd::V2_1_1});
  ASSERT_TRUE(good) << good.error->to_string();
  EXPECT_EQ(*good.message, Message{ok});
}

TEST(Lenient, ValidMessageReadsAsDecodeReadsIt) {
  auto bytes = encode(Message{with_confidence(60)}).bytes.value();
  auto d = decode(bytes);
  auto l = decode_lenient(bytes);
  ASSERT_TRUE(l.valid());
  EXPECT_EQ(*l.message, *d.message);
  EXPECT_EQ(l.cdd, d.cdd);
  EXPECT_EQ(l.cpm_containers_length, d.cpm_containers_length);
  // The lenient JER of a valid message is its JER.
  std::string j;
  append_jer(j, l);
  EXPECT_EQ(j, to_jer(*d.message));
}

TEST(Lenient, OutOfRangeIntegerIsKeptWithPathBitAndRule) {
  auto bytes = unchecked(with_confidence(120));
  auto strict = decode(bytes, DecodeOptions{.cdd = Cdd::V2_1_1});
  ASSERT_FALSE(strict);
  EXPECT_EQ(strict.error->path, kConfidencePath);
  auto l = decode_lenient(bytes);
  ASSERT_TRUE(l.message);
  EXPECT_FALSE(l.stopped);
  ASSERT_EQ(l.violations.size(), 1u);
  const auto& v = l.violations[0];
  EXPECT_EQ(v.path, kConfidencePath);
  EXPECT_EQ(v.rule, "(1..101)");
  EXPECT_EQ(v.bit_offset, strict.error->bit_offset);  // where the value starts
  EXPECT_EQ(v.code, Code::ConstraintViolation);
  auto& m = std::get<v2::CollectivePerceptionMessage>(*l.message);
  auto& po = std::get<v2::PerceivedObjectContainer>(m.payload.cpmContainers[0].containerData);
  EXPECT_EQ(po.perceivedObjects[0].classification->at(0).confidence, 120);
  EXPECT_EQ(*l.message, Message{with_confidence(120)});  // nothing else changed
  // Nothing that breaks a constraint is ever re-encoded.
  EXPECT_FALSE(encode(*l.message));
}

TEST(Lenient, EnumeratedIndexBeyondTheRootIsKept) {
  // VruSubProfilePedestrian (CDD 3.1) has 5 enumerators in 3 bits: indexes 5 to 7 are readable.
  auto m = v2_station();
  auto o = v2_object(3);
  o.classification =
      v2::ObjectClassDescription{{v2::ObjectClass{v2::VruProfileAndSubprofile{
                                      static_cast<v2::VruSubProfilePedestrian>(outside_root_enumerator(7))}},
                                  50}};
  m.payload.cpmContainers.push_back({5, v2::PerceivedObjectContainer{1, {o}, {}}});
  auto bytes = unchecked(m);
  auto l = decode_lenient(bytes, DecodeOptions{.cdd = Cdd::V2_1_1});
  ASSERT_TRUE(l.message);
  ASSERT_FALSE(l.stopped);
  ASSERT_EQ(l.violations.size(), 1u);
  EXPECT_EQ(l.violations[0].rule, "ENUMERATED root (0..4)");
  EXPECT_EQ(*l.message, Message{m});
  std::string j;
  append_jer(j, l);
  EXPECT_NE(j.find("\"pedestrian\":\"_outsideRoot7\""), std::string::npos) << j;
  EXPECT_FALSE(encode(*l.message));
}

TEST(Lenient, JerStaysValidJsonWithTheViolations) {
  auto l = decode_lenient(unchecked(with_confidence(127)));
  std::string j;
  append_jer(j, l);
  auto doc = nlohmann::json::parse(j);
  ASSERT_TRUE(doc.contains("_violations"));
  ASSERT_EQ(doc["_violations"].size(), 1u);
  EXPECT_EQ(doc["_violations"][0]["path"], kConfidencePath);
  EXPECT_EQ(doc["_violations"][0]["rule"], "(1..101)");
  EXPECT_EQ(doc["_violations"][0]["bit"], l.violations[0].bit_offset);
  EXPECT_EQ(
      doc["payload"]["cpmContainers"][0]["containerData"]["perceivedObjects"][0]["classification"][0]["confidence"],
      127);
  // Nothing else but the members of the message.
  EXPECT_FALSE(doc.contains("_stopped"));
}

TEST(Lenient, TextMarksTheViolationOnItsLine) {
  auto l = decode_lenient(unchecked(with_confidence(110)));
  std::string t;
  append_text(t, l);
  auto at = t.find("confidence: 110");
  ASSERT_NE(at, std::string::npos) << t;
  auto eol = t.find('\n', at);
  EXPECT_NE(t.substr(at, eol - at).find("<-- VIOLATION: value 110 outside (1..101)"), std::string::npos) << t;
  EXPECT_EQ(std::count(t.begin(), t.end(), '<'), 1) << t;  // one mark
}

TEST(Lenient, TruncationStopsAndShowsWhatWasRead) {
  auto full = encode(Message{with_confidence(60)}).bytes.value();
  Bytes cut(full.begin(), full.end() - 3);
  auto l = decode_lenient(cut);
  ASSERT_TRUE(l.message);
  ASSERT_TRUE(l.stopped);
  EXPECT_EQ(l.stopped->code, Code::Truncated);
  EXPECT_FALSE(l.valid());
  std::string j;
  append_jer(j, l);
  auto doc = nlohmann::json::parse(j);
  ASSERT_TRUE(doc.contains("_stopped"));
  EXPECT_EQ(doc["_stopped"]["path"], l.stopped->path);
  // What was read before the stop is there: the header and the management container.
  EXPECT_EQ(doc["header"]["stationId"], std::get<v2::CollectivePerceptionMessage>(*l.message).header.stationId);
  EXPECT_TRUE(doc["payload"].contains("managementContainer"));
  std::string t;
  append_text(t, l);
  EXPECT_NE(t.find("<-- reading stopped here: "), std::string::npos) << t;
  // Nothing is printed after the stop.
  EXPECT_EQ(t.find("<-- reading stopped here: "), t.rfind("<--")) << t;
}

TEST(Lenient, TrailingOctetsAreAViolationNotAStop) {
  auto bytes = encode(Message{with_confidence(60)}).bytes.value();
  bytes.push_back(0xAB);
  bytes.push_back(0xCD);
  auto l = decode_lenient(bytes);
  ASSERT_TRUE(l.message);
  EXPECT_FALSE(l.stopped);
  ASSERT_EQ(l.violations.size(), 1u);
  EXPECT_EQ(l.violations[0].code, Code::TrailingData);
}

TEST(Lenient, NothingToReadIsAStopWithoutMessage) {
  auto l = decode_lenient(Bytes{});
  EXPECT_FALSE(l.message);
  ASSERT_TRUE(l.stopped);
  Bytes v3{3, 1, 2};
  auto l3 = decode_lenient(v3);
  EXPECT_FALSE(l3.message);
  ASSERT_TRUE(l3.stopped);
  EXPECT_EQ(l3.stopped->code, Code::UnsupportedVersion);
  std::string j;
  append_jer(j, l3);
  EXPECT_TRUE(nlohmann::json::parse(j).contains("_stopped"));
}

// The CPMs of a faulty sender read back exactly as they were made, with one
// violation per out-of-constraint value, each with a path, bit and rule.
void faulty_sender(int version, Cdd cdd) {
  const auto seed = *rc::gen::arbitrary<std::uint64_t>();
  std::mt19937_64 rng(seed);
  testkit::GenConfig cfg;
  cfg.unknown_extensions = false;
  cfg.violations = 0.03;
  cfg.cdd4 = cdd == Cdd::V2_4_1;
  Message m = testkit::random_message(rng, version, cfg);
  auto e = testkit::encode_unchecked(m, EncodeOptions{.cdd = cdd});
  RC_ASSERT(e.bytes.has_value());
  const DecodeOptions given{.cpm_containers_length = CpmContainersLength::WithoutExtensionBit, .cdd = cdd};
  auto l = decode_lenient(*e.bytes, given);
  if (l.stopped) RC_FAIL("stopped: " + l.stopped->to_string());
  RC_ASSERT(l.message.has_value());
  RC_ASSERT(*l.message == m);
  auto strict = decode(*e.bytes, given);
  RC_ASSERT(strict.message.has_value() == l.violations.empty());
  std::size_t last_bit = 0;
  for (auto& v : l.violations) {
    RC_ASSERT(!v.rule.empty());
    RC_ASSERT(v.bit_offset != Diagnostic::npos);
    if (v.rule != "WITH COMPONENTS") {
      RC_ASSERT(v.bit_offset >= last_bit);  // in the order read
      last_bit = v.bit_offset;
    }
  }
  if (!strict)
    RC_ASSERT(l.violations.front().bit_offset == strict.error->bit_offset ||
              strict.error->code != Code::ConstraintViolation || l.violations.front().rule == "WITH COMPONENTS");
  std::string j;
  append_jer(j, l);
  auto doc = nlohmann::json::parse(j);
  RC_ASSERT(doc.contains("_violations") == !l.violations.empty());
}

RC_GTEST_PROP(Lenient, FaultySenderV1ReadsBackExactly, ()) { faulty_sender(1, Cdd::V2_1_1); }
RC_GTEST_PROP(Lenient, FaultySenderV2Cdd3ReadsBackExactly, ()) { faulty_sender(2, Cdd::V2_1_1); }
RC_GTEST_PROP(Lenient, FaultySenderV2Cdd4ReadsBackExactly, ()) { faulty_sender(2, Cdd::V2_4_1); }

// Any input: lenient reading never throws, and what it prints is valid JSON.
RC_GTEST_PROP(Lenient, ArbitraryBytesGiveValidJson, ()) {
  auto bytes = *rc::gen::container<Bytes>(rc::gen::arbitrary<std::uint8_t>());
  if (!bytes.empty()) bytes[0] = static_cast<std::uint8_t>(1 + bytes[0] % 2);
  auto l = decode_lenient(bytes);
  RC_ASSERT(l.message.has_value() || l.stopped.has_value());
  std::string j, t;
  append_jer(j, l);
  append_text(t, l);
  RC_ASSERT(nlohmann::json::parse(j).is_object());
}
