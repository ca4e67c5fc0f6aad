#include "cpm/reference/irsu/metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace cpm::reference;
using namespace cpm::reference::irsu;

namespace {

scene::Scenario two_users() {
  scene::Scenario s;
  s.name = "test";
  s.duration_s = 10;
  for (const char* n : {"walker", "car"}) {
    scene::RoadUser u;
    u.name = n;
    u.kind = std::string(n) == "car" ? scene::Kind::car : scene::Kind::pedestrian;
    s.road_users.push_back(u);
  }
  return s;
}

TruthState truth(int user, scene::Kind k, double x, double y) { return {user, k, {x, y}, {0, 0}}; }

Track track(std::uint64_t label, scene::Kind k, double x, double y, double var = 0.09) {
  Track t;
  t.label = label;
  t.kind = k;
  t.state << x, y, 0, 0;
  t.position_covariance = var * Eigen::Matrix2d::Identity();
  return t;
}

MetricsOptions exact() {
  MetricsOptions o;
  o.rtk_sigma_m = 0;  // the hand-computed figures below need noise-free truth
  return o;
}

}  // namespace

TEST(Associate, NearestOfTheSameClassWithinTheGateEachTrackOnce) {
  const std::vector<TruthState> truth_now{truth(0, scene::Kind::pedestrian, 10, 0),
                                          truth(1, scene::Kind::pedestrian, 10.5, 0)};
  const std::vector<Track> tracks{track(7, scene::Kind::pedestrian, 10.4, 0), track(8, scene::Kind::car, 10, 0),
                                  track(9, scene::Kind::pedestrian, 14, 0)};
  const auto m = associate(truth_now, tracks, 1.5);
  ASSERT_EQ(m.size(), 2u);
  EXPECT_EQ(m[1], 0);   // the nearer pair first: 0.1 m
  EXPECT_EQ(m[0], -1);  // the car is not a pedestrian's track, the third is 4 m away
}

TEST(Associate, ARoadUserKeepsItsTrackWhileThatIsWithinTheGate) {
  const std::vector<TruthState> truth_now{truth(0, scene::Kind::pedestrian, 10, 0),
                                          truth(1, scene::Kind::pedestrian, 10.6, 0)};
  // Track 7 is nearer to road user 1 now, but road user 0 had it: two tracks passing close.
  const std::vector<Track> tracks{track(7, scene::Kind::pedestrian, 10.5, 0),
                                  track(8, scene::Kind::pedestrian, 10.2, 0)};
  EXPECT_EQ(associate(truth_now, tracks, 1.5), (std::vector<int>{1, 0}));
  EXPECT_EQ(associate(truth_now, tracks, 1.5, {7, 8}), (std::vector<int>{0, 1}));
  // Beyond the gate the old pairing goes.
  EXPECT_EQ(associate(truth_now, tracks, 0.45, {8, 0}), (std::vector<int>{1, 0}));
}

TEST(Metrics, RmseAndNeesOfAConstantErrorPerBand) {
  const auto sc = two_users();
  MetricsRecorder rec(sc, exact());
  for (int k = 0; k <= 20; ++k) {
    Step s;
    s.t_s = k * 0.1;
    s.truth = {truth(0, scene::Kind::pedestrian, 8, 0), truth(1, scene::Kind::car, 30, 0)};
    s.tracks = {track(1, scene::Kind::pedestrian, 8.3, 0), track(2, scene::Kind::car, 30, 0.4, 0.16)};
    rec.add(s);
  }
  const auto m = rec.finish();
  // Samples at t = 0, 1, 2 s: 3 per road user.
  EXPECT_EQ(m.samples, 6);
  EXPECT_EQ(m.missed, 0);
  EXPECT_NEAR(m.rmse_m, std::sqrt((3 * 0.09 + 3 * 0.16) / 6), 1e-9);
  EXPECT_NEAR(m.mean_nees, 1.0, 1e-9);  // 0.3^2 / 0.09 and 0.4^2 / 0.16
  ASSERT_EQ(m.bands.size(), 7u);
  EXPECT_EQ(m.bands[1].samples, 3);  // 5 .. 10 m: the walker
  EXPECT_NEAR(m.bands[1].rmse_m, 0.3, 1e-9);
  EXPECT_EQ(m.bands[4].samples, 0);  // 22 .. 30 m: none; 30 .. 45: the car
  EXPECT_EQ(m.bands[5].samples, 3);
  EXPECT_EQ(m.bands[5].from_m, 30);
  EXPECT_NEAR(m.bands[5].rmse_m, 0.4, 1e-9);
  EXPECT_EQ(m.road_users[0].label_switches, 0);
  EXPECT_EQ(m.false_track_steps, 0);
}

TEST(Metrics, AnUntrackedSampleIsMissedNotAnError) {
  const auto sc = two_users();
  MetricsRecorder rec(sc, exact());
  Step s;
  s.truth = {truth(0, scene::Kind::pedestrian, 8, 0)};
  s.tracks = {track(1, scene::Kind::pedestrian, 12, 0)};  // 4 m away: not the walker's
  rec.add(s);
  const auto m = rec.finish();
  EXPECT_EQ(m.samples, 1);
  EXPECT_EQ(m.missed, 1);
  EXPECT_EQ(m.rmse_m, 0.0);
  EXPECT_EQ(m.false_track_steps, 1);
}

TEST(Metrics, DetectionRangeIsWhereAnApproachingRoadUserIsFirstTracked) {
  const auto sc = two_users();
  MetricsRecorder rec(sc, exact());
  for (int k = 0; k < 30; ++k) {
    Step s;
    s.t_s = k * 0.1;
    const double x = 40 - k;  // walks in from 40 m (fast: a test)
    s.truth = {truth(0, scene::Kind::pedestrian, x, 0), truth(1, scene::Kind::car, 20, 0)};
    if (x <= 22) s.tracks.push_back(track(5, scene::Kind::pedestrian, x, 0));
    s.tracks.push_back(track(6, scene::Kind::car, 20, 0));
    rec.add(s);
  }
  const auto m = rec.finish();
  ASSERT_TRUE(m.road_users[0].detection_range_m);
  EXPECT_NEAR(*m.road_users[0].detection_range_m, 22, 1e-9);
  EXPECT_NEAR(*m.road_users[0].first_tracked_s, 1.8, 1e-9);
  EXPECT_TRUE(m.road_users[0].approached);
  EXPECT_FALSE(m.road_users[1].approached);  // tracked where it was from the start
}

TEST(Metrics, ALabelThatChangesCountsAsASwitch) {
  const auto sc = two_users();
  MetricsRecorder rec(sc, exact());
  for (int k = 0; k < 6; ++k) {
    Step s;
    s.t_s = k * 0.1;
    s.truth = {truth(0, scene::Kind::pedestrian, 10, 0)};
    if (k != 2) s.tracks = {track(k < 4 ? 3 : 4, scene::Kind::pedestrian, 10, 0)};  // a gap keeps the label
    rec.add(s);
  }
  const auto m = rec.finish();
  EXPECT_EQ(m.road_users[0].label_switches, 1);
  EXPECT_EQ(m.road_users[0].labels, (std::vector<std::uint64_t>{3, 4}));
  EXPECT_EQ(m.road_users[0].tracked_steps, 5);
  EXPECT_EQ(m.road_users[0].present_steps, 6);
}
