// Each stage of the GM-PHD filter alone, against hand-computed values, then the filter.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <set>
#include <stdexcept>

#include "cpm/reference/gm_phd.hpp"

using namespace cpm::reference;

namespace {

GmComponent component(double w, const TrackState& m, const TrackCovariance& p, TrackLabel label = 0) {
  GmComponent c;
  c.weight = w;
  c.mean = m;
  c.cov = p;
  c.label = label;
  return c;
}

TrackCovariance diag(double a, double b, double c, double d) {
  TrackCovariance p = TrackCovariance::Zero();
  p.diagonal() << a, b, c, d;
  return p;
}

template <class F>
void expect_invalid(F&& f, const std::string& needle) {
  try {
    f();
    ADD_FAILURE() << "no exception, expected one naming " << needle;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

}  // namespace

// ---------------------------------------------------------------- predictor

TEST(Predictor, MatchesHandComputedFmAndFPFtPlusQ) {
  // T = 2, sigma_v = 3: per axis Q = 9 [T^4/4 T^3/2; T^3/2 T^2] = 9 [4 4; 4 4] = 36 everywhere.
  CvPredictor pr(MotionModel{2.0, 3.0, 0.9});
  auto out = pr.predict(component(0.5, TrackState(1, 2, 3, 4), diag(1, 2, 3, 4), 7));
  EXPECT_NEAR(out.weight, 0.45, 1e-15);  // p_S w
  EXPECT_EQ(out.label, 7u);
  EXPECT_TRUE(out.mean.isApprox(TrackState(7, 10, 3, 4)));  // x + T vx, y + T vy
  TrackCovariance expected;
  // F P F^T: xx = 1 + T^2 * 3 = 13, x-vx = T * 3 = 6, yy = 2 + T^2 * 4 = 18, y-vy = 8; plus Q.
  expected << 49, 0, 42, 0,  //
      0, 54, 0, 44,          //
      42, 0, 39, 0,          //
      0, 44, 0, 40;
  EXPECT_LT((out.cov - expected).norm(), 1e-12) << out.cov;
  // A birth is predicted without p_S.
  EXPECT_NEAR(pr.predict(component(0.5, TrackState::Zero(), diag(1, 1, 1, 1)), false).weight, 0.5, 1e-15);
}

TEST(Predictor, RejectsBadParameters) {
  expect_invalid([] { CvPredictor(MotionModel{1, -1, 0.9}); }, "sigma_v");
  expect_invalid([] { CvPredictor(MotionModel{0, 5, 0.9}); }, "period_s");
  expect_invalid([] { CvPredictor(MotionModel{1, 5, 0}); }, "p_survival");
  expect_invalid([] { CvPredictor(MotionModel{1, 5, 1.5}); }, "p_survival");
  expect_invalid([] { CvPredictor(MotionModel{1, std::nan(""), 0.9}); }, "sigma_v");
}

// ---------------------------------------------------------------- updater

// The hand example's sensor (p_D 0.9, kappa 0.01) with R = sigma^2 I, and its predicted component:
// position variance 4, velocity variance 3, position-velocity covariance 2, per axis.
SensorModel hand_sensor(double sigma) {
  SensorModel s;
  s.sigma_position = sigma;
  s.p_detection = 0.9;
  s.clutter_density = 0.01;
  return s;
}
GmComponent hand_component() {
  TrackCovariance p;
  p << 4, 0, 2, 0,  //
      0, 4, 0, 2,   //
      2, 0, 3, 0,   //
      0, 2, 0, 3;
  return component(0.5, TrackState(0, 0, 1, -1), p, 11);
}

TEST(Updater, KalmanUpdateMatchesHandComputedValues) {
  PhdUpdater up(hand_sensor(2));  // R = 4 I
  const auto pred = hand_component();
  const std::vector<Measurement> z{Measurement(2, -4)};
  auto r = up.update({pred}, z);
  ASSERT_EQ(r.mixture.size(), 2u);
  // Missed detection: (1 - p_D) w, the predicted mean and covariance.
  EXPECT_NEAR(r.mixture[0].weight, 0.05, 1e-15);
  EXPECT_TRUE(r.mixture[0].mean.isApprox(pred.mean));
  EXPECT_EQ(r.mixture[0].label, 11u);
  // S = 4 + 4 = 8 I; K = P H^T S^-1: 0.5 on the positions, 0.25 on the velocities.
  const auto& d = r.mixture[1];
  EXPECT_LT((d.mean - TrackState(1, -2, 1.5, -2)).norm(), 1e-12) << d.mean.transpose();
  TrackCovariance pu;  // P - K S K^T: 4 - 2 = 2, 2 - 1 = 1, 3 - 0.5 = 2.5
  pu << 2, 0, 1, 0,    //
      0, 2, 0, 1,      //
      1, 0, 2.5, 0,    //
      0, 1, 0, 2.5;
  EXPECT_LT((d.cov - pu).norm(), 1e-12) << d.cov;
  EXPECT_EQ(d.label, 11u);
  // q = N(z; Hm, S) = exp(-(4 + 16) / (2 * 8)) / (2 pi 8); w' = p_D w q / (kappa + p_D w q).
  const double q = std::exp(-1.25) / (16 * std::numbers::pi);
  const double num = 0.9 * 0.5 * q;
  EXPECT_NEAR(d.weight, num / (0.01 + num), 1e-12);
  ASSERT_EQ(r.explained.size(), 1u);
  EXPECT_NEAR(r.explained[0], num / (0.01 + num), 1e-12);
}

TEST(Updater, AMeasurementsOwnCovarianceReplacesR) {
  PhdUpdater up(hand_sensor(100));  // R = 1e4 I: would make the update almost nothing
  const auto pred = hand_component();
  const std::vector<Measurement> z{Measurement(2, -4), Measurement(2, -4)};
  // The first measurement's own R is 4 I: the hand example above; the second's 1e4 I.
  const std::vector<MeasurementCovariance> r{4 * MeasurementCovariance::Identity(),
                                             1e4 * MeasurementCovariance::Identity()};
  auto u = up.update({pred}, z, r);
  ASSERT_EQ(u.mixture.size(), 3u);
  EXPECT_LT((u.mixture[1].mean - TrackState(1, -2, 1.5, -2)).norm(), 1e-12) << u.mixture[1].mean.transpose();
  EXPECT_LT((u.mixture[2].mean - pred.mean).norm(), 0.01);  // barely moved by a vague measurement
  EXPECT_GT(u.mixture[2].cov(0, 0), 3.99);
  EXPECT_THROW(up.update({pred}, z, std::span(r).first(1)), std::invalid_argument);
}

TEST(Updater, DetectionWeightsOfAMeasurementAddUpToWhatIsExplained) {
  SensorModel s;  // the paper's: kappa = 12.5e-6
  PhdUpdater up(s);
  const GmMixture pred{component(0.9, TrackState(0, 0, 0, 0), diag(50, 50, 10, 10), 1),
                       component(0.7, TrackState(15, 5, 0, 0), diag(80, 80, 10, 10), 2)};
  const std::vector<Measurement> z{Measurement(3, 1), Measurement(12, 8), Measurement(500, 500)};
  auto r = up.update(pred, z);
  // Two missed-detection terms, then a term per component and measurement; those of the far
  // measurement underflow to weight 0 (squared distance ~3000) and are left out.
  ASSERT_EQ(r.mixture.size(), 2u + 4u);
  EXPECT_NEAR(r.mixture[0].weight, 0.02 * 0.9, 1e-15);
  EXPECT_NEAR(r.mixture[1].weight, 0.02 * 0.7, 1e-15);
  double first = 0;
  for (std::size_t i = 2; i < 4; ++i) first += r.mixture[i].weight;
  EXPECT_NEAR(first, r.explained[0], 1e-12);
  EXPECT_GT(r.explained[0], 0.99);  // near both components: surely not clutter
  EXPECT_LT(r.explained[2], 1e-6);  // 700 m away: clutter
  EXPECT_NEAR(up.clutter_intensity(Measurement(0, 0)), 12.5e-6, 1e-20);
  EXPECT_EQ(up.clutter_intensity(Measurement(2000, 0)), 0.0);
}

TEST(Updater, MeasurementOutsideTheRegionThatNothingExplainsIsUnexplained) {
  PhdUpdater up(SensorModel{});
  auto r = up.update({}, std::vector<Measurement>{Measurement(5000, 0)});
  EXPECT_TRUE(r.mixture.empty());
  ASSERT_EQ(r.explained.size(), 1u);
  EXPECT_EQ(r.explained[0], 0.0);
}

TEST(Updater, RejectsBadParameters) {
  SensorModel s;
  s.sigma_position = -1;
  expect_invalid([&] { PhdUpdater{s}; }, "sigma_position");
  s = {};
  s.sigma_position = 0;
  expect_invalid([&] { PhdUpdater{s}; }, "sigma_position");
  s = {};
  s.p_detection = 0;
  expect_invalid([&] { PhdUpdater{s}; }, "p_detection");
  s.p_detection = 1.01;
  expect_invalid([&] { PhdUpdater{s}; }, "p_detection");
  s = {};
  s.clutter_density = -1e-6;
  expect_invalid([&] { PhdUpdater{s}; }, "clutter_density");
  s = {};
  s.region.x_max = s.region.x_min;
  expect_invalid([&] { PhdUpdater{s}; }, "region");
}

// ---------------------------------------------------------------- birth

TEST(Birth, OneComponentPerUnexplainedMeasurementAtItsPositionWithZeroVelocity) {
  MeasurementDrivenBirth b(BirthModel{0.3, 10, 20});
  LabelBook labels;
  const std::vector<Measurement> z{Measurement(10, 20), Measurement(30, 40), Measurement(50, 60)};
  const std::vector<double> explained{0.0, 0.5, 1.0};
  auto m = b.births(z, explained, labels);
  // Unexplained 1 + 0.5 + 0 = 1.5: weights 0.3 * (1, 0.5) / 1.5; the explained one makes none.
  ASSERT_EQ(m.size(), 2u);
  EXPECT_NEAR(m[0].weight, 0.2, 1e-15);
  EXPECT_NEAR(m[1].weight, 0.1, 1e-15);
  EXPECT_TRUE(m[0].mean.isApprox(TrackState(10, 20, 0, 0)));
  EXPECT_TRUE(m[1].mean.isApprox(TrackState(30, 40, 0, 0)));
  EXPECT_LT((m[0].cov - diag(100, 100, 400, 400)).norm(), 1e-12);
  EXPECT_NE(m[0].label, m[1].label);
  EXPECT_NE(m[0].label, 0u);
}

TEST(Birth, AMeasurementsOwnCovarianceIsTheBirthsPositionCovariance) {
  MeasurementDrivenBirth b(BirthModel{0.3, 10, 20});
  LabelBook labels;
  const std::vector<Measurement> z{Measurement(10, 20)};
  MeasurementCovariance r;
  r << 0.04, 0.01, 0.01, 0.09;
  auto m = b.births(z, {}, std::vector<MeasurementCovariance>{r}, labels);
  ASSERT_EQ(m.size(), 1u);
  EXPECT_LT((m[0].cov.topLeftCorner<2, 2>() - r).norm(), 1e-15);
  EXPECT_NEAR(m[0].cov(2, 2), 400, 1e-12);
  EXPECT_EQ(m[0].cov(0, 2), 0.0);
}

TEST(Birth, TheShareIsNeverMoreThanTheUnexplainedPartOfTheRate) {
  MeasurementDrivenBirth b(BirthModel{0.3, 10, 20});
  LabelBook labels;
  const std::vector<Measurement> z{Measurement(0, 0)};
  // One measurement, 90 % explained: 0.3 * 0.1 / max(1, 0.1), not the whole 0.3.
  auto m = b.births(z, std::vector<double>{0.9}, labels);
  ASSERT_EQ(m.size(), 1u);
  EXPECT_NEAR(m[0].weight, 0.03, 1e-15);
  // No explanation given (the first scan): every measurement wholly unexplained.
  auto all = b.births(std::vector<Measurement>{Measurement(0, 0), Measurement(1, 1)}, {}, labels);
  ASSERT_EQ(all.size(), 2u);
  EXPECT_NEAR(all[0].weight, 0.15, 1e-15);
  EXPECT_THROW(b.births(z, std::vector<double>{0.1, 0.2}, labels), std::invalid_argument);
  expect_invalid([] { MeasurementDrivenBirth(BirthModel{-0.1, 10, 20}); }, "birth_rate");
  expect_invalid([] { MeasurementDrivenBirth(BirthModel{0.1, 10, 0}); }, "sigma_velocity");
}

// ---------------------------------------------------------------- reduction

TEST(Reduction, PruneDiscardsWeightsAtOrBelowTheThreshold) {
  const GmMixture m{component(1e-6, TrackState::Zero(), diag(1, 1, 1, 1)),
                    component(0.2, TrackState::Zero(), diag(1, 1, 1, 1)),
                    component(1e-5, TrackState::Zero(), diag(1, 1, 1, 1))};
  auto out = prune(m, 1e-5);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].weight, 0.2);
}

TEST(Reduction, MergeMatchesAHandExample) {
  const TrackCovariance i4 = TrackCovariance::Identity();
  const GmMixture m{component(0.6, TrackState(0, 0, 0, 0), i4, 1),    // heaviest: j
                    component(0.2, TrackState(1, 0, 0, 0), i4, 2),    // d^2 = 1 <= 4: merged
                    component(0.3, TrackState(10, 0, 0, 0), i4, 3)};  // d^2 = 100: kept apart
  auto out = merge(m, 4.0);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_NEAR(out[0].weight, 0.8, 1e-15);
  EXPECT_EQ(out[0].label, 1u);                                   // the heaviest's
  EXPECT_TRUE(out[0].mean.isApprox(TrackState(0.25, 0, 0, 0)));  // (0.6 * 0 + 0.2 * 1) / 0.8
  // P = sum w (P_i + d d^T) / 0.8: xx = 1 + (0.6 * 0.25^2 + 0.2 * 0.75^2) / 0.8 = 1.1875
  TrackCovariance p = i4;
  p(0, 0) = 1.1875;
  EXPECT_LT((out[0].cov - p).norm(), 1e-12);
  EXPECT_EQ(out[1].label, 3u);
  EXPECT_EQ(out[1].weight, 0.3);
}

TEST(Reduction, MergeMeasuresEachCandidateWithItsOwnCovariance) {
  // Vo & Ma Table II: (m_i - m_j)^T P_i^-1 (m_i - m_j). The candidate at 3 m with P = 4 I is at
  // 9 / 4 = 2.25 <= 4 and merges; with the heaviest's P = I it would be at 9 and would not.
  const GmMixture m{component(0.6, TrackState(0, 0, 0, 0), TrackCovariance::Identity(), 1),
                    component(0.1, TrackState(3, 0, 0, 0), 4 * TrackCovariance::Identity(), 2)};
  EXPECT_EQ(merge(m, 4.0).size(), 1u);
  const GmMixture swapped{component(0.6, TrackState(0, 0, 0, 0), 4 * TrackCovariance::Identity(), 1),
                          component(0.1, TrackState(3, 0, 0, 0), TrackCovariance::Identity(), 2)};
  EXPECT_EQ(merge(swapped, 4.0).size(), 2u);
}

TEST(Reduction, CapKeepsTheHeaviest) {
  GmMixture m;
  for (int i = 1; i <= 5; ++i) m.push_back(component(0.1 * i, TrackState::Zero(), TrackCovariance::Identity(), i));
  auto out = cap(m, 3);
  ASSERT_EQ(out.size(), 3u);
  EXPECT_EQ(out[0].label, 5u);
  EXPECT_EQ(out[1].label, 4u);
  EXPECT_EQ(out[2].label, 3u);
  EXPECT_EQ(cap(m, 10).size(), 5u);
}

TEST(Reduction, ReduceIsPruneMergeCap) {
  GmMixture m;
  for (int i = 0; i < 30; ++i)  // 30 well separated components, one below the prune threshold
    m.push_back(
        component(i == 0 ? 1e-6 : 0.01 * i, TrackState(100.0 * i, 0, 0, 0), TrackCovariance::Identity(), i + 1));
  m.push_back(component(0.05, TrackState(100.5, 0, 0, 0), TrackCovariance::Identity(), 99));  // merges into i = 1
  auto out = reduce(m, ReductionParameters{1e-5, 4, 10});
  ASSERT_EQ(out.size(), 10u);
  EXPECT_EQ(out[0].label, 30u);
  for (const auto& c : out) EXPECT_NE(c.label, 99u);
  expect_invalid([] { reduce({}, ReductionParameters{1e-5, 4, 0}); }, "max_components");
}

// ---------------------------------------------------------------- extraction

TEST(Extraction, RoundedWeightCopiesAboveOneHalf) {
  GmMixture m;
  const double w[] = {0.4, 0.6, 1.4, 1.6, 2.7};
  for (int i = 0; i < 5; ++i) m.push_back(component(w[i], TrackState(i, 0, 0, 0), TrackCovariance::Identity(), i + 1));
  auto s = extract_states(m, 0.5);
  // 0.6 -> 1, 1.4 -> 1, 1.6 -> 2, 2.7 -> 3; 0.4 none. Heaviest first.
  ASSERT_EQ(s.size(), 7u);
  EXPECT_EQ(s[0].label, 5u);
  EXPECT_EQ(s[2].label, 5u);
  EXPECT_EQ(s[2].copy, 2);
  EXPECT_EQ(s[3].label, 4u);
  EXPECT_EQ(s[4].copy, 1);
  EXPECT_EQ(s[6].label, 2u);
  for (const auto& e : s) EXPECT_NE(e.label, 1u);
}

// ---------------------------------------------------------------- labels

TEST(Labels, ADuplicateIsNotReportedAndGetsItsOwnLabelWhenItLasts) {
  LabelBook book(LabelPolicy{2, 5, 13.28, 9.21});
  GmMixture m{component(0.9, TrackState(0, 0, 0, 0), TrackCovariance::Identity(), 5),
              component(0.8, TrackState(50, 0, 0, 0), TrackCovariance::Identity(), 5)};
  book.resolve_duplicates(m, 0.5);
  EXPECT_EQ(m[0].label, 5u);
  EXPECT_EQ(m[1].label, 5u);  // one step: maybe a clutter child of the track
  EXPECT_EQ(m[1].duplicate_steps, 1);
  auto reported = LabelBook::drop_duplicate_labels(extract_states(m, 0.5));
  ASSERT_EQ(reported.size(), 1u);  // the heavier one only
  EXPECT_EQ(reported[0].state(0), 0);
  book.resolve_duplicates(m, 0.5);  // still there a second step: a target of its own
  EXPECT_EQ(m[0].label, 5u);
  EXPECT_NE(m[1].label, 5u);
  EXPECT_NE(m[1].label, 0u);
  EXPECT_EQ(LabelBook::drop_duplicate_labels(extract_states(m, 0.5)).size(), 2u);
}

TEST(Labels, CopiesKeepTheirSecondaryLabelAndPassItOnWhenTheComponentSplits) {
  LabelBook book;
  const TrackLabel l = book.fresh();
  GmMixture merged{component(2.0, TrackState(0, 0, 0, 0), TrackCovariance::Identity(), l)};
  auto a = book.name_copies(extract_states(merged, 0.5));
  ASSERT_EQ(a.size(), 2u);
  EXPECT_EQ(a[0].label, l);
  const TrackLabel second = a[1].label;
  EXPECT_NE(second, l);
  auto b = book.name_copies(extract_states(merged, 0.5));  // next step, still merged
  ASSERT_EQ(b.size(), 2u);
  EXPECT_EQ(b[1].label, second);
  // The two targets part: two components of label l; the lighter takes the copy's label at once.
  GmMixture split{component(1.0, TrackState(0, 0, 0, 0), TrackCovariance::Identity(), l),
                  component(0.9, TrackState(40, 0, 0, 0), TrackCovariance::Identity(), l)};
  book.resolve_duplicates(split, 0.5);
  EXPECT_EQ(split[0].label, l);
  EXPECT_EQ(split[1].label, second);
}

TEST(Labels, ATrackFoundAgainNearWhereItWasLostKeepsItsLabel) {
  MotionModel mm;  // the paper's
  CvPredictor pr(mm);
  LabelBook book;
  const TrackLabel old_label = book.fresh();
  ExtractedState last{old_label, TrackState(100, 100, 10, 0), 1.0, 0, diag(50, 50, 10, 10)};
  book.record({last});
  // Two steps later a new track (never reported) appears where the old one would be, another far.
  book.predict_lost(pr);
  book.predict_lost(pr);
  const TrackLabel near_label = book.fresh(), far_label = book.fresh();
  GmMixture m{component(0.9, TrackState(121, 99, 9, 1), diag(60, 60, 30, 30), near_label),
              component(0.1, TrackState(118, 101, 8, 0), diag(60, 60, 30, 30), near_label),
              component(0.9, TrackState(-500, 300, 0, 0), diag(60, 60, 30, 30), far_label)};
  book.reidentify(m, 0.5);
  EXPECT_EQ(m[0].label, old_label);
  EXPECT_EQ(m[1].label, old_label);  // the whole track, not just the component above 0.5
  EXPECT_EQ(m[2].label, far_label);
  // Forgotten after `memory` steps.
  LabelBook brief(LabelPolicy{2, 1, 13.28, 9.21});
  brief.record({last});
  brief.predict_lost(pr);
  brief.predict_lost(pr);
  GmMixture late{component(0.9, TrackState(120, 100, 10, 0), diag(60, 60, 30, 30), 1000)};
  brief.reidentify(late, 0.5);
  EXPECT_EQ(late[0].label, 1000u);
}

// ---------------------------------------------------------------- filter

TEST(Filter, TracksOneTargetWithOneLabel) {
  GmPhdParameters p;
  p.sensor.clutter_density = 0;
  p.sensor.p_detection = 1;
  GmPhdFilter f(p);
  std::set<TrackLabel> labels;
  for (int k = 0; k < 20; ++k) {
    const Measurement z(100 + 10.0 * k, -50 + 5.0 * k);  // noiseless, 10 / 5 m/s
    auto e = f.step(std::vector<Measurement>{z});
    if (k < 2) continue;  // born from the first scan, confirmed by the next ones
    ASSERT_EQ(e.size(), 1u) << "k " << k;
    labels.insert(e[0].label);
    EXPECT_LT((e[0].state.head<2>() - z).norm(), k < 5 ? 3.0 : 1.0) << "k " << k;  // the velocity settles first
    if (k > 10) {
      EXPECT_LT((e[0].state.tail<2>() - Eigen::Vector2d(10, 5)).norm(), 1.0) << "k " << k;
    }
  }
  EXPECT_EQ(labels.size(), 1u);
  EXPECT_NEAR(expected_count(f.mixture()), 1.0, 0.05);
}

TEST(Filter, ALostTrackCoastsOnItsPredictionForTheStepsAsked) {
  GmPhdParameters p;
  p.sensor.clutter_density = 1e-9;
  p.sensor.p_detection = 0.95;
  GmPhdFilter f(p);
  TrackLabel label = 0;
  for (int k = 0; k < 10; ++k) {
    auto e = f.step(std::vector<Measurement>{Measurement(10.0 * k, 0)});
    EXPECT_TRUE(f.coasting(3).empty()) << "k " << k;  // reported every step: nothing lost
    if (!e.empty()) label = e[0].label;
  }
  ASSERT_NE(label, 0u);
  // Detections stop: the track is lost at once (weight 0.05), and coasts at 10 m/s.
  for (int k = 10; k < 15; ++k) {
    EXPECT_TRUE(f.step(std::vector<Measurement>{}).empty());
    const auto c = f.coasting(3);
    if (k - 9 > 3) {
      EXPECT_TRUE(c.empty()) << "k " << k;
      continue;
    }
    ASSERT_EQ(c.size(), 1u) << "k " << k;
    EXPECT_EQ(c[0].label, label);
    EXPECT_NEAR(c[0].state(0), 10.0 * k, 1.0) << "k " << k;
    EXPECT_EQ(c[0].weight, 0.0);
    EXPECT_GT(c[0].cov(0, 0), 0.0);
  }
}

TEST(Filter, NoMeasurementsNoTracks) {
  GmPhdFilter f;
  for (int k = 0; k < 5; ++k) EXPECT_TRUE(f.step({}).empty());
  EXPECT_TRUE(f.mixture().empty());
}

TEST(Filter, ValidatesEveryParameterGroup) {
  GmPhdParameters p;
  p.motion.sigma_v = -5;
  expect_invalid([&] { GmPhdFilter{p}; }, "sigma_v");
  p = {};
  p.sensor.p_detection = 0;
  expect_invalid([&] { GmPhdFilter{p}; }, "p_detection");
  p = {};
  p.reduction.merge_threshold = -1;
  expect_invalid([&] { GmPhdFilter{p}; }, "merge_threshold");
  p = {};
  p.extraction_threshold = -0.5;
  expect_invalid([&] { GmPhdFilter{p}; }, "extraction_threshold");
  p = {};
  p.labels.persistence = 0;
  expect_invalid([&] { GmPhdFilter{p}; }, "persistence");
  p = {};
  p.birth.sigma_position = -10;
  expect_invalid([&] { GmPhdFilter{p}; }, "sigma_position");
}
