// OSPA against hand-computed examples and its metric properties; the assignment against
// brute force.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "cpm/reference/ospa.hpp"

using namespace cpm::reference;

namespace {

using Points = std::vector<Eigen::Vector2d>;

Points points(std::initializer_list<std::pair<double, double>> xy) {
  Points p;
  for (auto [x, y] : xy) p.emplace_back(x, y);
  return p;
}

// Up to 5 points with integer coordinates in [-150, 150]: distances both under and over c = 100.
Points gen_points() {
  const auto n = *rc::gen::inRange<std::size_t>(0, 6);
  Points p;
  for (std::size_t i = 0; i < n; ++i) {
    const int x = *rc::gen::inRange(-150, 151);
    const int y = *rc::gen::inRange(-150, 151);
    p.emplace_back(x, y);
  }
  return p;
}

double brute_force(const Eigen::MatrixXd& c) {
  // rows <= cols: try every injection of the rows into the columns.
  std::vector<int> cols(c.cols());
  std::iota(cols.begin(), cols.end(), 0);
  double best = std::numeric_limits<double>::infinity();
  do {
    double s = 0;
    for (int i = 0; i < c.rows(); ++i) s += c(i, cols[i]);
    best = std::min(best, s);
  } while (std::next_permutation(cols.begin(), cols.end()));
  return best;
}

}  // namespace

TEST(Ospa, HandComputedExamples) {
  const Points none;
  const OspaParameters p1{100, 1}, p2{100, 2};
  EXPECT_EQ(ospa(none, none, p1), 0.0);
  EXPECT_DOUBLE_EQ(ospa(none, points({{0, 0}, {5, 5}, {9, 9}}), p1), 100.0);  // all missed: c
  EXPECT_DOUBLE_EQ(ospa(points({{0, 0}}), none, p2), 100.0);
  EXPECT_DOUBLE_EQ(ospa(points({{0, 0}}), points({{3, 4}}), p1), 5.0);      // a shift below c
  EXPECT_DOUBLE_EQ(ospa(points({{0, 0}}), points({{300, 0}}), p1), 100.0);  // cut off at c
  // Two points each, shifted by 1 and 2: p = 1 the mean, p = 2 the root mean square.
  const auto x = points({{0, 0}, {10, 0}}), y = points({{10, 2}, {0, 1}});
  EXPECT_DOUBLE_EQ(ospa(x, y, p1), 1.5);
  EXPECT_DOUBLE_EQ(ospa(x, y, p2), std::sqrt(2.5));
  // Cardinality mismatch: one matched exactly, one missing: (0 + c^p) / 2.
  const auto one = points({{0, 0}}), two = points({{0, 0}, {500, 500}});
  EXPECT_DOUBLE_EQ(ospa(one, two, p1), 50.0);
  EXPECT_DOUBLE_EQ(ospa(one, two, p2), std::sqrt(100.0 * 100.0 / 2));
  auto d = ospa_detail(one, two, p1);
  EXPECT_DOUBLE_EQ(d.localisation, 0.0);
  EXPECT_DOUBLE_EQ(d.cardinality, 50.0);
  EXPECT_EQ(cardinality_error(1, 2), -1);
  EXPECT_EQ(cardinality_error(3, 1), 2);
}

TEST(Ospa, UsesTheOptimalAssignmentNotTheGreedyOne) {
  // Pairing the closest pair first (2 with 1.9: 0.1) leaves 0 with 4 (4): 4.1. Optimal: 0 with
  // 1.9 and 2 with 4: 1.9 + 2 = 3.9, so OSPA (p = 1) = 3.9 / 2.
  const auto x = points({{0, 0}, {2, 0}}), y = points({{1.9, 0}, {4, 0}});
  EXPECT_NEAR(ospa(x, y, {100, 1}), 1.95, 1e-12);
}

TEST(Ospa, IsSymmetric) {
  const auto x = points({{0, 0}, {30, 40}, {-80, 10}}), y = points({{5, 5}, {200, 0}});
  EXPECT_DOUBLE_EQ(ospa(x, y), ospa(y, x));
}

TEST(Ospa, RejectsBadParameters) {
  const auto x = points({{0, 0}});
  EXPECT_THROW(ospa(x, x, {0, 1}), std::invalid_argument);
  EXPECT_THROW(ospa(x, x, {-5, 1}), std::invalid_argument);
  EXPECT_THROW(ospa(x, x, {100, 0.5}), std::invalid_argument);
}

RC_GTEST_PROP(Ospa, BoundedByZeroAndC, ()) {
  const auto x = gen_points(), y = gen_points();
  const double d = ospa(x, y);
  RC_ASSERT(d >= 0);
  RC_ASSERT(d <= 100 + 1e-9);
  if (x.size() != y.size()) RC_ASSERT(d > 0);
}

RC_GTEST_PROP(Ospa, ZeroOnlyBetweenASetAndItself, ()) {
  const auto x = gen_points();
  auto shuffled = x;
  std::reverse(shuffled.begin(), shuffled.end());
  RC_ASSERT(ospa(x, shuffled) == 0.0);
  if (!x.empty()) {  // any other (multi)set is at a positive distance
    auto moved = x;
    moved[*rc::gen::inRange<std::size_t>(0, x.size())].x() += *rc::gen::inRange(1, 300);
    RC_ASSERT(ospa(x, moved) > 0.0);
  }
}

RC_GTEST_PROP(Ospa, SymmetricForRandomSets, ()) {
  const auto x = gen_points(), y = gen_points();
  const double p = *rc::gen::element(1.0, 2.0, 3.0);
  RC_ASSERT(std::abs(ospa(x, y, {100, p}) - ospa(y, x, {100, p})) < 1e-9);
}

RC_GTEST_PROP(Ospa, TriangleInequality, ()) {
  const auto x = gen_points(), y = gen_points(), z = gen_points();
  const double p = *rc::gen::element(1.0, 2.0);
  const OspaParameters op{100, p};
  RC_ASSERT(ospa(x, z, op) <= ospa(x, y, op) + ospa(y, z, op) + 1e-9);
}

TEST(Assignment, KnownSquareExample) {
  Eigen::MatrixXd c(3, 3);
  c << 4, 1, 3,  //
      2, 0, 5,   //
      3, 2, 2;
  auto a = optimal_assignment(c);
  EXPECT_DOUBLE_EQ(a.cost, 5.0);  // 1 + 2 + 2: rows to columns 1, 0, 2
  EXPECT_EQ(a.row_to_col, (std::vector<int>{1, 0, 2}));
}

TEST(Assignment, EmptyAndNonFinite) {
  EXPECT_TRUE(optimal_assignment(Eigen::MatrixXd(0, 3)).row_to_col.empty());
  auto a = optimal_assignment(Eigen::MatrixXd(2, 0));
  EXPECT_EQ(a.row_to_col, (std::vector<int>{-1, -1}));
  Eigen::MatrixXd c = Eigen::MatrixXd::Zero(2, 2);
  c(1, 1) = std::nan("");
  EXPECT_THROW(optimal_assignment(c), std::invalid_argument);
}

RC_GTEST_PROP(Assignment, MatchesBruteForceOnRandomSmallMatrices, ()) {
  const int rows = *rc::gen::inRange(1, 7), cols = *rc::gen::inRange(1, 7);
  Eigen::MatrixXd c(rows, cols);
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j) c(i, j) = *rc::gen::inRange(-50, 100) / 4.0;  // ties and negatives
  const auto a = optimal_assignment(c);
  RC_ASSERT(a.row_to_col.size() == static_cast<std::size_t>(rows));
  std::vector<int> seen;
  double sum = 0;
  for (int i = 0; i < rows; ++i) {
    const int j = a.row_to_col[i];
    if (j < 0) continue;
    RC_ASSERT(j < cols);
    seen.push_back(j);
    sum += c(i, j);
  }
  std::sort(seen.begin(), seen.end());
  RC_ASSERT(std::adjacent_find(seen.begin(), seen.end()) == seen.end());  // distinct columns
  RC_ASSERT(seen.size() == static_cast<std::size_t>(std::min(rows, cols)));
  RC_ASSERT(std::abs(sum - a.cost) < 1e-9);
  const double best = rows <= cols ? brute_force(c) : brute_force(c.transpose());
  RC_ASSERT(std::abs(a.cost - best) < 1e-9);
}
