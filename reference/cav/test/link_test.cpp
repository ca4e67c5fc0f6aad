// The V2X link: latency, order, seeded loss, the disabled link, the IRSU's framing.
#include "cpm/reference/cav/link.hpp"

#include <gtest/gtest.h>

#include <unistd.h>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include "cpm/capture/its_packet.hpp"
#include "cpm/reference/irsu/radio.hpp"
#include "cpm/reference/irsu/run.hpp"
#include "scenarios.hpp"

using namespace cpm::reference;
using namespace cpm::reference::cav;
using cpm::capture::Bytes;

namespace {
Bytes bytes(std::uint8_t tag) { return Bytes{tag, 1, 2, 3}; }
cpm::capture::Timestamp at(double unix_s) { return irsu::capture_timestamp(unix_s); }
}  // namespace

TEST(Link, AFrameArrivesAfterTheLatencyAndOnlyOnce) {
  V2xLink link({.latency_s = 0.05});
  EXPECT_TRUE(link.send(bytes(7), 1.0, at(100)));
  EXPECT_TRUE(link.deliver(1.04).empty());
  const auto d = link.deliver(1.05);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].frame, bytes(7));
  EXPECT_DOUBLE_EQ(d[0].sent_s, 1.0);
  EXPECT_DOUBLE_EQ(d[0].arrival_s, 1.05);
  EXPECT_TRUE(link.deliver(2.0).empty());
}

TEST(Link, FramesAreDeliveredInOrderOfArrivalThenOfSending) {
  V2xLink link;
  link.send(bytes(1), 0.0, at(100));
  link.send(bytes(2), 0.1, at(100.1));
  link.send(bytes(3), 0.1, at(100.1));
  link.send(bytes(4), 0.2, at(100.2));
  const auto first = link.deliver(0.125);
  ASSERT_EQ(first.size(), 3u);
  EXPECT_EQ(first[0].frame[0], 1);
  EXPECT_EQ(first[1].frame[0], 2);
  EXPECT_EQ(first[2].frame[0], 3);
  const auto rest = link.deliver(10);
  ASSERT_EQ(rest.size(), 1u);
  EXPECT_EQ(rest[0].frame[0], 4);
  EXPECT_EQ(link.on_air().size(), 4u);
}

TEST(Link, LossesFollowTheProbabilityAndTheSeed) {
  auto pattern = [](std::uint64_t seed) {
    V2xLink link({.loss_probability = 0.3, .seed = seed});
    std::vector<bool> got;
    for (int i = 0; i < 10000; ++i) got.push_back(link.send(bytes(0), i * 0.1, at(100 + i * 0.1)));
    EXPECT_EQ(link.on_air().size(), 10000u);  // lost frames were on the air all the same
    EXPECT_EQ(link.deliver(1e9).size(), 10000u - link.lost());
    return std::pair{got, link.lost()};
  };
  const auto [a, lost_a] = pattern(5);
  EXPECT_NEAR(static_cast<double>(lost_a) / 10000, 0.3, 0.015);  // 3.3 binomial sigmas
  EXPECT_EQ(pattern(5).first, a);
  EXPECT_NE(pattern(6).first, a);
}

TEST(Link, ADisabledLinkDeliversNothingButTheFramesAreOnTheAir) {
  V2xLink link({.enabled = false});
  for (int i = 0; i < 5; ++i) EXPECT_FALSE(link.send(bytes(static_cast<std::uint8_t>(i)), i * 0.1, at(100 + i)));
  EXPECT_TRUE(link.deliver(100).empty());
  EXPECT_EQ(link.on_air().size(), 5u);
  EXPECT_EQ(link.lost(), 0u);
  for (const auto& a : link.on_air()) EXPECT_FALSE(a.received);
}

TEST(Link, RefusesImpossibleOptions) {
  EXPECT_THROW(V2xLink({.latency_s = -0.01}), std::invalid_argument);
  EXPECT_THROW(V2xLink({.loss_probability = 1.5}), std::invalid_argument);
}

TEST(Link, AnIrsuCpmGoesOnTheAirAsTheIrsuFramesIt) {
  irsu::IrsuOptions io;
  irsu::SentCpm c;
  c.uper = {0x01, 0x02, 0x03, 0x04, 0x05};
  c.reference_its_ms = 700'000'000'123;
  c.capture_unix_s = 1780308000.102;
  V2xLink link;
  ASSERT_TRUE(link.send(c, io, 0.1));
  ASSERT_EQ(link.on_air().size(), 1u);
  EXPECT_EQ(link.on_air()[0].frame, irsu::radio_frame(c, io));
  EXPECT_EQ(link.on_air()[0].capture_time.seconds, 1780308000);
  EXPECT_NEAR(link.on_air()[0].capture_time.nanoseconds, 102'000'000, 1000);
  const auto d = link.deliver(0.2);
  ASSERT_EQ(d.size(), 1u);
  const auto p = cpm::capture::parse_its_packet(cpm::capture::linktype::ethernet, d[0].frame);
  ASSERT_TRUE(p) << p.message;
  EXPECT_EQ(p.packet->gn->header_name(), "SHB");
  EXPECT_EQ(p.packet->gn->source.address.station_type, 15);  // a roadside unit
  EXPECT_EQ(p.packet->gn->source.latitude, 482647000);
  EXPECT_EQ(Bytes(p.packet->payload.begin(), p.packet->payload.end()), c.uper);
  // The run's capture: the pcap header (nanosecond magic) and one record of the frame.
  const Bytes pcap = link.pcap();
  ASSERT_EQ(pcap.size(), 24u + 16u + d[0].frame.size());
  EXPECT_EQ(pcap[0], 0x4d);
  EXPECT_EQ(pcap[3], 0xa1);
}

// What the link records on the air is the run's cpm.pcap, byte for byte, lost frames included.
TEST(Link, TheFramesOnTheAirAreTheRunsCapture) {
  auto sc = test::bundled("carpark-figure-eight");
  sc.duration_s = 5;
  const auto dir = std::filesystem::temp_directory_path() / ("cav-link-test-" + std::to_string(::getpid()));
  irsu::RunOptions ro;
  ro.output = dir;
  ro.figures = false;
  irsu::run(sc, ro);
  std::ifstream f(dir / "cpm.pcap", std::ios::binary);
  const Bytes run_pcap((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  std::filesystem::remove_all(dir);

  const irsu::IrsuOptions io;
  irsu::Irsu irsu(sc, io);
  V2xLink link({.loss_probability = 0.5});
  while (!irsu.done()) {
    const auto s = irsu.step();
    for (const auto& c : s.cpms) link.send(c, io, s.t_s + 0.002);
  }
  EXPECT_GT(link.lost(), 0u);
  EXPECT_GT(link.on_air().size(), 10u);
  EXPECT_EQ(link.pcap(), run_pcap);
}
