// skim<D> (uper.hpp), what the auto CDD dialect probes the 4.x reading with, against
// decode<D>: on the contents of every cpmContainers type, whole or damaged, in both
// dialects, the two fail alike and end at the same bit.
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <random>

#include "cpm/testkit/random_message.hpp"
#include "internal.hpp"

using namespace cpm;

namespace {

void skim_agrees_with_decode(bool damage) {
  testkit::GenConfig cfg;
  cfg.cdd4 = *rc::gen::arbitrary<bool>();
  std::mt19937_64 rng(*rc::gen::arbitrary<std::uint64_t>());
  auto m = std::get<v2::CollectivePerceptionMessage>(testkit::random_message(rng, 2, cfg));
  bool some_fail = false;
  for (auto& [id, bytes] : detail::encode_v2_containers(m, cfg.cdd4)) {
    if (damage) {
      if (*rc::gen::arbitrary<bool>()) {
        bytes.resize(*rc::gen::inRange<std::size_t>(1, bytes.size() + 1));  // truncated
      } else {
        for (int i = *rc::gen::inRange(1, 4); i > 0; --i) {
          auto bit = *rc::gen::inRange<std::size_t>(0, bytes.size() * 8);
          bytes[bit / 8] ^= static_cast<std::uint8_t>(0x80u >> (bit % 8));
        }
      }
    }
    for (bool cdd4 : {false, true}) {
      auto decoded = detail::read_v2_container(id, bytes, cdd4, false);
      auto skimmed = detail::read_v2_container(id, bytes, cdd4, true);
      if (!damage && cdd4 == cfg.cdd4) RC_ASSERT(decoded.has_value());  // its own dialect reads it
      some_fail |= !decoded;
      if (decoded != skimmed)
        RC_FAIL("container " + std::to_string(id) + (cdd4 ? " in 4.x" : " in 3.1") + ": decode " +
                (decoded ? "ends at bit " + std::to_string(*decoded) : std::string("fails")) + ", skim " +
                (skimmed ? "ends at bit " + std::to_string(*skimmed) : std::string("fails")));
    }
  }
  RC_CLASSIFY(some_fail, "a reading fails");
}

}  // namespace

RC_GTEST_PROP(SkimProperties, AgreesWithDecodeOnWholeContainers, ()) { skim_agrees_with_decode(false); }
RC_GTEST_PROP(SkimProperties, AgreesWithDecodeOnDamagedContainers, ()) { skim_agrees_with_decode(true); }

// The probe is no shortcut around the checks: skim refuses what decode refuses.
TEST(Skim, RefusesTrailingOctetsAndEmptyContents) {
  testkit::GenConfig cfg;
  std::mt19937_64 rng(7);
  auto m = std::get<v2::CollectivePerceptionMessage>(testkit::random_message(rng, 2, cfg));
  auto containers = detail::encode_v2_containers(m, false);
  ASSERT_FALSE(containers.empty());
  for (auto [id, bytes] : containers) {
    ASSERT_TRUE(detail::read_v2_container(id, bytes, false, true)) << id;
    bytes.push_back(0);
    EXPECT_FALSE(detail::read_v2_container(id, bytes, false, true)) << id;
    EXPECT_FALSE(detail::read_v2_container(id, bytes, false, false)) << id;
    EXPECT_FALSE(detail::read_v2_container(id, Bytes{}, false, true)) << id;
  }
}
