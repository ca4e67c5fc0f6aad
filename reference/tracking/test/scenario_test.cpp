// The scenario generator, the filter over the Vo & Ma scenario and the crossing, and the
// multi-class front.
#include <gtest/gtest.h>

#include <map>
#include <set>
#include <stdexcept>

#include "cpm/reference/gm_phd.hpp"
#include "cpm/reference/multi_class.hpp"
#include "cpm/reference/ospa.hpp"
#include "cpm/reference/tracking_scenario.hpp"

using namespace cpm::reference;

namespace {

struct RunFigures {
  double mean_ospa = 0, mean_abs_card = 0;
  bool labels_unique = true;
};

RunFigures run_filter(const ScenarioRun& run) {
  GmPhdFilter f(run.spec.filter);
  RunFigures r;
  for (const auto& scan : run.scans) {
    const auto e = f.step(scan.measurements);
    std::vector<Eigen::Vector2d> x, y;
    for (const auto& t : scan.truth) x.push_back(t.state.head<2>());
    std::set<TrackLabel> labels;
    for (const auto& s : e) {
      y.push_back(s.state.head<2>());
      r.labels_unique = r.labels_unique && labels.insert(s.label).second;
    }
    r.mean_ospa += ospa(x, y, {100, 1});
    r.mean_abs_card += std::abs(cardinality_error(y.size(), x.size()));
  }
  r.mean_ospa /= run.scans.size();
  r.mean_abs_card /= run.scans.size();
  return r;
}

}  // namespace

// ---------------------------------------------------------------- generator

TEST(Scenario, SameSeedSameScansOtherSeedOtherScans) {
  const auto a = simulate(vo_ma_2006_spec(), 7), b = simulate(vo_ma_2006_spec(), 7), c = simulate(vo_ma_2006_spec(), 8);
  ASSERT_EQ(a.scans.size(), 100u);
  bool differ = false;
  for (std::size_t k = 0; k < a.scans.size(); ++k) {
    ASSERT_EQ(a.scans[k].measurements.size(), b.scans[k].measurements.size());
    for (std::size_t i = 0; i < a.scans[k].measurements.size(); ++i)
      ASSERT_EQ(a.scans[k].measurements[i], b.scans[k].measurements[i]);
    differ = differ || a.scans[k].measurements.size() != c.scans[k].measurements.size();
  }
  EXPECT_TRUE(differ);
}

TEST(Scenario, VoMaTruthBirthsSpawnAndClutterRate) {
  const auto run = simulate(vo_ma_2006_spec(), 3);
  const auto& first = run.scans.front();
  ASSERT_EQ(first.truth.size(), 2u);
  EXPECT_TRUE(first.truth[0].state.isApprox(TrackState(250, 250, 2.5, -11.5)));
  EXPECT_TRUE(first.truth[1].state.isApprox(TrackState(-250, -250, 11.5, -2.5)));
  EXPECT_EQ(first.t, 1.0);
  EXPECT_EQ(run.scans[64].truth.size(), 2u);  // k = 65
  const auto& spawn = run.scans[65];          // k = 66: target 3 appears at target 1's position
  ASSERT_EQ(spawn.truth.size(), 3u);
  EXPECT_EQ(spawn.truth[2].id, 3);
  EXPECT_EQ(spawn.truth[2].state.head<2>(), spawn.truth[0].state.head<2>());
  EXPECT_EQ(spawn.truth[2].state.tail<2>(), Eigen::Vector2d(-18, -7.5));
  // Process noise: the truth is not a straight line, but stays near it (0.1 m/s^2).
  const auto& last = run.scans.back().truth[0].state;
  const Eigen::Vector2d straight(250 + 99 * 2.5, 250 - 99 * 11.5);
  EXPECT_GT((last.head<2>() - straight).norm(), 0.0);
  EXPECT_LT((last.head<2>() - straight).norm(), 300.0);
  // Clutter: Poisson of mean 12.5e-6 * 2000^2 = 50 per scan (+ about 2.3 detections).
  double n = 0;
  for (const auto& s : run.scans) n += s.measurements.size();
  EXPECT_GT(n / 100, 48.0);
  EXPECT_LT(n / 100, 57.0);
}

TEST(Scenario, DetectionsWithoutClutterAreNearTheTruth) {
  auto spec = vo_ma_2006_spec();
  spec.filter.sensor.clutter_density = 0;
  spec.filter.sensor.p_detection = 1;
  const auto run = simulate(spec, 5);
  for (const auto& s : run.scans) {
    ASSERT_EQ(s.measurements.size(), s.truth.size()) << "k " << s.step;
    for (const auto& t : s.truth) {
      double best = 1e9;
      for (const auto& z : s.measurements) best = std::min(best, (z - t.state.head<2>()).norm());
      EXPECT_LT(best, 60.0);  // 10 m sigma: 6 sigma in two axes is not drawn in 235 detections
    }
  }
}

TEST(Scenario, RejectsBadSpecs) {
  auto s = vo_ma_2006_spec();
  s.targets[2].spawned_from = 9;
  EXPECT_THROW(simulate(s, 1), std::invalid_argument);
  s = vo_ma_2006_spec();
  s.targets[1].id = 1;
  EXPECT_THROW(simulate(s, 1), std::invalid_argument);
  s = vo_ma_2006_spec();
  s.targets[0].birth_step = 101;
  EXPECT_THROW(simulate(s, 1), std::invalid_argument);
  s = vo_ma_2006_spec();
  s.filter.sensor.sigma_position = -10;
  EXPECT_THROW(simulate(s, 1), std::invalid_argument);
}

// ---------------------------------------------------------------- Vo & Ma

TEST(VoMa2006, MeanOspaAndCardinalityErrorOfSeed1) {
  // Measured (2026, GCC 12 / libstdc++, Release): mean OSPA 19.48 m, mean |cardinality error|
  // 0.27. Bounds 1.5x: a regression (lost tracks, clutter tracks, a wrong update) moves them by
  // far more; std's distributions are the library's, so another library draws other scans.
  const auto r = run_filter(simulate(vo_ma_2006_spec(), 1));
  EXPECT_LT(r.mean_ospa, 29.0);
  EXPECT_LT(r.mean_abs_card, 0.40);
  // Not trivially small either: a filter that reported the truth would be near 0, ours cannot be
  // (it starts with no target, misses detections, and sigma = 10 m).
  EXPECT_GT(r.mean_ospa, 5.0);
  EXPECT_TRUE(r.labels_unique);
}

TEST(VoMa2006, MeanOspaAndCardinalityErrorOverSeeds) {
  // Measured over seeds 1..10: mean OSPA 18.41 m (16.91 .. 21.99), mean |cardinality error|
  // 0.232 (0.19 .. 0.31) (docs/tracking.md). Bounds: the mean x1.25, each seed x1.5 its worst.
  double ospa_sum = 0, card_sum = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const auto r = run_filter(simulate(vo_ma_2006_spec(), seed));
    EXPECT_LT(r.mean_ospa, 33.0) << "seed " << seed;
    EXPECT_LT(r.mean_abs_card, 0.47) << "seed " << seed;
    EXPECT_TRUE(r.labels_unique) << "seed " << seed;
    ospa_sum += r.mean_ospa, card_sum += r.mean_abs_card;
  }
  EXPECT_LT(ospa_sum / 10, 23.0);
  EXPECT_LT(card_sum / 10, 0.29);
}

// ---------------------------------------------------------------- crossing

TEST(Crossing, EachTargetKeepsItsLabelThroughTheCrossing) {
  // Two targets meet at (0, 0) at k = 21 at right angles. Before (k 5..15) and after (k 27..40)
  // the meeting, the estimate nearest each truth (within 30 m) must carry one label, the same
  // before and after, and the two targets' labels must differ. Over seeds 1..100 this holds for
  // 98 (docs/tracking.md); the assertion is on seeds 1..10.
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    auto l = crossing_labels(simulate(crossing_spec(), seed));
    auto& before = l.before;
    auto& after = l.after;
    auto& seen_after = l.steps_seen_after;
    for (int id : {1, 2}) {
      ASSERT_EQ(before[id].size(), 1u) << "seed " << seed << " target " << id;
      EXPECT_EQ(after[id], before[id]) << "seed " << seed << " target " << id;
      EXPECT_GE(seen_after[id], 10) << "seed " << seed << " target " << id;
    }
    EXPECT_NE(*before[1].begin(), *before[2].begin()) << "seed " << seed;
    EXPECT_TRUE(l.kept()) << "seed " << seed;  // what cpm-track-bench --crossing-labels counts
  }
}

// ---------------------------------------------------------------- multi-class

TEST(MultiClass, MeasurementsOfOneClassNeverMakeTracksInTheOther) {
  GmPhdParameters vehicle, pedestrian;
  vehicle.sensor.clutter_density = pedestrian.sensor.clutter_density = 1e-7;
  pedestrian.motion.sigma_v = 0.5;
  pedestrian.birth.sigma_velocity = 2;
  MultiClassTracker tracker({{RoadUserClass::vehicle, vehicle}, {RoadUserClass::pedestrian, pedestrian}});
  // A pedestrian walks alone for 10 s: the vehicle filter never holds a component.
  for (int k = 0; k < 10; ++k) {
    const std::vector<ClassifiedMeasurement> z{{RoadUserClass::pedestrian, Measurement(20 + 1.4 * k, 5)}};
    for (const auto& e : tracker.step(z)) EXPECT_EQ(e.cls, RoadUserClass::pedestrian);
    EXPECT_TRUE(tracker.filter(RoadUserClass::vehicle).mixture().empty()) << "k " << k;
  }
  // Then a car drives through the pedestrian's position: each filter keeps its own one track.
  std::vector<ClassifiedEstimate> last;
  for (int k = 10; k < 25; ++k) {
    const Measurement ped(20 + 1.4 * k, 5), car(-80 + 10.0 * (k - 10), 5);
    last = tracker.step(
        std::vector<ClassifiedMeasurement>{{RoadUserClass::pedestrian, ped}, {RoadUserClass::vehicle, car}});
    for (const auto& e : last) {
      const Measurement& own = e.cls == RoadUserClass::vehicle ? car : ped;
      EXPECT_LT((e.estimate.state.head<2>() - own).norm(), 15.0) << "k " << k << " " << to_string(e.cls);
    }
  }
  std::map<RoadUserClass, int> count;
  for (const auto& e : last) ++count[e.cls];
  EXPECT_EQ(count[RoadUserClass::vehicle], 1);
  EXPECT_EQ(count[RoadUserClass::pedestrian], 1);
  // Every component of each filter is near its own class's road user (none seeded by the other).
  for (const auto& c : tracker.filter(RoadUserClass::pedestrian).mixture())
    if (c.weight > 0.01) {
      EXPECT_LT(std::abs(c.mean(0) - (20 + 1.4 * 24)), 40.0);
    }
}

TEST(MultiClass, UnknownClassAndEmptyConfigurationThrow) {
  MultiClassTracker tracker({{RoadUserClass::vehicle, GmPhdParameters{}}});
  EXPECT_THROW(tracker.step(std::vector<ClassifiedMeasurement>{{RoadUserClass::cyclist, Measurement(0, 0)}}),
               std::invalid_argument);
  EXPECT_TRUE(tracker.filter(RoadUserClass::vehicle).mixture().empty());  // nothing stepped
  EXPECT_THROW(tracker.filter(RoadUserClass::animal), std::out_of_range);
  EXPECT_THROW(MultiClassTracker({}), std::invalid_argument);
}

TEST(MultiClass, OwnCovariancesReachTheFilterAndMayNotBeMixed) {
  GmPhdParameters p;
  p.sensor.sigma_position = 10;
  p.sensor.clutter_density = 1e-7;
  p.birth.sigma_position = 10;
  MultiClassTracker tracker({{RoadUserClass::pedestrian, p}});
  MultiClassTracker with_r_of_class({{RoadUserClass::pedestrian, p}});
  // A detector that knows its error is 5 cm: the track's position covariance follows it, not
  // the class's 10 m (what is left is the missed-detection term merged in).
  const MeasurementCovariance r = 0.0025 * MeasurementCovariance::Identity();
  std::vector<ClassifiedEstimate> e, e_class;
  for (int k = 0; k < 5; ++k) {
    e = tracker.step(std::vector<ClassifiedMeasurement>{{RoadUserClass::pedestrian, Measurement(10, 0), r}});
    e_class = with_r_of_class.step(std::vector<ClassifiedMeasurement>{{RoadUserClass::pedestrian, Measurement(10, 0)}});
  }
  ASSERT_EQ(e.size(), 1u);
  ASSERT_EQ(e_class.size(), 1u);
  EXPECT_LT(e[0].estimate.cov(0, 0), 0.5);
  EXPECT_GT(e[0].estimate.cov(0, 0), 0.0);
  EXPECT_GT(e_class[0].estimate.cov(0, 0), 10.0);
  EXPECT_THROW(tracker.step(std::vector<ClassifiedMeasurement>{{RoadUserClass::pedestrian, Measurement(10, 0), r},
                                                               {RoadUserClass::pedestrian, Measurement(20, 0)}}),
               std::invalid_argument);
}

TEST(MultiClass, ClassOfCpmViewNames) {
  EXPECT_EQ(road_user_class("vehicle/passengerCar"), RoadUserClass::vehicle);
  EXPECT_EQ(road_user_class("vru/pedestrian"), RoadUserClass::pedestrian);
  EXPECT_EQ(road_user_class("vru/pedestrian/road-worker"), RoadUserClass::pedestrian);
  EXPECT_EQ(road_user_class("person/pedestrian"), RoadUserClass::pedestrian);
  EXPECT_EQ(road_user_class("vru/bicyclistAndLightVruVehicle"), RoadUserClass::cyclist);
  EXPECT_EQ(road_user_class("person/cyclist"), RoadUserClass::cyclist);
  EXPECT_EQ(road_user_class("animal/unknown"), RoadUserClass::animal);
  EXPECT_EQ(road_user_class("vehicle/pedestrian"), RoadUserClass::pedestrian);  // v2 TrafficParticipantType
  EXPECT_EQ(road_user_class("vehicle/motorcycle"), RoadUserClass::vehicle);
  EXPECT_EQ(road_user_class("vru/motorcyclist/moped"), RoadUserClass::vehicle);
  EXPECT_EQ(road_user_class("vehicle/pedestrianX"), RoadUserClass::vehicle);  // whole words only
  EXPECT_EQ(road_user_class("group"), RoadUserClass::other);
  EXPECT_EQ(road_user_class("other/roadSideUnit"), RoadUserClass::other);
  EXPECT_EQ(road_user_class("unknown"), std::nullopt);
  EXPECT_EQ(road_user_class(""), std::nullopt);
}
