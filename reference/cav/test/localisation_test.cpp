// The localisation error model: consistent (NEES), seeded, and the sigma drops at a correction.
#include "cpm/reference/cav/localisation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

using namespace cpm::reference;
using namespace cpm::reference::cav;

namespace {
double nees(const Pose& p, const Eigen::Vector3d& truth) {
  Eigen::Vector3d e = p.mean - truth;
  e(2) = wrap_angle(e(2));
  return e.dot(p.cov.ldlt().solve(e));
}
}  // namespace

// 20 000 steps of 0.1 s, a correction every 10 s (200 cycles): the error's spread is the one
// the estimate claims.
TEST(Localisation, TheClaimedCovarianceIsConsistent) {
  Localisation loc({.seed = 11});
  double sum = 0, sum_x = 0, sum_th = 0;
  const int n = 20000;
  for (int k = 0; k < n; ++k) {
    const double t = k * 0.1;
    const Eigen::Vector3d truth(3 * std::cos(t / 20), 40 * std::sin(t / 20), wrap_angle(t / 20));
    const Pose p = loc.estimate(t, truth);
    sum += nees(p, truth);
    sum_x += std::pow(p.mean(0) - truth(0), 2) / p.cov(0, 0);
    sum_th += std::pow(wrap_angle(p.mean(2) - truth(2)), 2) / p.cov(2, 2);
  }
  const double mean = sum / n;
  std::printf("mean NEES %.3f (x %.3f, theta %.3f)\n", mean, sum_x / n, sum_th / n);
  RecordProperty("mean_nees_x1000", static_cast<int>(mean * 1000));
  EXPECT_GT(mean, 2.6);
  EXPECT_LT(mean, 3.4);
  EXPECT_NEAR(sum_x / n, 1.0, 0.2);
  EXPECT_NEAR(sum_th / n, 1.0, 0.2);
}

TEST(Localisation, TheSigmaGrowsBetweenCorrectionsAndDropsAtOne) {
  LocalisationOptions o;
  o.correction_period_s = 0;
  o.correction_times_s = {5.0};
  Localisation loc(o);
  EXPECT_DOUBLE_EQ(loc.sigma_position_m(0), o.sigma_corrected_m);
  EXPECT_NEAR(loc.sigma_position_m(4.9), std::sqrt(0.01 + 0.01 * 4.9), 1e-12);
  EXPECT_GT(loc.sigma_position_m(4.9), loc.sigma_position_m(2.0));
  EXPECT_DOUBLE_EQ(loc.sigma_position_m(5.0), o.sigma_corrected_m);
  EXPECT_GT(loc.sigma_heading_rad(4.9), loc.sigma_heading_rad(5.0));
  EXPECT_DOUBLE_EQ(loc.last_correction_s(7), 5.0);
  // With a period: 100 steps of 0.1 s reach the correction at 10 s.
  Localisation periodic({.correction_period_s = 10});
  EXPECT_DOUBLE_EQ(periodic.sigma_position_m(100 * 0.1), 0.1);
  EXPECT_GT(periodic.sigma_position_m(99 * 0.1), 0.3);
}

// The actual errors drop with the claimed sigma: over 400 seeds, the spread of the x error
// just before the correction at 5 s and at it.
TEST(Localisation, TheErrorsSpreadDropsAtACorrection) {
  LocalisationOptions o;
  o.correction_period_s = 0;
  o.correction_times_s = {5.0};
  o.position_random_walk_m_per_sqrt_s = 0.3;  // 0.68 m at 4.9 s
  double before = 0, after = 0;
  const int runs = 400;
  for (int s = 0; s < runs; ++s) {
    o.seed = 100 + static_cast<std::uint64_t>(s);
    Localisation loc(o);
    for (int k = 0; k <= 50; ++k) {
      const Pose p = loc.estimate(k * 0.1, Eigen::Vector3d::Zero());
      if (k == 49) before += p.mean(0) * p.mean(0);
      if (k == 50) after += p.mean(0) * p.mean(0);
    }
  }
  const double sb = std::sqrt(before / runs), sa = std::sqrt(after / runs);
  std::printf("x error spread: %.3f m before the correction (claimed %.3f), %.3f m at it (claimed 0.1)\n", sb,
              Localisation(o).sigma_position_m(4.9), sa);
  EXPECT_NEAR(sb, Localisation(o).sigma_position_m(4.9), 0.1);
  EXPECT_NEAR(sa, 0.1, 0.015);
}

TEST(Localisation, TheSameSeedGivesTheSameEstimates) {
  Localisation a({.seed = 3}), b({.seed = 3}), c({.seed = 4});
  for (int k = 0; k < 10; ++k) {
    const Eigen::Vector3d truth(k, 0, 0);
    const Pose pa = a.estimate(k * 0.1, truth), pb = b.estimate(k * 0.1, truth), pc = c.estimate(k * 0.1, truth);
    EXPECT_EQ(pa.mean, pb.mean);
    EXPECT_NE(pa.mean, pc.mean);
  }
  EXPECT_THROW(a.estimate(0.5, Eigen::Vector3d::Zero()), std::invalid_argument);  // back in time
  EXPECT_THROW(Localisation({.correlation_time_s = 0}), std::invalid_argument);
}
