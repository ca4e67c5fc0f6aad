#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <random>

#include "cpm/reference/unscented.hpp"

using namespace cpm::reference;

namespace {

template <int N>
Gaussian<N> random_gaussian(std::mt19937_64& rng) {
  std::normal_distribution<double> n01;
  Gaussian<N> g;
  for (int i = 0; i < N; ++i) g.mean(i) = 3 * n01(rng);
  Mat<N> a;
  for (int i = 0; i < N; ++i)
    for (int j = 0; j < N; ++j) a(i, j) = n01(rng);
  g.cov = a * a.transpose() / N;
  return g;
}

}  // namespace

// Typed over the state size, as manif tests its groups.
template <class T>
class SigmaPointsTest : public ::testing::Test {};
using Sizes = ::testing::Types<std::integral_constant<int, 1>, std::integral_constant<int, 3>,
                               std::integral_constant<int, 6>, std::integral_constant<int, 9>>;
TYPED_TEST_SUITE(SigmaPointsTest, Sizes);

TYPED_TEST(SigmaPointsTest, ReproduceTheMeanAndCovariance) {
  constexpr int N = TypeParam::value;
  std::mt19937_64 rng(N);
  for (UtParameters p :
       {UtParameters{}, UtParameters{0.5, 2, 0}, UtParameters{1e-3, 2, 0}, UtParameters{1, 2, 3.0 - N}}) {
    auto g = random_gaussian<N>(rng);
    auto sp = sigma_points<N>(g, no_angles<N>(), p);
    auto back = weighted_gaussian<N>(sp.x, sp.wm, sp.wc, no_angles<N>());
    EXPECT_LT((back.mean - g.mean).norm(), 1e-9 * (1 + g.mean.norm()));
    // the covariance weights add the (1 - alpha^2 + beta) term to the centre, which has zero residual
    EXPECT_LT((back.cov - g.cov).norm(), 1e-8 * (1 + g.cov.norm())) << "alpha " << p.alpha;
  }
}

TYPED_TEST(SigmaPointsTest, LinearMapsAreExact) {
  constexpr int N = TypeParam::value;
  std::mt19937_64 rng(100 + N);
  auto g = random_gaussian<N>(rng);
  Eigen::Matrix<double, 2, N> a = Eigen::Matrix<double, 2, N>::Random();
  Vec<2> b(1.5, -2);
  auto out = unscented_transform<2, N>(
      g, [&](const Vec<N>& x) -> Vec<2> { return a * x + b; }, no_angles<N>(), no_angles<2>());
  EXPECT_LT((out.mean - (a * g.mean + b)).norm(), 1e-9);
  EXPECT_LT((out.cov - a * g.cov * a.transpose()).norm(), 1e-9);
}

TEST(Unscented, SingularCovarianceIsFine) {
  // an RSU heading known exactly: a zero variance
  Gaussian<3> g;
  g.mean << 100, 100, 0;
  g.cov.diagonal() << 0.25, 0.25, 0;
  auto sp = sigma_points<3>(g, {false, false, true});
  for (auto& x : sp.x) EXPECT_TRUE(x.allFinite());
  auto back = weighted_gaussian<3>(sp.x, sp.wm, sp.wc, {false, false, true});
  EXPECT_NEAR(back.cov(2, 2), 0, 1e-15);
}

TEST(Unscented, AngleMeanAcrossPlusMinusPi) {
  // a heading of 179.5 deg with sigma 2 deg: the sigma points straddle +-180 deg
  Gaussian<1> g;
  g.mean << 179.5 * std::numbers::pi / 180;
  g.cov << std::pow(2 * std::numbers::pi / 180, 2);
  auto out = unscented_transform<1, 1>(g, [](const Vec<1>& x) { return x; }, {true}, {true});
  EXPECT_NEAR(std::abs(wrap_angle(out.mean(0) - g.mean(0))), 0, 1e-9) << out.mean(0);
  EXPECT_NEAR(out.cov(0, 0), g.cov(0, 0), 1e-9);
  // without the wrap the arithmetic mean would be near 0 and the variance huge; check we are not that
  EXPECT_GT(std::abs(out.mean(0)), 3.0);
}

RC_GTEST_PROP(Unscented, CovarianceIsSymmetricPositiveSemiDefinite, ()) {
  const auto seed = *rc::gen::arbitrary<std::uint64_t>();
  std::mt19937_64 rng(seed);
  auto g = random_gaussian<4>(rng);
  const double alpha = *rc::gen::element(1.0, 0.5, 0.1);
  auto out = unscented_transform<2, 4>(
      g,
      [](const Vec<4>& x) -> Vec<2> {
        return Vec<2>(std::sin(x(0)) * x(1) + x(2) * x(2), std::atan2(x(3), 1 + x(0) * x(0)));
      },
      no_angles<4>(), {false, true}, UtParameters{alpha, 2, 0});
  RC_ASSERT((out.cov - out.cov.transpose()).norm() == 0.0);
  Eigen::SelfAdjointEigenSolver<Mat<2>> es(out.cov);
  RC_ASSERT(es.eigenvalues().minCoeff() >= -1e-12 * (1 + out.cov.norm()));
}
