#include "cpm/reference/ospa.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace cpm::reference {

namespace {

// rows <= cols. Potentials u (rows), v (columns) keep every reduced cost
// c_ij - u_i - v_j >= 0, with equality on the matched pairs; each row is added by a
// Dijkstra search over the columns for the cheapest augmenting path in reduced costs.
std::vector<int> assign_rows(const Eigen::MatrixXd& c) {
  const int n = static_cast<int>(c.rows()), m = static_cast<int>(c.cols());
  std::vector<double> u(n), v(m, 0.0);
  for (int i = 0; i < n; ++i) u[i] = c.row(i).minCoeff();  // feasible start
  std::vector<int> row_of(m, -1);
  std::vector<double> dist(m);
  std::vector<int> from(m);  // column before this one on the path, -1: reached from the new row
  std::vector<char> done(m);
  for (int r = 0; r < n; ++r) {
    for (int j = 0; j < m; ++j) dist[j] = c(r, j) - u[r] - v[j], from[j] = -1, done[j] = 0;
    int end = -1;
    while (true) {
      int best = -1;
      for (int j = 0; j < m; ++j)
        if (!done[j] && (best < 0 || dist[j] < dist[best])) best = j;
      // rows <= cols leaves a free column to reach before the columns run out
      if (best < 0) throw std::logic_error("optimal_assignment: no free column");
      done[best] = 1;
      if (row_of[best] < 0) {
        end = best;
        break;
      }
      // The matched pair (i, best) has reduced cost 0: row i is as far as column best.
      const int i = row_of[best];
      for (int j = 0; j < m; ++j) {
        if (done[j]) continue;
        const double d = dist[best] + c(i, j) - u[i] - v[j];
        if (d < dist[j]) dist[j] = d, from[j] = best;
      }
    }
    // Shift the potentials of the searched part by (length - its distance): reduced costs
    // stay >= 0 and every edge of the path becomes tight.
    const double len = dist[end];
    u[r] += len;
    for (int j = 0; j < m; ++j)
      if (done[j] && j != end) {
        u[row_of[j]] += len - dist[j];
        v[j] -= len - dist[j];
      }
    for (int j = end;;) {  // augment along the path
      const int p = from[j];
      if (p < 0) {
        row_of[j] = r;
        break;
      }
      row_of[j] = row_of[p];
      j = p;
    }
  }
  std::vector<int> row_to_col(n, -1);
  for (int j = 0; j < m; ++j)
    if (row_of[j] >= 0) row_to_col[row_of[j]] = j;
  return row_to_col;
}

}  // namespace

Assignment optimal_assignment(const Eigen::MatrixXd& cost) {
  if (!cost.allFinite()) throw std::invalid_argument("optimal_assignment: the cost matrix has a non-finite entry");
  Assignment a;
  a.row_to_col.assign(cost.rows(), -1);
  if (cost.rows() == 0 || cost.cols() == 0) return a;
  if (cost.rows() <= cost.cols()) {
    a.row_to_col = assign_rows(cost);
  } else {
    const auto col_to_row = assign_rows(cost.transpose());
    for (std::size_t j = 0; j < col_to_row.size(); ++j) a.row_to_col[col_to_row[j]] = static_cast<int>(j);
  }
  for (std::size_t i = 0; i < a.row_to_col.size(); ++i)
    if (a.row_to_col[i] >= 0) a.cost += cost(static_cast<int>(i), a.row_to_col[i]);
  return a;
}

OspaResult ospa_detail(std::span<const Eigen::Vector2d> x, std::span<const Eigen::Vector2d> y,
                       const OspaParameters& p) {
  if (!(p.c > 0) || !std::isfinite(p.c))
    throw std::invalid_argument("OSPA: c must be > 0 (got " + std::to_string(p.c) + ")");
  if (!(p.p >= 1) || !std::isfinite(p.p))
    throw std::invalid_argument("OSPA: p must be >= 1 (got " + std::to_string(p.p) + ")");
  if (x.size() > y.size()) std::swap(x, y);
  const std::size_t m = x.size(), n = y.size();
  OspaResult r;
  if (n == 0) return r;
  double local = 0;
  if (m > 0) {
    Eigen::MatrixXd d(m, n);
    for (std::size_t i = 0; i < m; ++i)
      for (std::size_t j = 0; j < n; ++j) d(i, j) = std::pow(std::min(p.c, (x[i] - y[j]).norm()), p.p);
    local = optimal_assignment(d).cost;
  }
  const double card = std::pow(p.c, p.p) * static_cast<double>(n - m);
  r.distance = std::pow((local + card) / n, 1 / p.p);
  r.localisation = std::pow(local / n, 1 / p.p);
  r.cardinality = std::pow(card / n, 1 / p.p);
  return r;
}

}  // namespace cpm::reference
