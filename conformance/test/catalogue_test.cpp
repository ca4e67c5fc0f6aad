#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "cpm/conform/catalogue.hpp"
#include "cpm/conform/judge.hpp"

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

TEST(Catalogue, DocsConformanceMdIsTheGeneratedTable) {
  std::ifstream in(CPM_SOURCE_DIR "/docs/conformance.md");
  ASSERT_TRUE(in) << "docs/conformance.md missing";
  std::stringstream ss;
  ss << in.rdbuf();
  EXPECT_EQ(ss.str(), cc::catalogue_markdown()) << "regenerate: cpm-conform --list --format markdown > docs/conformance.md";
}

TEST(Catalogue, Patterns) {
  EXPECT_TRUE(cc::matches("CPM2-TIM-*", "CPM2-TIM-001"));
  EXPECT_TRUE(cc::matches("*-TIM-00?", "CPM1-TIM-004"));
  EXPECT_TRUE(cc::matches("*", "CPM1-FMT-001"));
  EXPECT_FALSE(cc::matches("CPM2-TIM-*", "CPM1-TIM-001"));
  EXPECT_FALSE(cc::matches("CPM2-TIM-00?", "CPM2-TIM-0010"));
  EXPECT_TRUE(cc::matches("CPM1-FMT-001", "CPM1-FMT-001"));
}
