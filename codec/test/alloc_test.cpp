// The reusing decode (decode(bytes, Message&, options)) on a stream whose parts come and
// go between messages, as in a capture of one station: containers present in some
// messages only, lists of changing length, OPTIONAL members and CHOICE alternatives that
// change. Once warm, it makes no heap allocation: what a message no longer has is kept
// (uper.hpp, Spares) for when a later one has it again. Counted with the replaced
// operator new of cpm/testkit/counting_new.hpp (this program's only translation unit
// with it).
#include <gtest/gtest.h>

#include <vector>

#include "cpm/testkit/bench_scene.hpp"
#include "cpm/testkit/counting_new.hpp"

using namespace cpm;

namespace {

// Message k of the stream of `version`: 3 to 8 objects and the sensor information
// container every fifth message; a classification (v1), or a velocity and sensor ids (v2),
// on some objects only.
Message stream_message(int version, int k) {
  const std::size_t n = 3 + static_cast<std::size_t>(k * 7 % 6);
  if (version == 1) {
    auto m = testkit::bench::make_v1(n);
    if (k % 5 != 0) m.cpm.cpmParameters.sensorInformationContainer.reset();
    for (std::size_t i = 0; i < n; ++i) {
      auto& o = m.cpm.cpmParameters.perceivedObjectContainer->at(i);
      if ((i + static_cast<std::size_t>(k)) % 3 == 0) o.classification.reset();
    }
    return m;
  }
  auto m = testkit::bench::make_v2(n);
  auto& containers = m.payload.cpmContainers;
  if (k % 5 != 0) std::erase_if(containers, [](const v2::WrappedCpmContainer& c) { return c.containerId == 3; });
  for (auto& c : containers)
    if (auto* po = std::get_if<v2::PerceivedObjectContainer>(&c.containerData))
      for (std::size_t i = 0; i < po->perceivedObjects.size(); ++i) {
        auto& o = po->perceivedObjects[i];
        const auto j = i + static_cast<std::size_t>(k);
        if (j % 3 == 0) o.velocity.reset();
        if (j % 2 == 0) o.sensorIdList = v2::SequenceOfIdentifier1B{1, static_cast<std::int64_t>(j % 7)};
      }
  return m;
}

class ReusingDecode : public ::testing::TestWithParam<int> {};

TEST_P(ReusingDecode, AllocatesNothingOnceWarmOnAStreamWhosePartsComeAndGo) {
  const int version = GetParam();
  std::vector<Bytes> stream;
  std::vector<Message> expected;
  for (int k = 0; k < 40; ++k) {
    auto m = stream_message(version, k);
    auto e = encode(m);
    ASSERT_TRUE(e) << e.error->to_string();
    // (a v2 message that the CDD 4.x dialect reads too is left out: its warning is text)
    if (auto d = decode(*e.bytes); d && d.warnings.empty()) {
      expected.push_back(std::move(m));
      stream.push_back(std::move(*e.bytes));
    }
  }
  ASSERT_GE(stream.size(), 30u);
  Message into;
  std::uint64_t per_pass[3] = {};
  for (auto& allocations : per_pass) {
    const auto before = testkit::counting::allocations.load();
    for (std::size_t k = 0; k < stream.size(); ++k) {
      auto r = decode(stream[k], into);
      ASSERT_TRUE(r) << r.error->to_string();
      ASSERT_TRUE(r.warnings.empty()) << r.warnings.front().to_string();
      ASSERT_EQ(into, expected[k]) << "message " << k;
    }
    allocations = testkit::counting::allocations.load() - before;
  }
  EXPECT_GT(per_pass[0], 0u);  // (the counting works: the first pass builds the storage)
  EXPECT_EQ(per_pass[2], 0u) << "allocations in the third pass over the stream";
}

INSTANTIATE_TEST_SUITE_P(Versions, ReusingDecode, ::testing::Values(1, 2),
                         [](const auto& info) { return "v" + std::to_string(info.param); });

}  // namespace
