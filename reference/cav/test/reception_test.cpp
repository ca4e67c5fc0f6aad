// Reception: a real IRSU's radio frames taken apart, decoded and made Gaussians.
#include "cpm/reference/cav/reception.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "cpm/capture/its_frame.hpp"
#include "cpm/reference/irsu/radio.hpp"
#include "scenarios.hpp"

using namespace cpm::reference;
using namespace cpm::reference::cav;

class IrsuReception : public ::testing::TestWithParam<int> {};

// Every object of every CPM of the figure-eight's first 10 s, transformed into the local frame
// (whose origin is the IRSU's surveyed position), lies at the walker's true position.
TEST_P(IrsuReception, TheIrsuCpmsObjectsLandAtTheTruth) {
  auto sc = test::bundled("carpark-figure-eight");
  sc.duration_s = 10;
  irsu::IrsuOptions io;
  io.cpm_version = GetParam();
  irsu::Irsu irsu(sc, io);
  const LocalFrame local(io.latitude_deg, io.longitude_deg);
  const Pose receiver = make_pose(0, 0, 0, 1e-3, 1e-3);  // at the local frame's origin
  int received = 0, objects = 0;
  double sum2 = 0, worst = 0;
  while (!irsu.done()) {
    const irsu::Step s = irsu.step();
    for (const auto& c : s.cpms) {
      const auto r = receive(irsu::radio_frame(c, io), local);
      ASSERT_TRUE(r) << r.error->to_string();
      ++received;
      EXPECT_EQ(r.value->version, GetParam());
      EXPECT_EQ(r.value->station_id, io.station_id);
      EXPECT_EQ(r.value->station, cpm::OriginatingStation::rsu);
      // The surveyed position (to the DE's 1e-7 deg) with a centimetre-level ellipse, yaw 0.
      EXPECT_LT(r.value->sensing.mean.head<2>().norm(), 0.02);
      EXPECT_LT(std::sqrt(r.value->sensing.cov(0, 0)), 0.02);
      EXPECT_EQ(r.value->sensing.mean(2), 0);
      EXPECT_LT(std::sqrt(r.value->sensing.cov(2, 2)), 1e-3);
      if (GetParam() == 2) {
        const double its0 = static_cast<double>(cpm::capture::its_time_ms({io.start_unix_s, 0})) / 1000;
        EXPECT_NEAR(generation_time_its_s(*r.value, its0 + s.t_s), its0 + s.t_s, 1e-3);
      }
      ASSERT_EQ(s.truth.size(), 1u);
      for (const auto& o : r.value->objects) {
        ++objects;
        EXPECT_EQ(o.cls, RoadUserClass::pedestrian);
        EXPECT_TRUE(o.classified);
        EXPECT_TRUE(o.id.has_value());
        ASSERT_TRUE(o.velocity_known);
        const Pose g = transform_unscented(receiver, r.value->sensing, o.pose);
        const double e = (g.mean.head<2>() - s.truth[0].position_m).norm();
        sum2 += e * e;
        worst = std::max(worst, e);
        // The CPM's velocity is the track's: the walker's 1.4 m/s.
        EXPECT_NEAR(o.velocity_mps.norm(), 1.4, 0.5) << "t " << s.t_s;
        // The covariance there holds the CPM's position confidence (a few cm at least).
        EXPECT_GT(g.cov(0, 0), 1e-4);
      }
    }
  }
  const double rmse = std::sqrt(sum2 / std::max(1, objects));
  RecordProperty("cpms", received);
  RecordProperty("objects", objects);
  RecordProperty("rmse_mm", static_cast<int>(rmse * 1000));
  RecordProperty("worst_mm", static_cast<int>(worst * 1000));
  std::printf("v%d: %d CPMs, %d objects, RMSE %.3f m, worst %.3f m\n", GetParam(), received, objects, rmse, worst);
  // A CPM at least every second, the walker (once confirmed) in one at least every 0.5 s.
  EXPECT_GE(received, 25);
  EXPECT_GE(objects, 15);
  EXPECT_LT(rmse, 0.25);
  EXPECT_LT(worst, 0.5);
}

INSTANTIATE_TEST_SUITE_P(Versions, IrsuReception, ::testing::Values(1, 2),
                         [](const auto& i) { return "v" + std::to_string(i.param); });

namespace {

/// One real CPM with the walker (v2), from the IRSU.
irsu::SentCpm a_cpm(const irsu::IrsuOptions& io) {
  auto sc = test::bundled("carpark-figure-eight");
  sc.duration_s = 3;
  irsu::Irsu irsu(sc, io);
  irsu::SentCpm last;
  while (!irsu.done())
    for (auto& c : irsu.step().cpms) last = c;
  EXPECT_FALSE(last.uper.empty());
  return last;
}

}  // namespace

TEST(ReceptionErrors, ACorruptedFrameIsAnErrorWithAMessage) {
  const irsu::IrsuOptions io;
  const LocalFrame local(io.latitude_deg, io.longitude_deg);
  const irsu::SentCpm c = a_cpm(io);
  const auto frame = irsu::radio_frame(c, io);
  ASSERT_TRUE(receive(frame, local));

  // Cut inside the GeoNetworking headers.
  const auto cut = receive(std::span(frame).first(30), local);
  ASSERT_FALSE(cut);
  ASSERT_TRUE(cut.error);
  EXPECT_EQ(cut.error->kind, ReceptionError::Kind::not_its);
  EXPECT_FALSE(cut.error->message.empty());

  // Half the CPM: GN/BTP parse, the decoder finds it truncated.
  cpm::capture::FrameSpec spec;
  const cpm::Bytes half(c.uper.begin(), c.uper.begin() + static_cast<long>(c.uper.size() / 2));
  spec.payload = half;
  const auto trunc = receive(cpm::capture::its_frame(spec), local);
  ASSERT_FALSE(trunc);
  EXPECT_EQ(trunc.error->kind, ReceptionError::Kind::undecodable);
  EXPECT_FALSE(trunc.error->message.empty());
  EXPECT_EQ(trunc.error->to_string().rfind("undecodable: ", 0), 0u) << trunc.error->to_string();

  // A protocol version that is neither CPM: the decoder names the field.
  cpm::Bytes v9 = c.uper;
  v9[0] = 9;
  spec.payload = v9;
  const auto bad = receive(cpm::capture::its_frame(spec), local);
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.error->kind, ReceptionError::Kind::undecodable);
  EXPECT_FALSE(bad.error->path.empty()) << bad.error->to_string();

  // Another BTP port: not a CPM.
  spec.payload = c.uper;
  spec.btp_port = 2001;
  const auto cam = receive(cpm::capture::its_frame(spec), local);
  ASSERT_FALSE(cam);
  EXPECT_EQ(cam.error->kind, ReceptionError::Kind::not_cpm);
}

TEST(ReceptionErrors, AV1GenerationTimeIsTheOneNearestTheReceiversClock) {
  cav::Reception r;
  r.version = 1;
  r.reference_time_s = 12.345;  // generationDeltaTime
  const double its = 65.536 * 10000 + 12.4;
  EXPECT_NEAR(generation_time_its_s(r, its), 65.536 * 10000 + 12.345, 1e-9);
  // Across the wrap: the receiver is just past it, the CPM from just before.
  r.reference_time_s = 65.5;
  EXPECT_NEAR(generation_time_its_s(r, 65.536 * 10000 + 0.02), 65.536 * 10000 - 0.036, 1e-9);
}
