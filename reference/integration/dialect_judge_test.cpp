// CPM v2's two CDD dialects (CDD-EDITIONS.md) in the judge: each station's dialect from its
// unambiguous messages, its ambiguous messages read in it, CPM2-FMT-012 and the summary's dialect.
// Captures: the reference generation service's output (which passes everything) with the
// pedestrian's classification set to values whose bits say the dialect, re-encoded in 3.1 or 4.x.
#include <gtest/gtest.h>

#include <optional>

#include "capture_builder.hpp"
#include "cpm/codec.hpp"
#include "cpm/reference/generation.hpp"
#include "cpm/rules.hpp"
#include "cpm/view.hpp"
#include "scene.hpp"

namespace ct = cpm::conform::test;
using cpm::Cdd;
using cpm::CddReading;
using cpm::Message;
using cpm::conform::Options;
using cpm::conform::Report;
using cpm::conform::Verdict;
namespace v2 = cpm::v2;

namespace {

constexpr std::uint32_t kStation = 88;
constexpr std::int64_t kPedestrian = 4;  // the scene's pedestrian: Type-A, included every 500 ms

std::vector<ct::Tx> generated(double seconds) {
  cpm::reference::StationConfig c;
  c.version = 2;
  c.station_id = kStation;
  c.latitude_deg = 48.137, c.longitude_deg = 11.575;
  cpm::reference::GenerationService g(c);
  const std::int64_t t0 = ct::its_ms(1767225600.0);
  std::vector<ct::Tx> out;
  for (int k = 0; k * 0.1 < seconds - 1e-9; ++k) {
    std::int64_t now = t0 + 100 * k;
    for (auto& b : g.generate(now, cpm::reference::test::scene(0.1 * k, 2)))
      out.push_back({ct::unix_s(now) + 0.002, b, ct::rsu_frame(), false});
  }
  return out;
}

v2::CollectivePerceptionMessage decoded(const cpm::Bytes& b) {
  auto d = cpm::decode(b);
  EXPECT_TRUE(d) << (d.error ? d.error->to_string() : "");
  return std::get<v2::CollectivePerceptionMessage>(*d.message);
}

std::optional<cpm::Bytes> encoded(const v2::CollectivePerceptionMessage& m, Cdd cdd) {
  auto e = cpm::encode(Message{m}, cpm::EncodeOptions{.cdd = cdd});
  return e.bytes;
}

v2::PerceivedObject* pedestrian(v2::CollectivePerceptionMessage& m) {
  for (auto& c : m.payload.cpmContainers)
    if (auto* poc = std::get_if<v2::PerceivedObjectContainer>(&c.containerData))
      for (auto& o : poc->perceivedObjects)
        if (o.objectId == kPedestrian) return &o;
  return nullptr;
}

v2::ObjectClassWithConfidence vru(v2::VruProfileAndSubprofile p, std::int64_t confidence) {
  return {v2::ObjectClass{std::move(p)}, confidence};
}
v2::ObjectClassWithConfidence other(std::int64_t confidence) {
  return {v2::ObjectClass{std::in_place_index<3>, 0}, confidence};  // otherSubClass unknown(0)
}

// Type-A as the judge reads it: the rule on the most confident class.
bool type_a_of(const cpm::DecodeResult& d) {
  for (auto& o : cpm::view(*d.message).objects)
    if (o.id == kPedestrian) return cpm::rules::type_a(o);
  ADD_FAILURE() << "no pedestrian";
  return false;
}

// The pedestrian's classification for one kind of message:
//  Ped4x:     a CDD 4.x ordinary-pedestrian (confidence 100): CDD 3.1 reads confidence 114 (out of range)
//  Ped3:      a CDD 3.1 road-worker (confidence 60): CDD 4.x reads confidence 120 or 121 (out of range)
//  Ambiguous: CDD 4.x bits that CDD 3.1 decodes too, to another most confident class: 4.x reads
//             "other" (Type-A) ahead of a motorcyclist, 3.1 the motorcyclist (Type-B) ahead
//  Either:    "other" (Type-A too), whose bits both dialects read alike
enum class Kind { Either, Ped3, Ped4x, Ambiguous };

// Re-encodes `tx` as that kind; false when no ambiguous classification fits this message.
bool make(ct::Tx& tx, Kind kind) {
  auto m = decoded(tx.payload);
  auto* p = pedestrian(m);
  if (!p) return kind != Kind::Ambiguous;
  if (kind != Kind::Ambiguous) {
    p->classification =
        kind == Kind::Ped4x  ? v2::ObjectClassDescription{vru(v2::VruSubProfilePedestrian::ordinary_pedestrian, 100)}
        : kind == Kind::Ped3 ? v2::ObjectClassDescription{vru(v2::VruSubProfilePedestrian::road_worker, 60)}
                             : v2::ObjectClassDescription{other(80)};
    auto b = encoded(m, kind == Kind::Ped4x ? Cdd::V2_4_1 : Cdd::V2_1_1);
    EXPECT_TRUE(b);
    tx.payload = b.value_or(cpm::Bytes{});
    return true;
  }
  // Search a motorcyclist code and the two confidences for bits both dialects decode completely
  // (canonically: a reading that needs a non-zero padding bit loses). Written in 4.x, the 3.1
  // reading ends one bit early; written in 3.1 (motorcyclist more confident there), the 4.x
  // reading takes one padding bit, so whichever the container's last bits allow.
  for (Cdd enc : {Cdd::V2_4_1, Cdd::V2_1_1})
    for (std::int64_t code : {3, 5, 7, 1, 2, 4})
      for (std::int64_t cm = 40; cm <= 70; cm += 2)
        for (std::int64_t co = cm + 2; co <= 100; co += 3) {
          if (enc == Cdd::V2_1_1 && code > 4) continue;  // 3.1's motorcyclist codes are 0..4 (and 15)
          auto first = enc == Cdd::V2_4_1 ? other(co) : other(cm);
          auto second = vru(static_cast<v2::VruSubProfileMotorcyclist>(code), enc == Cdd::V2_4_1 ? cm : co);
          p->classification = v2::ObjectClassDescription{first, second};
          auto b = encoded(m, enc);
          if (!b) continue;
          auto d = cpm::decode(*b);
          if (!d || !d.cdd_ambiguous) continue;
          auto d4 = cpm::decode(*b, cpm::DecodeOptions{.cdd = Cdd::V2_4_1});
          if (!d4 || !type_a_of(d4) || type_a_of(d)) continue;
          tx.payload = *b;
          return true;
        }
  return false;
}

struct Capture {
  std::vector<ct::Tx> txs;
  std::size_t ambiguous = 0;          // messages made ambiguous
  std::uint64_t first_ambiguous = 0;  // its frame number (1-based)
};

// The generated capture; `kind(t)` says what the messages at t seconds are.
template <class F>
Capture capture(double seconds, F&& kind) {
  Capture c;
  c.txs = generated(seconds);
  const double t0 = c.txs.front().time_s;
  for (std::size_t i = 0; i < c.txs.size(); ++i) {
    Kind k = kind(c.txs[i].time_s - t0);
    if (k == Kind::Ambiguous && make(c.txs[i], Kind::Ambiguous)) {
      if (c.ambiguous++ == 0) c.first_ambiguous = i + 1;
    } else if (k != Kind::Ambiguous) {
      make(c.txs[i], k);
    } else {
      make(c.txs[i], Kind::Either);  // no ambiguous form for this message
    }
  }
  return c;
}

const cpm::conform::StationSummary& station(const Report& r) {
  EXPECT_EQ(r.stations.size(), 1u);
  return r.stations.at(0);
}
const cpm::conform::VerdictLine& line(const Report& r, const std::string& id) {
  auto* l = ct::line(r, id, kStation);
  EXPECT_NE(l, nullptr) << id;
  static const cpm::conform::VerdictLine none;
  return l ? *l : none;
}
// The verdicts other than PASS and INCONC, for messages.
std::string findings(const Report& r) {
  std::string s;
  for (auto& v : r.verdicts)
    if (v.verdict == Verdict::Warn || v.verdict == Verdict::Fail)
      s += v.id + " " + to_string(v.verdict) + ": " + v.evidence + "\n";
  return s;
}
std::size_t count(const std::vector<ct::Tx>& txs, CddReading reading) {
  std::size_t n = 0;
  for (auto& tx : txs) {
    auto d = cpm::decode(tx.payload);
    n += d && !d.cdd_ambiguous && d.cdd == reading;
  }
  return n;
}

}  // namespace

// The check of issue 12: a 4.x station whose timing conforms passes, and the summary says 4.x.
TEST(JudgeDialect, A4xStationWithConformingTimingPasses) {
  auto c = capture(10, [](double) { return Kind::Ped4x; });
  ASSERT_GT(count(c.txs, CddReading::Cdd4), 10u) << "the capture's messages decode only in CDD 4.x";
  auto r = ct::judge(c.txs);
  EXPECT_FALSE(r.any_fail()) << ct::dump(r);
  EXPECT_EQ(findings(r), "");
  EXPECT_EQ(station(r).cdd, "4.x");
  EXPECT_EQ(line(r, "CPM2-FMT-012").verdict, Verdict::Pass) << line(r, "CPM2-FMT-012").evidence;
  EXPECT_NE(ct::dump(r).find("CDD 4.x"), std::string::npos) << ct::dump(r);
  EXPECT_NE(to_json(r).find("\"cdd\": \"4.x\""), std::string::npos) << to_json(r);
}

TEST(JudgeDialect, A3_1StationPasses) {
  auto c = capture(5, [](double) { return Kind::Ped3; });
  ASSERT_GT(count(c.txs, CddReading::Cdd3), 5u);
  auto r = ct::judge(c.txs);
  EXPECT_EQ(findings(r), "");
  EXPECT_EQ(station(r).cdd, "3.1");
  EXPECT_EQ(line(r, "CPM2-FMT-012").verdict, Verdict::Pass);
}

TEST(JudgeDialect, AStationWithoutDialectDependentValuesIsEither) {
  auto c = capture(3, [](double) { return Kind::Either; });
  ASSERT_EQ(count(c.txs, CddReading::Either), c.txs.size());
  auto r = ct::judge(c.txs);
  EXPECT_EQ(findings(r), "");
  EXPECT_EQ(station(r).cdd, "either");
  EXPECT_EQ(line(r, "CPM2-FMT-012").verdict, Verdict::Pass);
}

// Ambiguous messages of a station known to be 4.x are read in 4.x: the pedestrian stays the
// Type-A object it is (in the 3.1 reading it would be a motorcyclist re-included every 500 ms
// without a trigger: CPM2-OBJ-001 WARN), and the ambiguity is no finding.
TEST(JudgeDialect, AmbiguousMessagesOfA4xStationAreReadIn4x) {
  auto c = capture(10, [](double t) { return t < 1 ? Kind::Ped4x : Kind::Ambiguous; });
  ASSERT_GE(c.ambiguous, 5u) << "ambiguous classifications found";
  ASSERT_GT(count(c.txs, CddReading::Cdd4), 0u);
  auto r = ct::judge(c.txs);
  EXPECT_EQ(findings(r), "");
  auto& s = station(r);
  EXPECT_EQ(s.cdd, "4.x");
  EXPECT_EQ(s.cdd_ambiguous, c.ambiguous);
  EXPECT_EQ(s.cdd_undetermined, 0u);
  EXPECT_EQ(line(r, "CPM2-FMT-012").verdict, Verdict::Pass);
  EXPECT_EQ(line(r, "CPM2-OBJ-003").verdict, Verdict::Pass) << line(r, "CPM2-OBJ-003").evidence;
}

// Ambiguous messages before anything decided the dialect are held, then read in it.
TEST(JudgeDialect, AmbiguousMessagesBeforeTheDialectIsKnownAreReadInIt) {
  auto c = capture(10, [](double t) { return t < 3 ? Kind::Ambiguous : Kind::Ped4x; });
  ASSERT_GE(c.ambiguous, 3u);
  ASSERT_EQ(c.first_ambiguous, 1u) << "the capture starts with an ambiguous message";
  auto r = ct::judge(c.txs);
  EXPECT_EQ(findings(r), "");
  auto& s = station(r);
  EXPECT_EQ(s.cdd, "4.x");
  EXPECT_EQ(s.cdd_ambiguous, c.ambiguous);
  EXPECT_EQ(s.cdd_undetermined, 0u);
  EXPECT_EQ(s.messages, c.txs.size());
  EXPECT_EQ(s.first_frame, 1u);
  EXPECT_EQ(line(r, "CPM2-FMT-012").verdict, Verdict::Pass);
  EXPECT_EQ(line(r, "CPM2-TIM-001").verdict, Verdict::Pass) << "held messages keep their order";
}

// Nothing decides the dialect: the ambiguous messages are judged in the 3.1 reading, and
// CPM2-FMT-012 says so (INCONC naming the first) instead of passing.
TEST(JudgeDialect, AmbiguousMessagesNothingDecidesAreInconclusive) {
  auto c = capture(10, [](double) { return Kind::Ambiguous; });
  ASSERT_GE(c.ambiguous, 10u);
  ASSERT_EQ(count(c.txs, CddReading::Cdd4) + count(c.txs, CddReading::Cdd3), 0u) << "no message decides the dialect";
  auto r = ct::judge(c.txs);
  auto& s = station(r);
  EXPECT_EQ(s.cdd, "undetermined");
  EXPECT_EQ(s.cdd_ambiguous, c.ambiguous);
  EXPECT_EQ(s.cdd_undetermined, c.ambiguous);
  EXPECT_EQ(s.messages, c.txs.size());
  auto& l = line(r, "CPM2-FMT-012");
  EXPECT_EQ(l.verdict, Verdict::Inconc);
  EXPECT_EQ(l.first_frame, c.first_ambiguous);
  EXPECT_NE(l.evidence.find("motorcyclist"), std::string::npos) << l.evidence;
  EXPECT_NE(l.evidence.find("CDD 3.1 reading"), std::string::npos) << l.evidence;
  // ... which is what the rest of the judge saw: the pedestrian as a motorcyclist (Type-B).
  EXPECT_EQ(line(r, "CPM2-OBJ-001").verdict, Verdict::Warn);
}

// A station that sends messages of both dialects FAILs CPM2-FMT-012, naming the first of each.
TEST(JudgeDialect, AStationThatMixesDialectsFails) {
  auto c = capture(5, [](double t) { return t < 2 ? Kind::Ped3 : Kind::Ped4x; });
  std::uint64_t first3 = 0, first4 = 0;
  for (std::size_t i = 0; i < c.txs.size(); ++i) {
    auto d = cpm::decode(c.txs[i].payload);
    if (d.cdd == CddReading::Cdd3 && !d.cdd_ambiguous && !first3) first3 = i + 1;
    if (d.cdd == CddReading::Cdd4 && !first4) first4 = i + 1;
  }
  ASSERT_TRUE(first3 && first4 && first3 < first4);
  auto r = ct::judge(c.txs);
  EXPECT_TRUE(r.any_fail());
  EXPECT_EQ(station(r).cdd, "mixed");
  auto& l = line(r, "CPM2-FMT-012");
  EXPECT_EQ(l.verdict, Verdict::Fail);
  EXPECT_EQ(l.first_frame, first4);
  EXPECT_NE(l.evidence.find("frame " + std::to_string(first4) + ": decodes only in CDD 4.x"), std::string::npos)
      << l.evidence;
  EXPECT_NE(l.evidence.find("frame " + std::to_string(first3) + " decodes only in CDD 3.1"), std::string::npos)
      << l.evidence;
  // the rest of the capture is judged as usual: the mix is the only finding
  auto f = findings(r);
  EXPECT_EQ(f.find("CPM2-FMT-012"), 0u) << f;
  EXPECT_EQ(f.find('\n'), f.size() - 1) << f;
}

// Options::cdd reads every message in the given dialect: CPM2-FMT-012 is not observed.
TEST(JudgeDialect, AGivenDialect) {
  auto c = capture(5, [](double t) { return t < 2 ? Kind::Ambiguous : Kind::Ped4x; });
  auto r = ct::judge(c.txs, Options{.cdd = Cdd::V2_4_1});
  EXPECT_EQ(findings(r), "");
  EXPECT_EQ(station(r).cdd, "4.x");
  EXPECT_EQ(line(r, "CPM2-FMT-012").verdict, Verdict::Inconc);
  auto r3 = ct::judge(c.txs, Options{.cdd = Cdd::V2_1_1});
  EXPECT_EQ(line(r3, "CPM2-FMT-002").verdict, Verdict::Fail) << "4.x pedestrians do not decode in CDD 3.1";
  EXPECT_EQ(station(r3).cdd, "3.1");
}
