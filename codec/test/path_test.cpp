// uper::Path: the text of a field path (str), and the comparison with a text without making it
// (spells), which the lenient writers use on every member they print.
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <string>
#include <vector>

#include "internal.hpp"

namespace {

using cpm::uper::Path;

TEST(Path, SpellsMembersAndElementsAsTheDiagnosticsDo) {
  Path p;
  for (const char* name : {"payload", "cpmContainers"}) p.push(name);
  p.push(std::size_t{2});
  p.push("perceivedObjects");
  p.push(std::size_t{5});
  p.push("velocity");
  const std::string want = "payload.cpmContainers[2].perceivedObjects[5].velocity";
  EXPECT_EQ(p.str(), want);
  EXPECT_EQ(p.str(),
            cpm::path_member(
                cpm::path_element(cpm::path_member(cpm::path_element(cpm::path_member("payload", "cpmContainers"), 2),
                                                   "perceivedObjects"),
                                  5),
                "velocity"));
  EXPECT_TRUE(p.spells(want));
  EXPECT_FALSE(p.spells("payload.cpmContainers[2].perceivedObjects[50].velocity"));
  EXPECT_FALSE(p.spells("payload.cpmContainers[2].perceivedObjects[5]"));
  EXPECT_FALSE(p.spells(want + ".xSpeed"));
  EXPECT_FALSE(p.spells(want + "[0]"));
  EXPECT_FALSE(p.spells(""));
  Path empty;
  EXPECT_EQ(empty.str(), "");
  EXPECT_TRUE(empty.spells(""));
  EXPECT_FALSE(empty.spells("payload"));
  Path element;  // an element at the root: no leading dot
  element.push(std::size_t{7});
  element.push("id");
  EXPECT_EQ(element.str(), "[7].id");
  EXPECT_TRUE(element.spells("[7].id"));
}

TEST(Path, LevelsBeyondTheDepthShowAsDots) {
  Path p;
  for (int i = 0; i < 60; ++i) p.push("a");
  std::string want = "a";
  for (int i = 1; i < 48; ++i) want += ".a";
  want += "....";
  EXPECT_EQ(p.str(), want);
  EXPECT_TRUE(p.spells(want));
  EXPECT_FALSE(p.spells(want.substr(0, want.size() - 1)));
}

RC_GTEST_PROP(Path, SpellsExactlyItsOwnText, ()) {
  static const char* const names[] = {"payload", "x", "perceivedObjects", "id", "a"};
  const auto segs = *rc::gen::container<std::vector<int>>(rc::gen::inRange(-1000, 5));
  Path p;
  for (int s : segs) {
    if (s >= 0)
      p.push(names[s]);
    else
      p.push(static_cast<std::size_t>(-s - 1));
  }
  const std::string text = p.str();
  RC_ASSERT(p.spells(text));
  RC_ASSERT(!p.spells(text + "a"));
  RC_ASSERT(!p.spells(text + "[1]"));
  if (!text.empty()) {
    RC_ASSERT(!p.spells(text.substr(0, text.size() - 1)));
    std::string other = text;
    other[*rc::gen::inRange<std::size_t>(0, other.size())] ^= 0x20;
    RC_ASSERT(!p.spells(other));
  }
}

}  // namespace
