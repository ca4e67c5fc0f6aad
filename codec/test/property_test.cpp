// Properties over random valid messages of both versions (cpm/testkit/random_message.hpp
// reaches every optional member, alternative, enumerator and SIZE bound).
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <random>

#include "cpm/codec.hpp"
#include "cpm/testkit/asn1c_oracle.hpp"
#include "cpm/testkit/files.hpp"
#include "cpm/testkit/random_message.hpp"
#include "cpm/testkit/unchecked.hpp"
#include "cpm/xer.hpp"

using namespace cpm;

namespace {

Message gen_message(int version, const testkit::GenConfig& cfg = {}) {
  auto seed = *rc::gen::arbitrary<std::uint64_t>();
  RC_TAG(version);
  std::mt19937_64 rng(seed);
  return testkit::random_message(rng, version, cfg);
}

void roundtrip(int version, CpmContainersLength form) {
  Message m = gen_message(version);
  auto e = encode(m, EncodeOptions{.cpm_containers_length = form});
  RC_ASSERT(e.bytes.has_value());
  // With the form known, decoding gives back exactly the message.
  auto d = decode(*e.bytes, DecodeOptions{.cpm_containers_length = form});
  if (!d) RC_FAIL(d.error->to_string() + " in " + testkit::hex(*e.bytes));
  RC_ASSERT(*d.message == m);
  if (version == 2) {
    RC_ASSERT(d.cpm_containers_length == form);
    // Detecting the form: rarely (about 1 in 5000 random CPMs) the bytes are
    // also a complete message in the other form, and that reading, tried
    // first, wins: the interop split is ambiguous by nature (ASN1C-NOTES.md),
    // which is why DecodeOptions lets the form be fixed. Any reading is valid.
    auto a = decode(*e.bytes);
    RC_ASSERT(a.message.has_value());
    if (a.cpm_containers_length == form) RC_ASSERT(*a.message == m);
  }
  for (auto& w : d.warnings) RC_ASSERT(w.code != Code::NonCanonical);
  auto again = encode(*d.message, EncodeOptions{.cpm_containers_length = form});
  RC_ASSERT(again.bytes == e.bytes);
}

}  // namespace

RC_GTEST_PROP(Properties, V1EncodeDecodeIsIdentity, ()) { roundtrip(1, CpmContainersLength::WithoutExtensionBit); }
RC_GTEST_PROP(Properties, V2EncodeDecodeIsIdentityWithoutExtensionBit, ()) {
  roundtrip(2, CpmContainersLength::WithoutExtensionBit);
}
RC_GTEST_PROP(Properties, V2EncodeDecodeIsIdentityWithExtensionBit, ()) {
  roundtrip(2, CpmContainersLength::WithExtensionBit);
}

// asn1c (the patched schema, with the cpmContainers extension bit) decodes our
// encoding and re-encodes the same bits.
RC_GTEST_PROP(Properties, Asn1cAgreesBitForBit, ()) {
  int version = *rc::gen::inRange(1, 3);
  testkit::GenConfig cfg;
  cfg.unknown_extensions = false;  // asn1c 0.9.28 drops what it does not know
  Message m = gen_message(version, cfg);
  auto e = encode(m, EncodeOptions{.cpm_containers_length = CpmContainersLength::WithExtensionBit});
  RC_ASSERT(e.bytes.has_value());
  auto theirs = testkit::Asn1cOracle::get(version).reencode(*e.bytes);
  if (!theirs) RC_FAIL("asn1c cannot decode " + testkit::hex(*e.bytes));
  RC_ASSERT(testkit::hex(*theirs) == testkit::hex(*e.bytes));
}

// Bytes that decode without a non-canonical warning come back unchanged.
RC_GTEST_PROP(Properties, CanonicalInputReencodesIdentically, ()) {
  int version = *rc::gen::inRange(1, 3);
  Message m = gen_message(version);
  auto e = encode(m);
  RC_ASSERT(e.bytes.has_value());
  Bytes b = *e.bytes;
  auto flips = *rc::gen::inRange<std::size_t>(1, 4);
  for (std::size_t i = 0; i < flips; ++i) {
    auto bit = *rc::gen::inRange<std::size_t>(0, b.size() * 8);
    b[bit / 8] ^= static_cast<std::uint8_t>(0x80 >> (bit % 8));
  }
  auto d = decode(b);
  if (!d) return;  // rejected: fine, as long as it did not crash
  bool canonical =
      std::none_of(d.warnings.begin(), d.warnings.end(), [](auto& w) { return w.code == Code::NonCanonical; });
  EncodeOptions eo;
  if (d.cpm_containers_length) eo.cpm_containers_length = *d.cpm_containers_length;
  if (d.cdd) eo.cdd = names_of(*d.cdd);
  auto again = encode(*d.message, eo);
  RC_ASSERT(again.bytes.has_value());
  if (canonical) RC_ASSERT(*again.bytes == b);
}

// The encoder refuses what its decoder would reject, even for values outside
// every constraint: whatever it does emit decodes to the same message.
RC_GTEST_PROP(Properties, EncoderNeverEmitsWhatTheDecoderRejects, ()) {
  int version = *rc::gen::inRange(1, 3);
  Message m = gen_message(version);
  // Corrupt a few integers through a raw re-decode of mutated bytes is not
  // possible, so mutate the model directly: header values and counts.
  auto mutate = *rc::gen::inRange(0, 4);
  if (auto* m1 = std::get_if<v1::CPM>(&m)) {
    if (mutate == 0) m1->header.stationID = *rc::gen::arbitrary<std::int64_t>();
    if (mutate == 1) m1->cpm.cpmParameters.numberOfPerceivedObjects = *rc::gen::inRange<std::int64_t>(-5, 300);
    if (mutate == 2) m1->header.protocolVersion = *rc::gen::inRange<std::int64_t>(0, 4);
    if (mutate == 3) m1->cpm.generationDeltaTime = *rc::gen::inRange<std::int64_t>(-2, 70000);
  } else {
    auto& m2 = std::get<v2::CollectivePerceptionMessage>(m);
    if (mutate == 0) m2.header.stationId = *rc::gen::arbitrary<std::int64_t>();
    if (mutate == 1 && !m2.payload.cpmContainers.empty())
      m2.payload.cpmContainers[0].containerId = *rc::gen::inRange<std::int64_t>(0, 20);
    if (mutate == 2) m2.header.protocolVersion = *rc::gen::inRange<std::int64_t>(0, 4);
    if (mutate == 3) m2.payload.cpmContainers.resize(*rc::gen::inRange<std::size_t>(0, 10));
  }
  auto e = encode(m);
  if (!e) {
    RC_ASSERT(!e.error->path.empty());
    return;
  }
  auto d = decode(*e.bytes);
  if (!d) RC_FAIL("encoder emitted bytes its decoder rejects: " + d.error->to_string());
  RC_ASSERT(*d.message == m);
}

// Our XER of a v1 message is asn1c's XER, text for text (v2 cannot be compared:
// asn1c sees containerData as an OCTET STRING and prints hex).
RC_GTEST_PROP(Properties, V1XerMatchesAsn1c, ()) {
  testkit::GenConfig cfg;
  cfg.unknown_extensions = false;
  Message m = gen_message(1, cfg);
  auto e = encode(m);
  RC_ASSERT(e.bytes.has_value());
  auto theirs = testkit::Asn1cOracle::get(1).xer(*e.bytes);
  RC_ASSERT(theirs.has_value());
  // asn1c 0.9.28 has no default for a BOOLEAN DEFAULT (FreeSpaceAddendum.shadowingApplies
  // DEFAULT TRUE): it leaves the absent member out, where we print its default.
  auto strip = [](std::string x) {
    const std::string line = "<shadowingApplies><true/></shadowingApplies>";
    for (auto p = x.find(line); p != std::string::npos; p = x.find(line)) {
      auto start = x.rfind('\n', p);
      x.erase(start, p + line.size() - start);
    }
    return x;
  };
  RC_ASSERT(strip(to_xer(m)) == strip(*theirs));
}

// The reusing API: a message and a buffer that held another message (of either version,
// any shape) give exactly what fresh ones give; nothing of the earlier message survives.
RC_GTEST_PROP(Properties, ReusedMessageAndBufferGiveWhatFreshOnesGive, ()) {
  const int va = *rc::gen::inRange(1, 3), vb = *rc::gen::inRange(1, 3);
  testkit::GenConfig cfg;
  cfg.cdd4 = false;
  Message a = gen_message(va, cfg), b = gen_message(vb, cfg);
  const auto form = *rc::gen::element(CpmContainersLength::WithoutExtensionBit, CpmContainersLength::WithExtensionBit);
  const EncodeOptions eo{.cpm_containers_length = form};
  const DecodeOptions dopt{.cpm_containers_length = form, .cdd = Cdd::V2_1_1};
  auto ea = encode(a, eo), eb = encode(b, eo);
  RC_ASSERT(ea.bytes.has_value() && eb.bytes.has_value());
  Bytes buf;
  RC_ASSERT(static_cast<bool>(encode(a, buf, eo)));
  RC_ASSERT(buf == *ea.bytes);
  auto st = encode(b, buf, eo);
  RC_ASSERT(static_cast<bool>(st));
  RC_ASSERT(testkit::hex(buf) == testkit::hex(*eb.bytes));
  Message into;
  auto da = decode(*ea.bytes, into, dopt);
  if (!da) RC_FAIL(da.error->to_string());
  RC_ASSERT(into == a);
  auto db = decode(*eb.bytes, into, dopt);
  if (!db) RC_FAIL(db.error->to_string());
  RC_ASSERT(into == b);
  auto fresh = decode(*eb.bytes, dopt);
  RC_ASSERT(fresh.warnings.size() == db.warnings.size());
  RC_ASSERT(fresh.cdd == db.cdd && fresh.cpm_containers_length == db.cpm_containers_length);
}

// The semantic rules run while decoding (each value checked as it is read) and in
// validate() (a walk over the message): the same findings, in the same order. The
// messages break rules often (GenConfig::rule_breaks), several in one message.
RC_GTEST_PROP(Properties, DecodingChecksTheRulesValidateChecks, ()) {
  const int version = *rc::gen::inRange(1, 3);
  testkit::GenConfig cfg;
  cfg.cdd4 = *rc::gen::arbitrary<bool>();
  cfg.rule_breaks = 0.3;
  Message m = gen_message(version, cfg);
  const Cdd cdd = cfg.cdd4 ? Cdd::V2_4_1 : Cdd::V2_1_1;
  auto e = testkit::encode_unchecked(m, EncodeOptions{.cdd = cdd});
  RC_ASSERT(e.bytes.has_value());
  const Diagnostics findings = validate(m, cdd);
  auto d =
      decode(*e.bytes, DecodeOptions{.cpm_containers_length = CpmContainersLength::WithoutExtensionBit, .cdd = cdd});
  auto error = std::find_if(findings.begin(), findings.end(), [](auto& f) { return f.severity == Severity::Error; });
  RC_TAG(error != findings.end() ? "error" : findings.empty() ? "clean" : "warnings");
  if (error != findings.end()) {
    RC_ASSERT(!d);
    RC_ASSERT(d.error->to_string() == error->to_string());
    return;
  }
  if (!d) RC_FAIL(d.error->to_string());
  std::vector<std::string> got, want;
  for (auto& w : d.warnings) got.push_back(w.to_string());
  for (auto& f : findings) want.push_back(f.to_string());
  RC_ASSERT(got == want);
}
