#include "cpm/reference/costmap.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace cpm::reference::costmap {

using planning::Grid;

bool blocks(map::LineKind k) {
  using map::LineKind;
  return k != LineKind::dashed && k != LineKind::dashed_solid && k != LineKind::solid_dashed &&
         k != LineKind::virtual_line;
}

namespace {

int cells(double metres, double resolution) {
  if (!(metres > 0) || !(resolution > 0)) throw std::invalid_argument("costmap: the window and resolution must be > 0");
  return std::max(1, static_cast<int>(std::lround(metres / resolution)));
}

Eigen::Matrix2d rotation(double yaw) {
  Eigen::Matrix2d r;
  r << std::cos(yaw), -std::sin(yaw), std::sin(yaw), std::cos(yaw);
  return r;
}

}  // namespace

LocalCostmap::LocalCostmap(const map::Map& map, std::vector<std::int64_t> route, CostmapOptions options)
    : map_(map),
      route_(std::move(route)),
      options_(options),
      grid_(cells(options.length_m, options.resolution_m), cells(options.width_m, options.resolution_m),
            options.resolution_m, Grid::kLethal) {
  if (options_.inflation_radius_m < 0 || options_.clearance_m < 0 || options_.soft_m < 0 ||
      !(options_.confidence > 0 && options_.confidence < 1))
    throw std::invalid_argument("costmap: radii must be >= 0 and the confidence in (0, 1)");
  const int n = static_cast<int>(std::ceil(options_.inflation_radius_m / options_.resolution_m));
  const double r2 = std::pow(options_.inflation_radius_m / options_.resolution_m, 2);
  for (int dj = -n; dj <= n; ++dj)
    for (int di = -n; di <= n; ++di)
      if (di * di + dj * dj <= r2) disc_.emplace_back(di, dj);
}

Eigen::Vector2d LocalCostmap::to_grid(const Eigen::Vector2d& w) const {
  return rotation(-origin_.yaw) * (w - Eigen::Vector2d(origin_.x, origin_.y));
}
Eigen::Vector2d LocalCostmap::to_world(const Eigen::Vector2d& g) const {
  return rotation(origin_.yaw) * g + Eigen::Vector2d(origin_.x, origin_.y);
}
Pose2 LocalCostmap::to_grid(const Pose2& w) const {
  const Eigen::Vector2d p = to_grid(Eigen::Vector2d(w.x, w.y));
  return {p.x(), p.y(), std::remainder(w.yaw - origin_.yaw, 2 * M_PI)};
}
Pose2 LocalCostmap::to_world(const Pose2& g) const {
  const Eigen::Vector2d p = to_world(Eigen::Vector2d(g.x, g.y));
  return {p.x(), p.y(), std::remainder(g.yaw + origin_.yaw, 2 * M_PI)};
}

// Scanline fill over cell centres: a cell is inside when its centre is (even-odd rule).
void LocalCostmap::fill_polygon(const map::Polyline& world, std::uint8_t cost) {
  if (world.size() < 3) return;
  const double r = grid_.resolution();
  std::vector<Eigen::Vector2d> g;
  g.reserve(world.size());
  for (const auto& p : world) g.push_back(to_grid(p) / r);  // in cells
  double lo = g[0].y(), hi = g[0].y();
  for (const auto& p : g) lo = std::min(lo, p.y()), hi = std::max(hi, p.y());
  const int j0 = std::max(0, static_cast<int>(std::floor(lo - 0.5))),
            j1 = std::min(grid_.height() - 1, static_cast<int>(std::ceil(hi)));
  std::vector<double> xs;
  for (int j = j0; j <= j1; ++j) {
    const double y = j + 0.5;
    xs.clear();
    for (std::size_t k = 0; k < g.size(); ++k) {
      const auto& a = g[k];
      const auto& b = g[(k + 1) % g.size()];
      if ((a.y() <= y) != (b.y() <= y)) xs.push_back(a.x() + (y - a.y()) / (b.y() - a.y()) * (b.x() - a.x()));
    }
    std::sort(xs.begin(), xs.end());
    for (std::size_t k = 0; k + 1 < xs.size(); k += 2) {
      const int i0 = std::max(0, static_cast<int>(std::ceil(xs[k] - 0.5)));
      const int i1 = std::min(grid_.width() - 1, static_cast<int>(std::floor(xs[k + 1] - 0.5)));
      for (int i = i0; i <= i1; ++i) grid_.set(i, j, cost);
    }
  }
}

void LocalCostmap::draw_line(const map::Polyline& world, std::uint8_t cost) {
  const double r = grid_.resolution();
  for (std::size_t k = 1; k < world.size(); ++k) {
    const Eigen::Vector2d a = to_grid(world[k - 1]), b = to_grid(world[k]);
    const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / (r / 2))));
    for (int s = 0; s <= n; ++s) {
      const Eigen::Vector2d p = a + (b - a) * (static_cast<double>(s) / n);
      grid_.set(static_cast<int>(std::floor(p.x() / r)), static_cast<int>(std::floor(p.y() / r)), cost);
    }
  }
}

// Every lethal cell next to a passable one stamps the disc: the circle centres keep the radius
// from everything lethal (inner lethal cells are covered by their border's discs).
void LocalCostmap::inflate() {
  frontier_.clear();
  const int w = grid_.width(), h = grid_.height();
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      if (grid_.at(i, j) != Grid::kLethal) continue;
      auto open = [&](int a, int b) { return grid_.inside(a, b) && grid_.at(a, b) != Grid::kLethal; };
      if (open(i - 1, j) || open(i + 1, j) || open(i, j - 1) || open(i, j + 1)) frontier_.push_back(j * w + i);
    }
  for (int c : frontier_) {
    const int i = c % w, j = c / w;
    for (auto [di, dj] : disc_) grid_.set(i + di, j + dj, Grid::kLethal);
  }
}

void LocalCostmap::stamp_obstacle(const Obstacle& o) {
  const double k = std::sqrt(-2 * std::log(1 - options_.confidence));  // 2-D chi-square quantile, square-rooted
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(o.cov);
  const double semi_max = k * std::sqrt(std::max(eig.eigenvalues().maxCoeff(), 0.0));
  Eigen::Matrix2d info = o.cov;
  if (std::abs(info.determinant()) < 1e-12) info += Eigen::Matrix2d::Identity() * 1e-6;
  info = info.inverse().eval();
  const double lethal = options_.inflation_radius_m + options_.clearance_m;
  const double reach = semi_max + lethal + options_.soft_m;
  const Eigen::Vector2d c = to_grid(o.mean);
  const double r = grid_.resolution();
  const int i0 = static_cast<int>(std::floor((c.x() - reach) / r)),
            i1 = static_cast<int>(std::floor((c.x() + reach) / r));
  const int j0 = static_cast<int>(std::floor((c.y() - reach) / r)),
            j1 = static_cast<int>(std::floor((c.y() + reach) / r));
  const Eigen::Matrix2d to_world_rot = rotation(origin_.yaw);
  for (int j = std::max(0, j0); j <= std::min(grid_.height() - 1, j1); ++j)
    for (int i = std::max(0, i0); i <= std::min(grid_.width() - 1, i1); ++i) {
      const Eigen::Vector2d d = to_world_rot * (Eigen::Vector2d((i + 0.5) * r, (j + 0.5) * r) - c);
      const double dist = d.norm();
      // Distance outside the ellipse along the ray from its centre.
      const double edge = dist > 1e-9 ? k * dist / std::sqrt(d.dot(info * d)) : 0;
      const double outside = dist - edge;
      std::uint8_t cost = 0;
      if (outside <= lethal)
        cost = Grid::kLethal;
      else if (options_.soft_m > 0 && outside < lethal + options_.soft_m)
        cost = static_cast<std::uint8_t>(options_.near_cost * (1 - (outside - lethal) / options_.soft_m));
      if (cost > grid_.at(i, j)) grid_.set(i, j, cost);
    }
}

void LocalCostmap::update(const Pose2& cav, const std::vector<Obstacle>& obstacles) {
  const Eigen::Vector2d corner =
      Eigen::Vector2d(cav.x, cav.y) + rotation(cav.yaw) * Eigen::Vector2d(-options_.behind_m, -options_.width_m / 2);
  origin_ = {corner.x(), corner.y(), cav.yaw};
  grid_.fill(Grid::kLethal);
  auto on_route = [&](const map::Lanelet& l) { return std::find(route_.begin(), route_.end(), l.id) != route_.end(); };
  // Off-route lanes first, so that the route wins where two lanelets share cells.
  for (const auto& l : map_.lanelets)
    if (!l.crosswalk && !on_route(l)) fill_polygon(l.outline(), options_.off_route_cost);
  for (const auto& l : map_.lanelets)
    if (!l.crosswalk && on_route(l)) {
      fill_polygon(l.outline(), options_.lane_edge_cost);
      fill_polygon(l.strip(0.6), options_.lane_edge_cost / 2);
      fill_polygon(l.strip(0.3), 0);
    }
  for (const auto& l : map_.lanelets) {
    if (l.crosswalk) continue;
    for (const auto* b : {&l.left, &l.right})
      if (blocks(b->kind)) draw_line(b->points, Grid::kLethal);
  }
  inflate();
  for (const auto& o : obstacles) stamp_obstacle(o);
}

}  // namespace cpm::reference::costmap
