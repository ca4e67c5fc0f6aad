#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "cpm/reference/planning/hybrid_astar.hpp"
#include "footprint_cost.hpp"

namespace cpm::reference::planning {
namespace {

// The descent ends when a pass moves no point by more than kConverged_m (far below a cell), or
// when kStalledPasses passes in a row do not shrink the largest move: the cost term is a step at
// every cell border, so points next to one chatter there instead of settling.
constexpr double kConverged_m = 1e-5;
constexpr int kStalledPasses = 10;

double dot_heading(double dx, double dy, double yaw) { return dx * std::cos(yaw) + dy * std::sin(yaw); }

}  // namespace

std::vector<Pose2> smooth(const std::vector<Pose2>& path, const Grid& grid, const Footprint& footprint,
                          const SmoothingOptions& o) {
  if (!(o.smoothness_weight >= 0 && o.data_weight >= 0 && o.cost_weight >= 0) || o.iterations < 0 ||
      !std::isfinite(o.smoothness_weight + o.data_weight + o.cost_weight))
    throw std::invalid_argument("smooth: weights must be finite and >= 0, iterations >= 0");
  const std::size_t n = path.size();
  std::vector<Pose2> out = path;
  if (n < 3) return out;

  // A point keeps its place and its heading when it is an end, a cusp (the direction of travel
  // changes there: rounding it off would drive through it) or when the heading its neighbours
  // give it would not fit.
  std::vector<char> pinned(n, 0), backward(n, 0);
  pinned[0] = pinned[n - 1] = 1;
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const Pose2 &a = path[i - 1], &p = path[i], &b = path[i + 1];
    const double in = dot_heading(p.x - a.x, p.y - a.y, p.yaw), ahead = dot_heading(b.x - p.x, b.y - p.y, p.yaw);
    backward[i] = dot_heading(b.x - a.x, b.y - a.y, p.yaw) < 0;
    if ((in < 0) != (ahead < 0)) pinned[i] = 1;
  }
  // The heading of point i from its neighbours, turned round where the path is driven backwards.
  const auto pose_at = [&](std::size_t i) {
    if (pinned[i]) return Pose2{out[i].x, out[i].y, path[i].yaw};
    const double yaw = std::atan2(out[i + 1].y - out[i - 1].y, out[i + 1].x - out[i - 1].x);
    return Pose2{out[i].x, out[i].y, detail::wrap_angle(backward[i] ? yaw + M_PI : yaw)};
  };
  const auto fits = [&](std::size_t i) { return footprint.fits(grid, pose_at(i)); };
  for (std::size_t i = 1; i + 1 < n; ++i)
    if (!fits(i)) pinned[i] = 1;

  const double r = grid.resolution();
  const double push = o.cost_weight * r / (2 * 252.0);  // m per unit of cost difference across two cells
  double least = std::numeric_limits<double>::infinity();
  int stalled = 0;
  for (int it = 0; it < o.iterations; ++it) {
    double moved = 0;  // the largest move of this pass
    for (std::size_t i = 1; i + 1 < n; ++i) {
      if (pinned[i]) continue;
      const Pose2 old = out[i];
      double dx = o.data_weight * (path[i].x - old.x) + o.smoothness_weight * (out[i - 1].x + out[i + 1].x - 2 * old.x);
      double dy = o.data_weight * (path[i].y - old.y) + o.smoothness_weight * (out[i - 1].y + out[i + 1].y - 2 * old.y);
      if (o.cost_weight > 0) {
        // Down the cost slope under the footprint's circles (central differences over a cell).
        const Pose2 p = pose_at(i);
        const double c = std::cos(p.yaw), s = std::sin(p.yaw);
        double gx = 0, gy = 0;
        for (double d : footprint.circle_offsets_m) {
          const double x = p.x + d * c, y = p.y + d * s;
          gx += static_cast<double>(grid.cost_at(x + r, y)) - grid.cost_at(x - r, y);
          gy += static_cast<double>(grid.cost_at(x, y + r)) - grid.cost_at(x, y - r);
        }
        const double k = push / static_cast<double>(footprint.circle_offsets_m.size());
        dx -= k * gx;
        dy -= k * gy;
      }
      out[i].x += dx;
      out[i].y += dy;
      // The move turns the neighbours' headings too (a pinned one keeps its own): all must still fit.
      if (!fits(i) || (!pinned[i - 1] && !fits(i - 1)) || (!pinned[i + 1] && !fits(i + 1))) {
        out[i] = old;
        continue;
      }
      moved = std::max(moved, std::abs(dx) + std::abs(dy));
    }
    if (moved < kConverged_m) break;
    if (moved < 0.99 * least) {
      least = moved;
      stalled = 0;
    } else if (++stalled == kStalledPasses) {
      break;
    }
  }
  for (std::size_t i = 1; i + 1 < n; ++i) out[i].yaw = pose_at(i).yaw;
  return out;
}

}  // namespace cpm::reference::planning
