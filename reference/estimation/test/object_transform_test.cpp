#include <gtest/gtest.h>

#include "cpm/reference/object_transform.hpp"

using namespace cpm::reference;

namespace {

constexpr double kDeg = std::numbers::pi / 180;

}  // namespace

TEST(ObjectTransform, KnownGeometry) {
  // sensing station at (100, 100) facing east, object 10 m ahead; receiver at (0, 75) facing north
  Vec<9> s;
  s << 0, 75, 90 * kDeg, 100, 100, 0, 10, 0, 30 * kDeg;
  auto r = object_in_receiver(s);
  // global object (110, 100): relative (110, 25); in a frame facing north, x = 25 (ahead), y = -110 (right)
  EXPECT_NEAR(r(0), 25, 1e-9);
  EXPECT_NEAR(r(1), -110, 1e-9);
  EXPECT_NEAR(r(2), -60 * kDeg, 1e-12);
}

TEST(ObjectTransform, JacobianMatchesFiniteDifferences) {
  Vec<9> s;
  s << 3, 75, 12 * kDeg, 100, 100, -7 * kDeg, 25, -4, 170 * kDeg;
  auto j = object_in_receiver_jacobian(s);
  for (int i = 0; i < 9; ++i) {
    Vec<9> a = s, b = s;
    a(i) += 1e-6, b(i) -= 1e-6;
    Vec<3> d = (object_in_receiver(a) - object_in_receiver(b)) / 2e-6;
    d(2) = wrap_angle(object_in_receiver(a)(2) - object_in_receiver(b)(2)) / 2e-6;
    EXPECT_LT((j.col(i) - d).norm(), 1e-5) << "column " << i;
  }
}

TEST(ObjectTransform, UnscentedAgreesWithMonteCarlo) {
  // the paper's V2I setting: IRSU at (100, 100) facing east (sigma 0.005 m, heading ~exact), CAV at
  // (0, 75) facing east with sigma 0.25 m / 1 deg, an object 30 m ahead of the IRSU with 0.5 m / 6 deg
  auto recv = make_pose(0, 75, 0, 0.25, 1.0), sens = make_pose(100, 100, 0, 0.005, 1e-4),
       obj = make_pose(30, 0, 0, 0.5, 6);
  auto ut = transform_unscented(recv, sens, obj);
  auto mc = transform_monte_carlo(recv, sens, obj, 200000, 7);
  auto lin = transform_linearised(recv, sens, obj);
  for (int i = 0; i < 2; ++i) {
    const double se = std::sqrt(mc.cov(i, i) / 200000);
    EXPECT_NEAR(ut.mean(i), mc.mean(i), 0.02 + 4 * se) << i;
    EXPECT_NEAR(std::sqrt(ut.cov(i, i)), std::sqrt(mc.cov(i, i)), 0.05 * std::sqrt(mc.cov(i, i))) << i;
  }
  EXPECT_NEAR(std::sqrt(ut.cov(2, 2)), std::sqrt(mc.cov(2, 2)), 0.05 * std::sqrt(mc.cov(2, 2)));
  // at these small angles the linearisation is close too, but UT is at least as close in the means
  EXPECT_LE((ut.mean.head<2>() - mc.mean.head<2>()).norm(), (lin.mean.head<2>() - mc.mean.head<2>()).norm() + 0.01);
}

TEST(ObjectTransform, HeadingUncertaintyGrowsWithDistance) {
  auto sens = make_pose(100, 100, 0, 0.005, 1e-4), obj = make_pose(10, 0, 0, 0.5, 6);
  auto near = transform_unscented(make_pose(90, 100, 0, 0.25, 2.0), sens, obj);
  auto far = transform_unscented(make_pose(0, 75, 0, 0.25, 2.0), sens, obj);
  const double far_trace = far.cov.topLeftCorner<2, 2>().trace(), near_trace = near.cov.topLeftCorner<2, 2>().trace();
  EXPECT_GT(far_trace, near_trace);
}
