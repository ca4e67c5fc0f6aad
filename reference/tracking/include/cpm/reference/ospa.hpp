// The OSPA metric of D. Schuhmacher, B.-T. Vo and B.-N. Vo, "A Consistent
// Metric for Performance Evaluation of Multi-Object Filters", IEEE Trans.
// Signal Processing 56(8), 2008, between finite sets of positions, and the
// optimal assignment it needs (the Hungarian method of Kuhn and Munkres, in its
// shortest-augmenting-path form: one Dijkstra search on reduced costs per row,
// O(n^2 m)).
//
// For |X| = m <= |Y| = n (OSPA is symmetric, so otherwise swap):
//   d_p^(c)(X, Y) = ( (1/n) ( min_pi sum_i d^(c)(x_i, y_pi(i))^p + c^p (n - m) ) )^(1/p)
// with d^(c)(x, y) = min(c, |x - y|); 0 for two empty sets, c when one is empty.
// c is the cut-off (m): the cost of a missed or false target and the largest
// localisation error counted; p >= 1 weighs outliers (p = 1: the mean).
#pragma once
#include <Eigen/Dense>
#include <span>
#include <vector>

namespace cpm::reference {

struct Assignment {
  /// For each row the column it is assigned to, -1 for a row left out (rows > columns).
  std::vector<int> row_to_col;
  double cost = 0;  ///< sum of the assigned entries
};

/// The assignment of rows to distinct columns of least total cost: every row is assigned
/// when rows <= columns, every column otherwise. Throws std::invalid_argument for a
/// non-finite entry.
Assignment optimal_assignment(const Eigen::MatrixXd& cost);

struct OspaParameters {
  double c = 100.0;  ///< cut-off, m, > 0
  double p = 1.0;    ///< order, >= 1
};

struct OspaResult {
  double distance = 0;      ///< d_p^(c)
  double localisation = 0;  ///< ( (1/n) min sum d^(c)^p )^(1/p)
  double cardinality = 0;   ///< ( (1/n) c^p (n - m) )^(1/p)
};

/// Throws std::invalid_argument for c <= 0 or p < 1.
OspaResult ospa_detail(std::span<const Eigen::Vector2d> x, std::span<const Eigen::Vector2d> y,
                       const OspaParameters& p = {});
inline double ospa(std::span<const Eigen::Vector2d> x, std::span<const Eigen::Vector2d> y,
                   const OspaParameters& p = {}) {
  return ospa_detail(x, y, p).distance;
}

/// |estimate| - |truth|: positive for false tracks, negative for missed targets.
inline long cardinality_error(std::size_t estimated, std::size_t truth) {
  return static_cast<long>(estimated) - static_cast<long>(truth);
}

}  // namespace cpm::reference
