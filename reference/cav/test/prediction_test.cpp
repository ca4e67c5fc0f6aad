// Constant-velocity prediction over the planner's horizon.
#include "cpm/reference/cav/prediction.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

using namespace cpm::reference;
using namespace cpm::reference::cav;

namespace {
Track walker() {
  Track t;
  t.cls = RoadUserClass::pedestrian;
  t.state << 3, 4, 1.2, -0.5;
  t.cov = Eigen::Vector4d(0.04, 0.05, 0.1, 0.12).asDiagonal();
  t.cov(0, 2) = t.cov(2, 0) = 0.01;
  return t;
}
}  // namespace

TEST(Prediction, TheMeanMovesAtConstantVelocity) {
  const auto p = predict(walker());
  ASSERT_EQ(p.size(), 15u);
  for (std::size_t k = 0; k < p.size(); ++k) {
    const double dt = 0.1 * static_cast<double>(k + 1);
    EXPECT_NEAR(p[k].dt_s, dt, 1e-12);
    EXPECT_NEAR(p[k].state(0), 3 + 1.2 * dt, 1e-12);
    EXPECT_NEAR(p[k].state(1), 4 - 0.5 * dt, 1e-12);
    EXPECT_EQ(p[k].state.tail<2>(), walker().state.tail<2>());
  }
  EXPECT_NEAR(p.back().dt_s, 1.5, 1e-12);
}

TEST(Prediction, TheCovarianceGrowsMonotonically) {
  const auto p = predict(walker());
  Eigen::Matrix4d prev = walker().cov;
  for (const auto& s : p) {
    // The position block grows in every direction (its increase is positive semi-definite),
    // and so does the total variance.
    const Eigen::Matrix2d d = (s.cov - prev).topLeftCorner<2, 2>();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(0.5 * (d + d.transpose()));
    EXPECT_GT(es.eigenvalues().minCoeff(), 0) << "dt " << s.dt_s;
    EXPECT_GT(s.cov.trace(), prev.trace());
    EXPECT_GT(s.cov(0, 0), prev(0, 0));
    EXPECT_GT(s.cov(1, 1), prev(1, 1));
    prev = s.cov;
  }
  // Position variance at 1.5 s: P0 + 2 t P02 + t^2 P22 plus the acceleration noise, an
  // independent sigma_a per step whose effect after m more steps is dt^2 (m + 1/2).
  const double t = 1.5, sa = 0.8, dt = 0.1;
  const double free = 0.04 + 2 * t * 0.01 + t * t * 0.1;
  double noise = 0;
  for (int m = 0; m < 15; ++m) noise += sa * sa * std::pow(dt * dt * (m + 0.5), 2);
  EXPECT_NEAR(p.back().cov(0, 0), free + noise, 1e-9);
}

TEST(Prediction, ZeroNoiseKeepsOnlyTheVelocitysSpread) {
  const auto p = predict(walker(), 1.0, 0.5, 0.0);
  ASSERT_EQ(p.size(), 2u);
  EXPECT_NEAR(p[1].cov(2, 2), 0.1, 1e-12);
  EXPECT_NEAR(p[1].cov(0, 0), 0.04 + 2 * 0.01 + 0.1, 1e-12);
  EXPECT_THROW(predict(walker(), 1.5, 0), std::invalid_argument);
  EXPECT_THROW(predict(walker(), 1.5, 0.1, -1.0), std::invalid_argument);
  EXPECT_LT(sigma_acceleration_mps2(RoadUserClass::pedestrian), sigma_acceleration_mps2(RoadUserClass::vehicle));
}
