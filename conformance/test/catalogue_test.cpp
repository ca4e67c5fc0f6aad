#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include "cpm/capture/capture_reader.hpp"
#include "cpm/capture/types.hpp"
#include "cpm/conform/catalogue.hpp"
#include "cpm/conform/judge.hpp"
#include "cpm/testkit/bench_scene.hpp"

namespace cc = cpm::conform;

TEST(Catalogue, IdsAreUniqueWellFormedAndComplete) {
  std::set<std::string_view> ids;
  const std::regex form("CPM([12])-(FMT|TIM|CAD|OBJ|SEG|TRN)-[0-9]{3}");
  for (auto& t : cc::catalogue()) {
    std::string id(t.id);
    std::smatch m;
    ASSERT_TRUE(std::regex_match(id, m, form)) << id;
    EXPECT_EQ(std::stoi(m[1]), t.version) << id;
    EXPECT_TRUE(ids.insert(t.id).second) << "repeated " << id;
    EXPECT_FALSE(t.clause.empty()) << id;
    EXPECT_FALSE(t.requirement.empty()) << id;
    EXPECT_FALSE(t.observation.empty()) << id;
    EXPECT_NE(t.verdicts.find("PASS"), std::string_view::npos) << id << ": the verdict logic must say when it passes";
    EXPECT_EQ(cc::find_test_purpose(t.id), &t);
  }
  EXPECT_EQ(cc::find_test_purpose("CPM3-FMT-001"), nullptr);
  // every group of the issue, for both versions
  for (const char* g : {"format", "timing", "cadence", "inclusion", "segmentation", "transport"})
    for (int v : {1, 2})
      EXPECT_TRUE(std::any_of(cc::catalogue().begin(), cc::catalogue().end(),
                              [&](auto& t) { return t.group == g && t.version == v; }))
          << g << " v" << v;
}

namespace {
// Judges bare CPMs (link type user0), `per_second` of them evenly spread over each second.
void judge_bare(cc::Judge& judge, const std::vector<cpm::Bytes>& frames, std::uint32_t per_second) {
  for (std::size_t i = 0; i < frames.size(); ++i) {
    cpm::capture::Frame f;
    f.number = i + 1;
    f.time = {1'700'000'000 + static_cast<std::int64_t>(i / per_second),
              static_cast<std::uint32_t>(i % per_second) * (1'000'000'000u / per_second)};
    f.linktype = cpm::capture::linktype::user0;
    f.caplen = f.len = static_cast<std::uint32_t>(frames[i].size());
    f.bytes = frames[i];
    judge.add(f);
  }
}
}  // namespace

// The judge keys its observations by catalogue key: an entry it has no tally for would be
// missing from every report. One station per version, a few bare CPMs 100 ms apart.
TEST(Catalogue, EveryEntryIsJudged) {
  for (int version : {1, 2}) {
    cc::Judge judge;
    std::vector<cpm::Bytes> frames;
    for (int i = 0; i < 3; ++i)
      frames.push_back(cpm::testkit::bench::encode_checked(cpm::testkit::bench::make_message(version, 2)));
    judge_bare(judge, frames, 10);
    cc::Report r = judge.finish();
    ASSERT_EQ(r.stations.size(), 1u) << "v" << version;
    std::set<std::string> judged;
    for (auto& line : r.verdicts) {
      EXPECT_TRUE(judged.insert(line.id).second) << line.id << " twice";
      EXPECT_FALSE(line.evidence.empty()) << line.id;
    }
    std::size_t entries = 0;
    for (auto& t : cc::catalogue()) {
      if (t.version != version) continue;
      ++entries;
      EXPECT_TRUE(judged.count(std::string(t.id))) << t.id << " is in the catalogue but the judge gave it no verdict";
      EXPECT_FALSE(t.unobserved.empty()) << t.id;
      EXPECT_EQ(t.key(), std::string_view(t.id).substr(5));
    }
    EXPECT_EQ(judged.size(), entries) << "v" << version;
  }
}

TEST(Catalogue, DocsConformanceMdIsTheGeneratedTable) {
  std::ifstream in(CPM_SOURCE_DIR "/docs/conformance.md");
  ASSERT_TRUE(in) << "docs/conformance.md missing";
  std::stringstream ss;
  ss << in.rdbuf();
  EXPECT_EQ(ss.str(), cc::catalogue_markdown())
      << "regenerate: cpm-conform --list --format markdown > docs/conformance.md";
}

TEST(Catalogue, Patterns) {
  EXPECT_TRUE(cc::matches("CPM2-TIM-*", "CPM2-TIM-001"));
  EXPECT_TRUE(cc::matches("*-TIM-00?", "CPM1-TIM-004"));
  EXPECT_TRUE(cc::matches("*", "CPM1-FMT-001"));
  EXPECT_FALSE(cc::matches("CPM2-TIM-*", "CPM1-TIM-001"));
  EXPECT_FALSE(cc::matches("CPM2-TIM-00?", "CPM2-TIM-0010"));
  EXPECT_TRUE(cc::matches("CPM1-FMT-001", "CPM1-FMT-001"));
}

// Many stations of both versions (the judge's stations are (id, version) pairs), interleaved
// frame by frame, more than its 64-slot station cache holds (so slots are shared and
// replaced): each station keeps its own messages.
TEST(Judge, KeepsInterleavedStationsApart) {
  cc::Judge judge;
  constexpr std::uint32_t kStations = 200;
  std::vector<cpm::Bytes> frames;
  std::map<std::pair<std::uint32_t, int>, std::uint64_t> sent;
  for (int round = 0; round < 3; ++round)
    for (std::uint32_t s = 0; s < kStations; ++s) {
      const std::uint32_t id = 1000 + s / 2 * 7;  // each id sends v1 and v2 (two stations)
      const int version = 1 + static_cast<int>(s % 2);
      if (round > static_cast<int>(s % 3)) continue;  // 1, 2 or 3 messages
      cpm::Message m = cpm::testkit::bench::make_message(version, 1);
      if (version == 1)
        std::get<cpm::v1::CPM>(m).header.stationID = id;
      else
        std::get<cpm::v2::CollectivePerceptionMessage>(m).header.stationId = id;
      frames.push_back(cpm::testkit::bench::encode_checked(m));
      ++sent[{id, version}];
    }
  judge_bare(judge, frames, 1000);
  cc::Report r = judge.finish();
  ASSERT_EQ(r.stations.size(), sent.size());
  for (auto& st : r.stations) {
    auto it = sent.find({st.station, st.version});
    ASSERT_NE(it, sent.end()) << st.station << " v" << st.version;
    EXPECT_EQ(st.messages, it->second) << st.station << " v" << st.version;
  }
}
