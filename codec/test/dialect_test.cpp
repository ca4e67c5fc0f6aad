// CPM v2's two CDD dialects (CDD-EDITIONS.md): CDD 3.1, which TS 103 324
// imports, and CDD 4.x, which vanetza, Artery and Wireshark >= 4.4 compile the
// same modules against. Detection, ambiguity, names, and both asn1c builds as
// oracles.
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <random>
#include <set>

#include "cpm/codec.hpp"
#include "cpm/jer.hpp"
#include "cpm/testkit/asn1c_oracle.hpp"
#include "cpm/testkit/bench_scene.hpp"
#include "cpm/testkit/files.hpp"
#include "cpm/testkit/messages.hpp"
#include "cpm/testkit/random_message.hpp"
#include "cpm/text.hpp"
#include "cpm/v2/schema.hpp"
#include "cpm/view.hpp"
#include "cpm/xer.hpp"

using namespace cpm;

namespace {

using testkit::v2_object;
using testkit::v2_station;

// A message with one sensor whose perception region is the given radial shape.
v2::CollectivePerceptionMessage with_radial(const v2::RadialShape& rs) {
  auto m = v2_station();
  v2::SensorInformation si;
  si.sensorId = 1;
  si.sensorType = 1;
  si.perceptionRegionShape = v2::Shape{rs};
  m.payload.cpmContainers.push_back({3, v2::SensorInformationContainer{si}});
  return m;
}

// One perceived object classified as the given VRU profile.
v2::CollectivePerceptionMessage with_vru(v2::VruProfileAndSubprofile vru, std::int64_t confidence) {
  auto m = v2_station();
  auto o = v2_object(7);
  o.classification = v2::ObjectClassDescription{{v2::ObjectClass{std::move(vru)}, confidence}};
  m.payload.cpmContainers.push_back({5, v2::PerceivedObjectContainer{1, {o}, {}}});
  return m;
}

Bytes encode_in(const Message& m, Cdd cdd) {
  auto e = encode(m, EncodeOptions{.cdd = cdd});
  EXPECT_TRUE(e.bytes.has_value()) << (e.error ? e.error->to_string() : "");
  return e.bytes.value_or(Bytes{});
}

const Diagnostic* find_code(const Diagnostics& ds, Code c) {
  auto it = std::find_if(ds.begin(), ds.end(), [&](auto& d) { return d.code == c; });
  return it == ds.end() ? nullptr : &*it;
}

}  // namespace

// cpm-modelgen derives the differences from the modules; they are the five of CDD-EDITIONS.md.
TEST(Dialects, TheGeneratedSchemaHasTheFiveWireDifferences) {
  std::set<std::string> got(v2::schema::cdd4_wire_differences.begin(), v2::schema::cdd4_wire_differences.end());
  std::set<std::string> want{"VruSubProfilePedestrian", "VruSubProfileMotorcyclist", "VruSubProfileAnimal",
                             "VruSubProfileBicyclist", "LowerTriangularPositiveSemidefiniteMatrixColumns"};
  EXPECT_EQ(got, want);
  EXPECT_STREQ(v2::schema::RadialShape::m2::cdd4_name, "horizontalOpeningAngleStart");
  EXPECT_STREQ(v2::schema::RectangularShape::m0::cdd4_name, "shapeReferencePoint");
}

TEST(Dialects, A4xPedestrianIsReadAs4x) {
  auto m = with_vru(v2::VruSubProfilePedestrian::ordinary_pedestrian, 100);
  Bytes b = encode_in(m, Cdd::V2_4_1);
  auto d = decode(b);
  ASSERT_TRUE(d) << d.error->to_string();
  EXPECT_EQ(d.cdd, CddReading::Cdd4);
  EXPECT_FALSE(d.cdd_ambiguous);
  EXPECT_EQ(std::get<v2::CollectivePerceptionMessage>(*d.message), m);
  // CDD 3.1 reads a 3-bit enumerator where 4.x wrote 4 bits: the confidence becomes out of range.
  auto d3 = decode(b, DecodeOptions{.cdd = Cdd::V2_1_1});
  ASSERT_FALSE(d3);
  EXPECT_NE(d3.error->path.find("perceivedObjects[0].classification[0]"), std::string::npos) << d3.error->to_string();
  // asn1c compiled against each CDD: the 4.x build re-encodes the same bits, the 3.1 build does not.
  Bytes ext =
      encode(m, EncodeOptions{.cpm_containers_length = CpmContainersLength::WithExtensionBit, .cdd = Cdd::V2_4_1})
          .bytes.value();
  EXPECT_EQ(testkit::Asn1cOracle::get(2, Cdd::V2_4_1).reencode(ext), ext);
  // (asn1c's decoder does not check value constraints; its constraint check finds the 114.)
  auto as31 = testkit::Asn1cOracle::get(2, Cdd::V2_1_1).constraint_error(ext);
  EXPECT_TRUE(!as31 || !as31->empty());
}

// 4.x `unavailable` (0000) reads in 3.1 as `unavailable` (000) too, but leaves a non-zero
// padding bit at the end of the container: the canonical reading wins, without ambiguity.
TEST(Dialects, TheCanonicalReadingWins) {
  auto m = with_vru(v2::VruSubProfilePedestrian::unavailable, 100);
  Bytes b = encode_in(m, Cdd::V2_4_1);
  auto d3 = decode(b, DecodeOptions{.cdd = Cdd::V2_1_1});
  ASSERT_TRUE(d3);
  ASSERT_NE(find_code(d3.warnings, Code::NonCanonical), nullptr);
  auto d = decode(b);
  ASSERT_TRUE(d) << d.error->to_string();
  EXPECT_EQ(d.cdd, CddReading::Cdd4);
  EXPECT_FALSE(d.cdd_ambiguous);
  EXPECT_TRUE(d.warnings.empty());
  EXPECT_EQ(std::get<v2::CollectivePerceptionMessage>(*d.message), m);
}

TEST(Dialects, A3_1PedestrianIsReadAs3_1) {
  auto m = with_vru(v2::VruSubProfilePedestrian::road_worker, 90);
  auto d = decode(encode_in(m, Cdd::V2_1_1));
  ASSERT_TRUE(d) << d.error->to_string();
  EXPECT_EQ(d.cdd, CddReading::Cdd3);
  EXPECT_EQ(std::get<v2::CollectivePerceptionMessage>(*d.message), m);
}

// CDD-EDITIONS.md: "a motorcycle with confidence 101 reads as a moped with confidence 51".
TEST(Dialects, AMessageThatDecodesInBothIsAmbiguous) {
  auto m = with_vru(v2::VruSubProfileMotorcyclist::motorcycle, 101);
  Bytes b = encode_in(m, Cdd::V2_4_1);
  auto d = decode(b);
  ASSERT_TRUE(d) << d.error->to_string();
  EXPECT_TRUE(d.cdd_ambiguous);
  EXPECT_EQ(d.cdd, CddReading::Cdd3);
  const Diagnostic* w = find_code(d.warnings, Code::AmbiguousDialect);
  ASSERT_NE(w, nullptr);
  EXPECT_EQ(w->path,
            "payload.cpmContainers[0].containerData.perceivedObjects[0].classification[0].objectClass.vruSubClass."
            "motorcyclist");
  EXPECT_NE(w->message.find("reads moped"), std::string::npos) << w->message;
  EXPECT_NE(w->message.find("reads 2 (motorcycle)"), std::string::npos) << w->message;
  // The result holds the CDD 3.1 reading.
  auto& c = std::get<v2::PerceivedObjectContainer>(
      std::get<v2::CollectivePerceptionMessage>(*d.message).payload.cpmContainers[0].containerData);
  auto& cls = (*c.perceivedObjects[0].classification)[0];
  EXPECT_EQ(std::get<v2::VruSubProfileMotorcyclist>(std::get<v2::VruProfileAndSubprofile>(cls.objectClass)),
            v2::VruSubProfileMotorcyclist::moped);
  EXPECT_EQ(cls.confidence, 51);
  // strict refuses it; a given dialect reads it without a warning.
  auto s = decode(b, DecodeOptions{.strict = true});
  ASSERT_FALSE(s);
  EXPECT_EQ(s.error->code, Code::AmbiguousDialect);
  auto d4 = decode(b, DecodeOptions{.cdd = Cdd::V2_4_1, .strict = true});
  ASSERT_TRUE(d4) << d4.error->to_string();
  EXPECT_EQ(std::get<v2::CollectivePerceptionMessage>(*d4.message), m);
  EXPECT_EQ(find_code(d4.warnings, Code::AmbiguousDialect), nullptr);
}

TEST(Dialects, BicyclistCodesBelow9MeanTheSameInBoth) {
  auto m = with_vru(v2::VruSubProfileBicyclist::pedelec, 80);
  Bytes b3 = encode_in(m, Cdd::V2_1_1);
  EXPECT_EQ(b3, encode_in(m, Cdd::V2_4_1));
  auto d = decode(b3);
  ASSERT_TRUE(d);
  EXPECT_EQ(d.cdd, CddReading::Either);
  EXPECT_TRUE(d.warnings.empty());
}

TEST(Dialects, ACodeOnly4xHasIsAnErrorIn3_1NamingTheField) {
  auto m = with_vru(v2::VruSubProfileBicyclist::roadbike, 80);
  auto e = encode(m);
  ASSERT_FALSE(e);
  EXPECT_EQ(e.error->path,
            "payload.cpmContainers[0].containerData.perceivedObjects[0].classification[0].objectClass.vruSubClass."
            "bicyclistAndLightVruVehicle");
  EXPECT_NE(e.error->message.find("roadbike"), std::string::npos);
  EXPECT_NE(e.error->message.find("CDD 4.x"), std::string::npos);
  // The 4.x roadbike (code 9) is 3.1's `max` (enumerator index 9): same bits, other meaning.
  Bytes b = encode_in(m, Cdd::V2_4_1);
  auto as3 = decode(b, DecodeOptions{.cdd = Cdd::V2_1_1});
  ASSERT_TRUE(as3);
  auto& c = std::get<v2::PerceivedObjectContainer>(
      std::get<v2::CollectivePerceptionMessage>(*as3.message).payload.cpmContainers[0].containerData);
  EXPECT_EQ(std::get<v2::VruSubProfileBicyclist>(
                std::get<v2::VruProfileAndSubprofile>((*c.perceivedObjects[0].classification)[0].objectClass)),
            v2::VruSubProfileBicyclist::max);
  auto d = decode(b);
  EXPECT_TRUE(d.cdd_ambiguous);
  ASSERT_NE(find_code(d.warnings, Code::AmbiguousDialect), nullptr);
  EXPECT_NE(find_code(d.warnings, Code::AmbiguousDialect)->message.find("reads max"), std::string::npos);
}

// The SI view names a sub-profile in whichever dialect it came.
TEST(Dialects, TheViewGivesTheMeaningOfEitherDialect) {
  auto name_of = [](const Bytes& b, Cdd cdd) {
    auto d = decode(b, DecodeOptions{.cdd = cdd});
    EXPECT_TRUE(d);
    return view(*d.message).objects.at(0).classes.at(0).name;
  };
  auto road = with_vru(v2::VruSubProfileBicyclist::roadbike, 80);
  EXPECT_EQ(name_of(encode_in(road, Cdd::V2_4_1), Cdd::V2_4_1), "vru/bicyclistAndLightVruVehicle/roadbike");
  auto max = with_vru(v2::VruSubProfileBicyclist::max, 80);
  EXPECT_EQ(name_of(encode_in(max, Cdd::V2_1_1), Cdd::V2_1_1), "vru/bicyclistAndLightVruVehicle/max");
  auto ped = with_vru(v2::VruSubProfilePedestrian{7}, 80);  // a code only 4.x can hold, without a name
  EXPECT_EQ(name_of(encode_in(ped, Cdd::V2_4_1), Cdd::V2_4_1), "vru/pedestrian/7");
}

TEST(Dialects, CorrelationColumnsGainAnExtensionBitIn4x) {
  auto m = v2_station();
  auto o = v2_object(1);
  v2::LowerTriangularPositiveSemidefiniteMatrix mx;
  mx.componentsIncludedIntheMatrix.set(12, false);
  mx.componentsIncludedIntheMatrix.set(0, true);
  mx.componentsIncludedIntheMatrix.set(1, true);
  mx.matrix = {{10}};
  o.lowerTriangularCorrelationMatrices = v2::LowerTriangularPositiveSemidefiniteMatrices{mx};
  m.payload.cpmContainers.push_back({5, v2::PerceivedObjectContainer{1, {o}, {}}});
  auto b3 = encode(m, EncodeOptions{.cpm_containers_length = CpmContainersLength::WithExtensionBit}).bytes.value();
  auto b4 = encode(m, EncodeOptions{.cpm_containers_length = CpmContainersLength::WithExtensionBit, .cdd = Cdd::V2_4_1})
                .bytes.value();
  EXPECT_NE(b3, b4);
  EXPECT_EQ(testkit::Asn1cOracle::get(2, Cdd::V2_1_1).reencode(b3), b3);
  EXPECT_EQ(testkit::Asn1cOracle::get(2, Cdd::V2_4_1).reencode(b4), b4);
  auto d4 =
      decode(b4, DecodeOptions{.cpm_containers_length = CpmContainersLength::WithExtensionBit, .cdd = Cdd::V2_4_1});
  ASSERT_TRUE(d4);
  EXPECT_EQ(std::get<v2::CollectivePerceptionMessage>(*d4.message), m);
  // One bit more in front of the count: the 3.1 reading of these bytes is complete too (cell -45, not 10).
  auto d = decode(b4, DecodeOptions{.cpm_containers_length = CpmContainersLength::WithExtensionBit});
  ASSERT_TRUE(d);
  EXPECT_TRUE(d.cdd_ambiguous);
  ASSERT_NE(find_code(d.warnings, Code::AmbiguousDialect), nullptr);
  EXPECT_EQ(
      find_code(d.warnings, Code::AmbiguousDialect)->path,
      "payload.cpmContainers[0].containerData.perceivedObjects[0].lowerTriangularCorrelationMatrices[0].matrix[0][0]");
}

TEST(Dialects, NamesFollowTheDialect) {
  v2::RadialShape rs;
  rs.range = 800;
  rs.stationaryHorizontalOpeningAngleStart = 100;
  rs.stationaryHorizontalOpeningAngleEnd = 200;
  auto m = with_radial(rs);
  auto pm = with_vru(v2::VruSubProfilePedestrian::first_responder, 90);
  m.payload.cpmContainers.push_back(pm.payload.cpmContainers[0]);
  std::string j3 = to_jer(m), j4 = to_jer(m, Cdd::V2_4_1);
  EXPECT_NE(j3.find("\"stationaryHorizontalOpeningAngleStart\":100"), std::string::npos);
  EXPECT_NE(j3.find("\"pedestrian\":\"first-responder\""), std::string::npos);
  EXPECT_NE(j4.find("\"horizontalOpeningAngleStart\":100"), std::string::npos);
  EXPECT_NE(j4.find("\"pedestrian\":3"), std::string::npos);
  EXPECT_EQ(j4.find("stationary"), std::string::npos);
  EXPECT_NE(to_xer(m, Cdd::V2_4_1).find("<horizontalOpeningAngleEnd>200</horizontalOpeningAngleEnd>"),
            std::string::npos);
  EXPECT_NE(to_text(m, Cdd::V2_4_1).find("pedestrian = 3  (first-responder)"), std::string::npos);
  // The reader takes either dialect and says which it was.
  for (auto [text, want] : {std::pair{j3, CddReading::Cdd3}, std::pair{j4, CddReading::Cdd4}}) {
    auto r = from_jer(text);
    ASSERT_TRUE(r) << r.error->to_string();
    EXPECT_EQ(r.cdd, want);
    EXPECT_EQ(std::get<v2::CollectivePerceptionMessage>(*r.message), m);
  }
  // Not both in one message.
  std::string mixed = j4;
  mixed.replace(mixed.find("\"pedestrian\":3"), 14, "\"pedestrian\":\"first-responder\"");
  auto r = from_jer(mixed);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error->message.find("mixes the CDD dialects"), std::string::npos) << r.error->to_string();
}

TEST(Dialects, VerticalAnglesComeInPairsIn4x) {
  v2::RadialShape rs;
  rs.range = 800;
  rs.verticalOpeningAngleStart = 10;
  auto m = with_radial(rs);
  auto b = encode(m);
  ASSERT_TRUE(b);
  // No dialect-dependent bits, but valid in 3.1 only.
  auto d = decode(*b.bytes);
  ASSERT_TRUE(d);
  EXPECT_EQ(d.cdd, CddReading::Cdd3);
  auto e = encode(m, EncodeOptions{.cdd = Cdd::V2_4_1});
  ASSERT_FALSE(e);
  EXPECT_EQ(e.error->path,
            "payload.cpmContainers[0].containerData[0].perceptionRegionShape.radial.verticalOpeningAngleEnd");
}

namespace {

Message gen_message(const testkit::GenConfig& cfg) {
  auto seed = *rc::gen::arbitrary<std::uint64_t>();
  std::mt19937_64 rng(seed);
  return testkit::random_message(rng, 2, cfg);
}

void identity_in(Cdd cdd) {
  testkit::GenConfig cfg;
  cfg.cdd4 = cdd == Cdd::V2_4_1;
  Message m = gen_message(cfg);
  auto e = encode(m, EncodeOptions{.cdd = cdd});
  if (!e) RC_FAIL(e.error->to_string());
  auto d =
      decode(*e.bytes, DecodeOptions{.cpm_containers_length = CpmContainersLength::WithoutExtensionBit, .cdd = cdd});
  if (!d) RC_FAIL(d.error->to_string() + " in " + testkit::hex(*e.bytes));
  RC_ASSERT(*d.message == m);
  RC_ASSERT(d.cdd == (cdd == Cdd::V2_4_1 ? CddReading::Cdd4 : CddReading::Cdd3));
  auto again = encode(*d.message, EncodeOptions{.cdd = cdd});
  RC_ASSERT(again.bytes == e.bytes);
}

// Auto detection reads the message the sender meant, or says that it cannot tell.
void auto_never_silently_wrong(Cdd cdd) {
  testkit::GenConfig cfg;
  cfg.cdd4 = cdd == Cdd::V2_4_1;
  Message m = gen_message(cfg);
  auto e = encode(m, EncodeOptions{.cdd = cdd});
  if (!e) RC_FAIL(e.error->to_string());
  auto d = decode(*e.bytes, DecodeOptions{.cpm_containers_length = CpmContainersLength::WithoutExtensionBit});
  if (!d) RC_FAIL(d.error->to_string());
  RC_TAG(to_string(*d.cdd));
  if (*d.message != m) {
    RC_ASSERT(d.cdd_ambiguous);
    RC_ASSERT(find_code(d.warnings, Code::AmbiguousDialect) != nullptr);
  } else if (d.cdd != CddReading::Either) {
    RC_ASSERT(d.cdd == (cdd == Cdd::V2_4_1 ? CddReading::Cdd4 : CddReading::Cdd3) || d.cdd_ambiguous);
  }
}

}  // namespace

RC_GTEST_PROP(DialectProperties, EncodeDecodeIsIdentityIn3_1, ()) { identity_in(Cdd::V2_1_1); }
RC_GTEST_PROP(DialectProperties, EncodeDecodeIsIdentityIn4x, ()) { identity_in(Cdd::V2_4_1); }
RC_GTEST_PROP(DialectProperties, AutoIsNeverSilentlyWrongOn3_1, ()) { auto_never_silently_wrong(Cdd::V2_1_1); }
RC_GTEST_PROP(DialectProperties, AutoIsNeverSilentlyWrongOn4x, ()) { auto_never_silently_wrong(Cdd::V2_4_1); }

// asn1c compiled against CDD 4.x decodes our 4.x encoding and re-encodes the same bits.
RC_GTEST_PROP(DialectProperties, Asn1c4xAgreesBitForBit, ()) {
  testkit::GenConfig cfg;
  cfg.unknown_extensions = false;  // asn1c 0.9.28 drops what it does not know
  cfg.cdd4 = true;
  Message m = gen_message(cfg);
  auto e = encode(m, EncodeOptions{.cpm_containers_length = CpmContainersLength::WithExtensionBit, .cdd = Cdd::V2_4_1});
  RC_ASSERT(e.bytes.has_value());
  auto theirs = testkit::Asn1cOracle::get(2, Cdd::V2_4_1).reencode(*e.bytes);
  if (!theirs) RC_FAIL("asn1c (CDD 4.x) cannot decode " + testkit::hex(*e.bytes));
  RC_ASSERT(testkit::hex(*theirs) == testkit::hex(*e.bytes));
}

namespace {

// Auto detection (decode_v2_dialects) against the readings with each dialect given: a reading
// that is complete in one dialect only is the one; one complete in both is read as the canonical
// one, else as 3.1, ambiguous when the values differ. This holds whatever shortcut auto takes
// (the CDD 4.x probe of the containers with a dialect-sensitive value), also on damaged bytes.
void auto_agrees_with_given(const Bytes& b) {
  DecodeOptions o{.cpm_containers_length = CpmContainersLength::WithoutExtensionBit};
  DecodeOptions o3 = o, o4 = o;
  o3.cdd = Cdd::V2_1_1;
  o4.cdd = Cdd::V2_4_1;
  auto d = decode(b, o), d3 = decode(b, o3), d4 = decode(b, o4);
  auto canonical = [](const DecodeResult& r) { return find_code(r.warnings, Code::NonCanonical) == nullptr; };
  if (!d3 && !d4) {
    RC_ASSERT(!d);
    return;
  }
  if (!d) RC_FAIL("auto refuses what a given dialect reads: " + d.error->to_string() + " in " + testkit::hex(b));
  if (d3 && !d4) {
    RC_ASSERT(*d.message == *d3.message);
    RC_ASSERT(!d.cdd_ambiguous);
    RC_ASSERT(d.cdd == CddReading::Cdd3);
  } else if (!d3 && d4) {
    RC_ASSERT(*d.message == *d4.message);
    RC_ASSERT(d.cdd == CddReading::Cdd4);
  } else if (canonical(d3) != canonical(d4)) {
    RC_ASSERT(*d.message == (canonical(d3) ? *d3.message : *d4.message));
    RC_ASSERT(d.cdd == (canonical(d3) ? CddReading::Cdd3 : CddReading::Cdd4));
    RC_ASSERT(!d.cdd_ambiguous);
  } else if (*d3.message == *d4.message) {
    RC_ASSERT(*d.message == *d3.message);
    RC_ASSERT(d.cdd == CddReading::Either);
    RC_ASSERT(!d.cdd_ambiguous);
  } else {
    RC_ASSERT(*d.message == *d3.message);
    RC_ASSERT(d.cdd_ambiguous);
    RC_ASSERT(d.cdd == CddReading::Cdd3);
  }
}

void auto_agrees_with_given_on(Cdd cdd, bool damage) {
  testkit::GenConfig cfg;
  cfg.cdd4 = cdd == Cdd::V2_4_1;
  Message m = gen_message(cfg);
  auto e = encode(m, EncodeOptions{.cdd = cdd});
  if (!e) RC_FAIL(e.error->to_string());
  Bytes b = *e.bytes;
  if (damage && b.size() > 1) {
    // Flip a few bits after the header: the readings then fail (or not) anywhere.
    auto flips = *rc::gen::inRange<int>(1, 4);
    for (int i = 0; i < flips; ++i) {
      auto bit = *rc::gen::inRange<std::size_t>(8, b.size() * 8);
      b[bit / 8] ^= static_cast<std::uint8_t>(0x80u >> (bit % 8));
    }
  }
  auto_agrees_with_given(b);
}

}  // namespace

RC_GTEST_PROP(DialectProperties, AutoAgreesWithTheGivenDialectsOn3_1, ()) {
  auto_agrees_with_given_on(Cdd::V2_1_1, false);
}
RC_GTEST_PROP(DialectProperties, AutoAgreesWithTheGivenDialectsOn4x, ()) {
  auto_agrees_with_given_on(Cdd::V2_4_1, false);
}
RC_GTEST_PROP(DialectProperties, AutoAgreesWithTheGivenDialectsOnDamaged3_1, ()) {
  auto_agrees_with_given_on(Cdd::V2_1_1, true);
}
RC_GTEST_PROP(DialectProperties, AutoAgreesWithTheGivenDialectsOnDamaged4x, ()) {
  auto_agrees_with_given_on(Cdd::V2_4_1, true);
}

// The benchmark scene (3.1 messages with pedestrians, whose 4.x reading fails): read as 3.1.
TEST(Dialects, TheBenchmarkSceneIsReadAs3_1) {
  for (std::size_t n : {1, 5, 8, 32, 128}) {
    Message m = cpm::testkit::bench::make_message(2, n);
    Bytes b = encode(m).bytes.value();
    auto d = decode(b);
    ASSERT_TRUE(d) << d.error->to_string();
    EXPECT_EQ(*d.message, m);
    EXPECT_FALSE(d.cdd_ambiguous);
    EXPECT_EQ(d.cdd, n > 3 ? CddReading::Cdd3 : CddReading::Either) << n;
    EXPECT_TRUE(d.warnings.empty());
    if (n > 3) EXPECT_FALSE(decode(b, DecodeOptions{.cdd = Cdd::V2_4_1})) << n;  // from the first pedestrian on
  }
}
