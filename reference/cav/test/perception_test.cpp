// The CAV's perception from the IRSU's CPMs, end to end: accuracy in the global frame, the
// CAV's localisation in the covariance, its own footprint, coasting without CPMs.
#include "cpm/reference/cav/perception.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <set>
#include <stdexcept>

#include "chain.hpp"
#include "scenarios.hpp"

using namespace cpm::reference;
using namespace cpm::reference::cav;
using namespace cpm::reference::cav::test;

namespace {

scene::Scenario figure_eight(double seconds) {
  auto sc = bundled("carpark-figure-eight");
  sc.duration_s = seconds;
  return sc;
}

/// Mean of the walker's track position covariance trace over steps in [from, to).
double mean_trace(const std::vector<ChainStep>& run, double from, double to) {
  double sum = 0;
  int n = 0;
  for (const auto& s : run) {
    if (s.t_s < from - 1e-9 || s.t_s >= to - 1e-9 || s.truth.empty()) continue;
    if (const Track* t = nearest(s.perception, RoadUserClass::pedestrian, s.truth[0].position_m, 1.5)) {
      sum += t->cov.topLeftCorner<2, 2>().trace();
      ++n;
    }
  }
  EXPECT_GT(n, 0);
  return sum / std::max(1, n);
}

/// The walker's track against the truth from 2 s on (the IRSU confirms, then broadcasts, then
/// the CAV's filter births).
struct WalkerScore {
  int steps = 0, tracked = 0, with_other = 0;
  double rmse = 0;
  std::set<std::uint64_t> labels;
};

WalkerScore score(const std::vector<ChainStep>& run) {
  WalkerScore w;
  double sum2 = 0;
  for (const auto& s : run) {
    if (s.t_s < 2.0) continue;
    ++w.steps;
    const Track* t = nearest(s.perception, RoadUserClass::pedestrian, s.truth[0].position_m, 1.5);
    if (t) {
      sum2 += (t->state.head<2>() - s.truth[0].position_m).squaredNorm();
      ++w.tracked;
      w.labels.insert(t->label);
    }
    if (s.perception.tracks.size() > (t ? 1u : 0u)) ++w.with_other;
  }
  w.rmse = std::sqrt(sum2 / std::max(1, w.tracked));
  return w;
}

}  // namespace

class WalkerTrack : public ::testing::TestWithParam<int> {};

// The figure-eight's walker over the whole 60 s, CPM v1 and v2: one pedestrian track at the truth.
TEST_P(WalkerTrack, LandsAtTheTruthInTheGlobalFrame) {
  ChainOptions o;
  o.cpm_version = GetParam();
  const WalkerScore w = score(run_chain(figure_eight(60), o));
  std::printf("v%d: walker tracked %d of %d steps, RMSE %.3f m, %zu label(s), %d steps with another track\n",
              GetParam(), w.tracked, w.steps, w.rmse, w.labels.size(), w.with_other);
  RecordProperty("rmse_mm", static_cast<int>(w.rmse * 1000));
  EXPECT_GE(w.tracked, w.steps * 98 / 100);
  EXPECT_LT(w.rmse, 0.3);
  EXPECT_LE(w.labels.size(), 2u);
  EXPECT_LE(w.with_other, w.steps / 50);
}

INSTANTIATE_TEST_SUITE_P(Versions, WalkerTrack, ::testing::Values(1, 2),
                         [](const auto& i) { return "v" + std::to_string(i.param); });

// A third of the frames lost: the held reports (1 s) and coasting bridge most gaps; two lost
// CPMs with the walker in a row (1.5 s) lose it for a few steps, under the same label.
TEST(Perception, TheWalkerIsKeptThroughLostFrames) {
  ChainOptions o;
  o.link.loss_probability = 0.3;
  o.link.seed = 9;
  const WalkerScore w = score(run_chain(figure_eight(30), o));
  std::printf("30%% loss: walker tracked %d of %d steps, RMSE %.3f m, %zu label(s)\n", w.tracked, w.steps, w.rmse,
              w.labels.size());
  EXPECT_GE(w.tracked, w.steps * 85 / 100);
  EXPECT_LT(w.rmse, 0.4);
  EXPECT_LE(w.labels.size(), 2u);
}

// The alternative PerceptionOptions::pose_in_measurements documents: the CAV's pose error as
// measurement noise makes the filter lag the walker.
TEST(Perception, ThePoseErrorAsMeasurementNoiseLags) {
  ChainOptions o;
  const WalkerScore a = score(run_chain(figure_eight(30), o));
  o.perception.pose_in_measurements = true;
  const WalkerScore b = score(run_chain(figure_eight(30), o));
  std::printf("walker RMSE %.3f m (pose uncertainty added to the tracks), %.3f m (in the measurements)\n", a.rmse,
              b.rmse);
  EXPECT_GT(b.rmse, 1.5 * a.rmse);
}

// The same run (same seeds) with a good and a poor localisation: the poor one's pose
// uncertainty (rotated over the 15 m to the walker by its heading sigma) is in the track.
TEST(Perception, AWorseLocalisationGivesALargerCovariance) {
  ChainOptions good, poor;
  good.localisation.correction_period_s = poor.localisation.correction_period_s = 1.0;
  poor.localisation.sigma_corrected_m = 0.5;
  poor.localisation.sigma_corrected_heading_deg = 2.0;
  const auto a = run_chain(figure_eight(8), good), b = run_chain(figure_eight(8), poor);
  const double ta = mean_trace(a, 3, 8), tb = mean_trace(b, 3, 8);
  std::printf("walker track position variance (trace): %.4f m^2 good, %.4f m^2 poor localisation\n", ta, tb);
  EXPECT_GT(tb, 2 * ta);
}

// No correction for 10 s with a fast-growing error, then one: the measurements' covariance
// drops at once, the track's within a second.
TEST(Perception, ACorrectionShrinksTheCovariance) {
  ChainOptions o;
  o.localisation.correction_period_s = 0;
  o.localisation.correction_times_s = {10.0};
  o.localisation.position_random_walk_m_per_sqrt_s = 0.3;
  o.localisation.heading_random_walk_deg_per_sqrt_s = 1.0;
  const auto run = run_chain(figure_eight(12), o);
  auto measurement_trace = [&](double t) {
    for (const auto& s : run)
      if (std::abs(s.t_s - t) < 1e-6)
        for (const auto& m : s.perception.measurements)
          if (m.cls == RoadUserClass::pedestrian) return m.cov.trace();
    return -1.0;
  };
  // The last step before the correction and the first after it that carry the walker.
  double before = -1, after = -1;
  for (int k = 99; k > 80 && before < 0; --k) before = measurement_trace(k * 0.1);
  for (int k = 100; k < 110 && after < 0; ++k) after = measurement_trace(k * 0.1);
  ASSERT_GT(before, 0);
  ASSERT_GT(after, 0);
  const double track_before = mean_trace(run, 9.5, 10.0), track_after = mean_trace(run, 11.0, 12.0);
  std::printf("measurement variance %.4f -> %.4f m^2, track %.4f -> %.4f m^2 at the correction\n", before, after,
              track_before, track_after);
  EXPECT_LT(after, before / 3);
  EXPECT_LT(track_after, track_before / 2);
}

namespace {

/// A hand-made RSU reception at the local origin: objects East/North of it.
Reception rsu_reception(double its_s, std::vector<std::pair<Eigen::Vector2d, RoadUserClass>> objects) {
  Reception r;
  r.version = 2;
  r.station_id = 7;
  r.station = cpm::OriginatingStation::rsu;
  r.sensing = make_pose(0, 0, 0, 0.01, 0.001);
  r.reference_time_s = its_s;
  int id = 1;
  for (const auto& [p, cls] : objects) {
    ReceivedObject o;
    o.id = id++;
    o.cls = cls;
    o.classified = true;
    o.pose = make_pose(p.x(), p.y(), 0, 0.1, 180);
    o.velocity_known = true;
    o.velocity_cov = Eigen::Matrix2d::Identity() * 0.01;
    r.objects.push_back(o);
  }
  return r;
}

}  // namespace

// The IRSU reports the CAV (a car at the CAV's position) and its driver beside it (a
// pedestrian within the margin); both are dropped, the walker 10 m ahead is tracked.
TEST(Perception, ObjectsOnTheCavItselfAreRemoved) {
  const PerceptionOptions po;
  Perception p(po);
  const Pose cav = make_pose(20, 5, 90, 0.1, 0.5);  // facing north
  for (int k = 0; k < 20; ++k) {
    const double t = k * 0.1;
    const auto r = rsu_reception(po.its_time_at_zero_s + t, {{{20.1, 5.2}, RoadUserClass::vehicle},
                                                             {{21.2, 4.0}, RoadUserClass::pedestrian},
                                                             {{20, 15}, RoadUserClass::pedestrian}});
    const auto s = p.step(t, std::span(&r, 1), cav, Footprint{4.5, 1.8, 0});
    ASSERT_EQ(s.measurements.size(), 3u);
    EXPECT_TRUE(s.measurements[0].own);
    EXPECT_TRUE(s.measurements[1].own);  // 1.2 m to the right: inside the 0.9 m half-width + 0.5 m
    EXPECT_FALSE(s.measurements[2].own);
    // The walker ahead is 10 m forward in the CAV's frame (x forward).
    EXPECT_NEAR(s.measurements[2].in_cav_frame.x(), 10, 0.05);
    EXPECT_NEAR(s.measurements[2].in_cav_frame.y(), 0, 0.05);
    if (k < 3) continue;
    ASSERT_EQ(s.tracks.size(), 1u) << "t " << t;
    EXPECT_EQ(s.tracks[0].cls, RoadUserClass::pedestrian);
    EXPECT_NEAR(s.tracks[0].state(1), 15, 0.1);
  }
}

// Without CPMs tracks are fed their last reports for a while, coast on their prediction, then
// die; labels stay unique over classes.
TEST(Perception, WithoutReceptionsTracksCoastThenDie) {
  const PerceptionOptions po;
  Perception p(po);
  const Pose cav = make_pose(0, 0, 0, 0.1, 0.5);
  int k = 0;
  for (; k < 10; ++k) {
    const double t = k * 0.1;
    auto r = rsu_reception(po.its_time_at_zero_s + t,
                           {{{10 + 1.0 * t, 0}, RoadUserClass::pedestrian}, {{0, 10}, RoadUserClass::vehicle}});
    r.objects[0].velocity_mps << 1.0, 0;
    const auto s = p.step(t, std::span(&r, 1), cav);
    if (k >= 3) {
      ASSERT_EQ(s.tracks.size(), 2u);
      EXPECT_NE(s.tracks[0].label, s.tracks[1].label);  // both filters' first label is 1
    }
  }
  int coasting = 0, last_with_tracks = 0;
  double last_x = 0;
  for (; k < 40; ++k) {
    const auto s = p.step(k * 0.1, {}, cav);
    for (const auto& t : s.tracks) {
      if (t.coasted) ++coasting;
      if (t.cls == RoadUserClass::pedestrian) last_x = t.state(0);
    }
    if (!s.tracks.empty()) last_with_tracks = k;
  }
  std::printf("coasting reports %d, last track at step %d, walker predicted to x %.2f\n", coasting, last_with_tracks,
              last_x);
  // The held reports feed the filter for hold_s (1 s) more, then both tracks coast, then die.
  EXPECT_EQ(coasting, 2 * po.coast_steps);
  EXPECT_EQ(last_with_tracks, 9 + static_cast<int>(std::lround(po.hold_s / po.step_s)) + po.coast_steps);
  EXPECT_GT(last_x, 11.2);  // predicted on along its velocity
}

TEST(Perception, RefusesAStepThatIsNotTheFiltersPeriod) {
  PerceptionOptions po;
  po.step_s = 0.05;
  EXPECT_THROW(Perception{po}, std::invalid_argument);
}

// The CAV is the car of carpark-two-pedestrians-car, driving north past the IRSU at 5 m/s: the
// IRSU tracks it and broadcasts it; the CAV drops itself and tracks the two pedestrians.
TEST(Perception, TheCavDropsItselfFromTheIrsusCpms) {
  const auto sc = bundled("carpark-two-pedestrians-car");
  const auto& car = sc.road_users[2];
  ASSERT_EQ(car.kind, scene::Kind::car);
  ChainOptions o;
  o.footprint = {car.length_m, car.width_m, 0};
  o.cav_truth_at = [&](double t) {
    const auto st = car.at(t);
    if (!st.present) return Eigen::Vector3d(30, -40, std::numbers::pi / 2);  // waiting at its start
    return Eigen::Vector3d(st.position_m.x, st.position_m.y, st.heading_deg * std::numbers::pi / 180);
  };
  const auto run = run_chain(sc, o);
  int own = 0, vehicle_kept = 0, near_self = 0, pedestrians_tracked = 0, pedestrian_steps = 0;
  for (const auto& s : run) {
    for (const auto& m : s.perception.measurements) {
      if (m.own) ++own;
      if (!m.own && m.cls == RoadUserClass::vehicle) ++vehicle_kept;
    }
    for (const auto& t : s.perception.tracks)
      if ((t.state.head<2>() - s.cav_truth.head<2>()).norm() < 4) ++near_self;
    if (s.t_s < 3) continue;
    for (const auto& u : s.truth) {
      if (u.kind != scene::Kind::pedestrian) continue;
      ++pedestrian_steps;
      if (nearest(s.perception, RoadUserClass::pedestrian, u.position_m, 1.0)) ++pedestrians_tracked;
    }
  }
  std::printf(
      "own measurements dropped %d, vehicle measurements kept %d, tracks near the CAV %d, pedestrians "
      "tracked %d of %d\n",
      own, vehicle_kept, near_self, pedestrians_tracked, pedestrian_steps);
  EXPECT_GE(own, 10);  // the IRSU did report the car (about every 0.8 s)
  EXPECT_EQ(vehicle_kept, 0);
  EXPECT_EQ(near_self, 0);
  EXPECT_GE(pedestrians_tracked, pedestrian_steps * 9 / 10);
}

// One report, then none: it is fed for hold_s, moved along its velocity, its k-th use with
// k (k - 1) times its object covariance; then it is gone.
TEST(Perception, AHeldReportIsFedWithAGrowingCovariance) {
  const PerceptionOptions po;
  Perception p(po);
  const Pose cav = make_pose(0, 0, 0, 1e-3, 1e-3);
  auto r = rsu_reception(po.its_time_at_zero_s, {{{10, 0}, RoadUserClass::pedestrian}});
  r.objects[0].velocity_mps << 1.0, 0;
  r.objects[0].velocity_cov.setZero();
  EXPECT_NEAR(p.step(0, std::span(&r, 1), cav).measurements.at(0).tracker_cov(0, 0), 0.01 + 1e-4, 1e-6);
  int k = 1;
  for (; k <= 10; ++k) {
    const auto s = p.step(k * 0.1, {}, cav);
    ASSERT_EQ(s.measurements.size(), 1u) << "step " << k;
    const auto& m = s.measurements[0];
    EXPECT_EQ(m.uses, k + 1);
    EXPECT_NEAR(m.report_age_s, k * 0.1, 1e-6);
    EXPECT_NEAR(m.position.x(), 10 + k * 0.1, 1e-3);
    // The object's 0.1 m inflated; the RSU's 0.01 m, which the transform adds, is not.
    EXPECT_NEAR(m.tracker_cov(0, 0), 0.01 * (k + 1) * k + 1e-4, 1e-6);
  }
  EXPECT_TRUE(p.step(k * 0.1, {}, cav).measurements.empty());  // older than hold_s
}

// The walker as the CAV must place it in its believed frame, R(theta_hat) R(theta)^T (p - t) +
// t_hat, against the track: the track's position covariance covers that error.
TEST(Perception, TheTrackCovarianceCoversTheRelativeError) {
  ChainOptions o;
  o.localisation.sigma_corrected_m = 0.3;
  o.localisation.sigma_corrected_heading_deg = 1.5;
  const auto run = run_chain(figure_eight(60), o);
  double sum = 0;
  int n = 0;
  for (const auto& s : run) {
    if (s.t_s < 2.0) continue;
    const Eigen::Vector2d d = s.truth[0].position_m - s.cav_truth.head<2>();
    const double a = s.cav.mean(2) - s.cav_truth(2);
    const Eigen::Vector2d rel = Eigen::Rotation2Dd(a) * d + s.cav.mean.head<2>();
    const Track* t = nearest(s.perception, RoadUserClass::pedestrian, rel, 2.0);
    if (!t) continue;
    const Eigen::Vector2d e = t->state.head<2>() - rel;
    sum += e.dot(t->cov.topLeftCorner<2, 2>().ldlt().solve(e));
    ++n;
  }
  const double nees = sum / std::max(1, n);
  std::printf("walker relative to the CAV's belief: mean NEES %.2f over %d steps (2 dof)\n", nees, n);
  RecordProperty("mean_nees_x100", static_cast<int>(nees * 100));
  EXPECT_GT(n, 500);
  EXPECT_LT(nees, 4.0);
  EXPECT_GT(nees, 0.5);
}
