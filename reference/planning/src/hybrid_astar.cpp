#include "cpm/reference/planning/hybrid_astar.hpp"

#include <ompl/base/spaces/ReedsSheppStateSpace.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <new>
#include <stdexcept>
#include <string>

#include "dubins.hpp"
#include "footprint_cost.hpp"

namespace cpm::reference::planning {
namespace {

namespace ob = ompl::base;
using detail::advance;
using detail::footprint_cost;
using detail::wrap_angle;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr float kInfF = std::numeric_limits<float>::infinity();
constexpr double kAnalyticAlwaysWithin_m = 10.0;

void check(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("hybrid A*: " + what);
}

void validate(const HybridAStarOptions& o) {
  // NaN fails every comparison, so each check rejects it as well.
  check(o.headings >= 4, "headings must be >= 4");
  check(o.turning_radius_m > 0 && std::isfinite(o.turning_radius_m), "turning_radius_m must be > 0");
  check(o.step_m >= 0 && std::isfinite(o.step_m), "step_m must be >= 0 (0: just over a cell's diagonal)");
  check(o.reverse_penalty >= 1 && std::isfinite(o.reverse_penalty), "reverse_penalty must be >= 1");
  check(o.turn_penalty >= 1 && std::isfinite(o.turn_penalty), "turn_penalty must be >= 1");
  check(o.turn_change_penalty >= 0 && std::isfinite(o.turn_change_penalty), "turn_change_penalty must be >= 0");
  check(o.cost_weight >= 0 && std::isfinite(o.cost_weight), "cost_weight must be >= 0");
  check(o.analytic_every >= 1, "analytic_every must be >= 1");
  check(o.max_expansions >= 1, "max_expansions must be >= 1");
  check(o.goal_tolerance_m >= 0 && std::isfinite(o.goal_tolerance_m), "goal_tolerance_m must be >= 0");
  check(!o.footprint.circle_offsets_m.empty(), "the footprint needs at least one circle");
  for (double d : o.footprint.circle_offsets_m) check(std::isfinite(d), "footprint circle offsets must be finite");
}

bool finite(const Pose2& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.yaw); }

// A motion primitive: an arc (or a straight line) of signed length, sampled so that no circle of
// the footprint moves more than a cell between two checks.
struct Primitive {
  double curvature;  // 1/m, > 0 left
  double length;     // m, < 0 backwards
  double cost_factor;
  int first_sample, samples;  // into Impl::samples: the body-frame poses, the last one the end
  bool reverse;
};

struct Node {
  double x, y, yaw, g;
  int parent;
  std::int8_t primitive;  // -1: the start
  bool closed;
};

struct OpenEntry {
  double f, h;
  int node;
};
// std::push_heap keeps the largest on top: "larger" is the worse entry. On equal f the one nearer
// the goal first, which ends the search sooner; all ties are broken the same way every call.
bool worse(const OpenEntry& a, const OpenEntry& b) { return a.f != b.f ? a.f > b.f : a.h > b.h; }

}  // namespace

struct HybridAStar::Impl {
  HybridAStarOptions o;
  double bin_width;
  double reach;  // the farthest circle from the rear axle, m

  // Reeds-Shepp curves (with `reverse`); OMPL's lengths are in turning radii. Dubins: dubins.hpp.
  ob::ReedsSheppStateSpace reeds_shepp;
  ob::State* from;
  ob::State* to;

  // Per grid shape (width, height, resolution): the primitives and the state arrays.
  int width = 0, height = 0;
  double resolution = 0, step = 0;
  std::vector<Primitive> primitives;
  std::vector<Pose2> samples;
  std::vector<double> sample_cos, sample_sin;  // of each sample's yaw: a successor's heading by sum
  // One entry per state (2.2 M on a 300 x 100 grid with 72 headings), of which a search touches
  // a few thousand: zeroed pages from calloc (mapped lazily by the kernel for a block this size)
  // and an uninitialised slot array, so that the first call does not fault in 17 MB.
  struct Free {
    void operator()(void* p) const { std::free(p); }
  };
  std::unique_ptr<std::uint32_t[], Free> stamp;  // == generation: slot holds this call's node of the state
  std::unique_ptr<int[], Free> slot;
  std::size_t states = 0;
  std::uint32_t generation = 0;

  // Per call, cleared but never shrunk.
  std::vector<Node> nodes;
  std::vector<OpenEntry> open;
  std::vector<float> distance;  // the 2-D Dijkstra from the goal cell, m (cost weighted)
  std::vector<std::pair<float, int>> frontier;
  std::vector<int> chain;
  std::vector<Pose2> curve;
  std::vector<bool> curve_reversing;

  explicit Impl(HybridAStarOptions options)
      : o(std::move(options)), bin_width(2 * M_PI / o.headings), reeds_shepp(o.turning_radius_m) {
    reach = 0;
    for (double d : o.footprint.circle_offsets_m) reach = std::max(reach, std::abs(d));
    from = reeds_shepp.allocState();
    to = reeds_shepp.allocState();
  }
  ~Impl() {
    reeds_shepp.freeState(from);
    reeds_shepp.freeState(to);
  }
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;

  static void set(ob::State* s, const Pose2& p) {
    auto* se2 = s->as<ob::SE2StateSpace::StateType>();
    se2->setXY(p.x, p.y);
    se2->setYaw(p.yaw);
  }

  /// How many checks a motion of this length and curvature needs: the farthest circle travels
  /// |length| * sqrt(1 + (curvature * reach)^2), at most one cell between two.
  int checks_for(double length, double curvature) const {
    const double travel = std::abs(length) * std::sqrt(1 + curvature * curvature * reach * reach);
    return std::max(1, static_cast<int>(std::ceil(travel / resolution - 1e-9)));
  }

  void prepare(const Grid& grid) {
    const double r = grid.resolution();
    if (r != resolution) {
      resolution = r;
      // At least just over a cell's diagonal, so that every primitive leaves the cell it starts
      // in; then up to an arc that turns a whole number of heading bins. A shorter arc would end,
      // from some headings, in the bin of the straight primitive, in the same state: the turn
      // would lose to the cheaper straight and the search could not turn further.
      const double least = std::max(o.step_m, r * std::sqrt(2.0) * 1.05);
      const double bin_arc = o.turning_radius_m * bin_width;
      step = bin_arc * std::ceil(least / bin_arc - 1e-9);
      primitives.clear();
      samples.clear();
      sample_cos.clear();
      sample_sin.clear();
      const double k = 1 / o.turning_radius_m;
      for (bool reverse : {false, true}) {
        if (reverse && !o.reverse) break;
        for (double curvature : {k, 0.0, -k}) {
          Primitive p{curvature, reverse ? -step : step, curvature != 0 ? o.turn_penalty : 1.0, 0, 0, reverse};
          if (reverse) p.cost_factor *= o.reverse_penalty;
          p.first_sample = static_cast<int>(samples.size());
          p.samples = checks_for(step, curvature);
          for (int n = 1; n <= p.samples; ++n) {
            const double s = p.length * n / p.samples, th = curvature * s;
            if (curvature == 0)
              samples.push_back({s, 0, 0});
            else
              samples.push_back({std::sin(th) / curvature, (1 - std::cos(th)) / curvature, th});
            sample_cos.push_back(std::cos(samples.back().yaw));
            sample_sin.push_back(std::sin(samples.back().yaw));
          }
          primitives.push_back(p);
        }
      }
    }
    if (grid.width() != width || grid.height() != height) {
      width = grid.width();
      height = grid.height();
      const std::size_t states = static_cast<std::size_t>(width) * height * o.headings;
      if (states > static_cast<std::size_t>(std::numeric_limits<int>::max()))
        throw std::invalid_argument("hybrid A*: the grid has too many cells for the state space");
      this->states = states;
      stamp.reset(static_cast<std::uint32_t*>(std::calloc(states, sizeof(std::uint32_t))));
      slot.reset(static_cast<int*>(std::malloc(states * sizeof(int))));
      if (!stamp || !slot) throw std::bad_alloc();
      generation = 0;
      distance.resize(static_cast<std::size_t>(width) * height);
    }
    if (++generation == 0) {  // wrapped: old stamps could match again
      std::fill(stamp.get(), stamp.get() + states, 0u);
      generation = 1;
    }
  }

  /// The cell of a point, -1 outside the grid (compared as doubles: a far point would overflow int).
  int cell_of(double x, double y) const {
    const double i = std::floor(x / resolution), j = std::floor(y / resolution);
    if (!(i >= 0 && j >= 0 && i < width && j < height)) return -1;
    return static_cast<int>(j) * width + static_cast<int>(i);
  }
  /// The state (cell, heading bin) of a pose whose cell is in the grid.
  int state_of(const Pose2& p) const {
    double a = std::fmod(p.yaw, 2 * M_PI);
    if (a < 0) a += 2 * M_PI;
    const int k = static_cast<int>(std::lround(a / bin_width)) % o.headings;
    return cell_of(p.x, p.y) * o.headings + k;
  }

  /// Dijkstra over the 8-connected non-lethal cells from the goal's cell: the heuristic's
  /// obstacle term, once per call. An edge costs its length weighted like the search's cost
  /// term by the cell it enters.
  void dijkstra(const Grid& grid, const Pose2& goal) {
    std::fill(distance.begin(), distance.end(), kInfF);
    frontier.clear();
    const auto cmp = [](const std::pair<float, int>& a, const std::pair<float, int>& b) { return a.first > b.first; };
    const int g = cell_of(goal.x, goal.y);
    distance[g] = 0;
    frontier.push_back({0.0f, g});
    const float r = static_cast<float>(resolution), diag = r * static_cast<float>(std::sqrt(2.0));
    const float weight = static_cast<float>(o.cost_weight / 252.0);
    const std::uint8_t* cells = grid.cells().data();
    while (!frontier.empty()) {
      std::pop_heap(frontier.begin(), frontier.end(), cmp);
      const auto [d, c] = frontier.back();
      frontier.pop_back();
      if (d > distance[c]) continue;
      const int i = c % width, j = c / width;
      for (int dj = -1; dj <= 1; ++dj) {
        const int nj = j + dj;
        if (nj < 0 || nj >= height) continue;
        for (int di = -1; di <= 1; ++di) {
          const int ni = i + di;
          if ((di == 0 && dj == 0) || ni < 0 || ni >= width) continue;
          const int n = nj * width + ni;
          const std::uint8_t cost = cells[n];
          if (cost >= Grid::kLethal) continue;
          const float nd = d + (di != 0 && dj != 0 ? diag : r) * (1 + weight * cost);
          if (nd < distance[n]) {
            distance[n] = nd;
            frontier.push_back({nd, n});
            std::push_heap(frontier.begin(), frontier.end(), cmp);
          }
        }
      }
    }
  }

  double curve_length(const Pose2& a, const Pose2& b) {
    if (!o.reverse) return detail::dubins(a, b, o.turning_radius_m).length;
    set(from, a);
    set(to, b);
    return reeds_shepp.distance(from, to);
  }

  /// The larger of the curve's length and the Dijkstra distance; infinite from a cell the goal
  /// cannot be reached from.
  double heuristic(const Pose2& p, const Pose2& goal) {
    const int cell = cell_of(p.x, p.y);
    const float d = cell < 0 ? kInfF : distance[cell];
    if (d == kInfF) return kInf;
    const double forward = detail::dubins(p, goal, o.turning_radius_m).length;
    if (!o.reverse) return std::max(static_cast<double>(d), forward);
    // Reeds-Shepp is some 14 times the instructions of Dubins, and never longer (a Dubins curve
    // is one of its candidates): when the Dubins length is within the Dijkstra's, so is it.
    if (forward <= d) return d;
    set(from, p);
    set(to, goal);
    return std::max(static_cast<double>(d), reeds_shepp.distance(from, to));
  }

  /// The analytic curve from `a` to the goal into `curve` (without `a`, ending exactly on the
  /// goal), when every sample fits and none is costlier than the curve's two ends: the search
  /// would otherwise take any free shortcut through a costly band. OMPL gives a Reeds-Shepp
  /// curve's words (segment types and lengths); the samples are walked along them here, because
  /// OMPL's own interpolate() allocates a state per call.
  bool analytic(const Grid& grid, const Pose2& a, const Pose2& goal, std::uint8_t goal_cost) {
    curve.clear();
    curve_reversing.clear();
    const std::uint8_t limit = std::max(footprint_cost(grid, o.footprint, a), goal_cost);
    const double rho = o.turning_radius_m, k = 1 / rho;
    detail::Curve c;
    if (o.reverse) {
      set(from, a);
      set(to, goal);
      const auto path = reeds_shepp.reedsShepp(from, to);
      for (int q = 0; q < 5; ++q) {
        const auto type = path.type_[q];
        if (type == ob::ReedsSheppStateSpace::RS_NOP || path.length_[q] == 0) continue;
        c.segments[c.count++] = {type == ob::ReedsSheppStateSpace::RS_LEFT    ? k
                                 : type == ob::ReedsSheppStateSpace::RS_RIGHT ? -k
                                                                              : 0.0,
                                 path.length_[q] * rho};
        c.length += std::abs(path.length_[q]) * rho;
      }
    } else {
      c = detail::dubins(a, goal, rho);
    }
    // Where the words lead, walked exactly: a curve that misses the goal (rounding in a
    // degenerate case) is refused rather than bent onto it.
    Pose2 end = a;
    for (int q = 0; q < c.count; ++q) end = advance(end, c.segments[q].curvature, c.segments[q].length);
    if (std::hypot(end.x - goal.x, end.y - goal.y) > 1e-6 || std::abs(wrap_angle(end.yaw - goal.yaw)) > 1e-6)
      return false;
    const int n = checks_for(c.length, k);
    // Walk the segments: `base` is the pose where segment q begins, `begin` its arc length.
    Pose2 base = a;
    int q = 0;
    double begin = 0;
    for (int sample = 1; sample <= n; ++sample) {
      const double along = c.length * sample / n;
      while (q + 1 < c.count && along > begin + std::abs(c.segments[q].length)) {
        base = advance(base, c.segments[q].curvature, c.segments[q].length);
        begin += std::abs(c.segments[q].length);
        ++q;
      }
      const bool backwards = c.count > 0 && c.segments[q].length < 0;
      const Pose2 p =
          sample == n ? goal : advance(base, c.segments[q].curvature, backwards ? begin - along : along - begin);
      if (footprint_cost(grid, o.footprint, p) > limit) return false;
      curve.push_back(p);
      curve_reversing.push_back(backwards);
    }
    return true;
  }

  Pose2 apply(const Node& n, const Pose2& body, double c, double s) const {
    return {n.x + c * body.x - s * body.y, n.y + s * body.x + c * body.y, wrap_angle(n.yaw + body.yaw)};
  }

  /// The path from the start to node `last`, then the analytic curve when `with_curve`.
  void build(Plan& plan, int last, bool with_curve) {
    chain.clear();
    for (int k = last; k >= 0; k = nodes[k].parent) chain.push_back(k);
    // Sized once: the path is the call's only allocation once the buffers are warm.
    std::size_t size = 1 + (with_curve ? curve.size() : 0);
    for (std::size_t k = 0; k + 1 < chain.size(); ++k) size += primitives[nodes[chain[k]].primitive].samples;
    plan.path.clear();
    plan.reversing.clear();
    plan.path.reserve(size);
    plan.reversing.reserve(size);
    const Node& start = nodes[chain.back()];
    plan.path.push_back({start.x, start.y, start.yaw});
    plan.reversing.push_back(false);
    for (auto it = chain.rbegin() + 1; it != chain.rend(); ++it) {
      const Node& n = nodes[*it];
      const Node& parent = nodes[n.parent];
      const Primitive& p = primitives[n.primitive];
      const double c = std::cos(parent.yaw), s = std::sin(parent.yaw);
      for (int k = 0; k + 1 < p.samples; ++k) {
        plan.path.push_back(apply(parent, samples[p.first_sample + k], c, s));
        plan.reversing.push_back(p.reverse);
      }
      plan.path.push_back({n.x, n.y, n.yaw});  // the node's own pose, bit for bit
      plan.reversing.push_back(p.reverse);
    }
    if (with_curve) {
      plan.path.insert(plan.path.end(), curve.begin(), curve.end());
      plan.reversing.insert(plan.reversing.end(), curve_reversing.begin(), curve_reversing.end());
    }
    plan.length_m = 0;
    for (std::size_t k = 1; k < plan.path.size(); ++k)
      plan.length_m += std::hypot(plan.path[k].x - plan.path[k - 1].x, plan.path[k].y - plan.path[k - 1].y);
    plan.found = true;
  }

  void push(int node, double h) {
    open.push_back({nodes[node].g + h, h, node});
    std::push_heap(open.begin(), open.end(), worse);
  }

  /// The plan of the first expansion alone: the analytic curve from the start, when it is free.
  /// It needs no heuristic, so the 2-D Dijkstra (a fifth of a replan) is not run for it: on an
  /// open road most replans end here.
  bool direct(Plan& plan, const Grid& grid, const Pose2& start, const Pose2& goal) {
    if (!analytic(grid, start, goal, footprint_cost(grid, o.footprint, goal))) return false;
    nodes.clear();
    nodes.push_back({start.x, start.y, wrap_angle(start.yaw), 0.0, -1, -1, false});
    plan.expansions = 1;
    build(plan, 0, true);
    return true;
  }

  Plan search(const Grid& grid, const Pose2& start, const Pose2& goal) {
    Plan plan;
    nodes.clear();
    open.clear();
    const std::uint8_t goal_cost = footprint_cost(grid, o.footprint, goal);
    nodes.push_back({start.x, start.y, wrap_angle(start.yaw), 0.0, -1, -1, false});
    const int s0 = state_of(start);
    stamp[s0] = generation;
    slot[s0] = 0;
    {
      // The start's own cell may be lethal with its circles free; only its successors are pruned.
      const double h = heuristic(start, goal);
      push(0, h == kInf ? curve_length(start, goal) : h);
    }
    const double weight = o.cost_weight / 252.0;
    while (!open.empty()) {
      std::pop_heap(open.begin(), open.end(), worse);
      const int current = open.back().node;
      open.pop_back();
      if (nodes[current].closed) continue;
      if (plan.expansions >= o.max_expansions) {
        plan.failure = "no path within " + std::to_string(o.max_expansions) + " expansions";
        return plan;
      }
      nodes[current].closed = true;
      ++plan.expansions;
      const Node n = nodes[current];  // a copy: nodes may grow below
      const Pose2 pose{n.x, n.y, n.yaw};
      const double to_goal = std::hypot(goal.x - n.x, goal.y - n.y);
      if (to_goal <= o.goal_tolerance_m && std::abs(wrap_angle(goal.yaw - n.yaw)) <= bin_width) {
        build(plan, current, false);
        return plan;
      }
      if (((plan.expansions - 1) % o.analytic_every == 0 || to_goal <= kAnalyticAlwaysWithin_m) &&
          analytic(grid, pose, goal, goal_cost)) {
        build(plan, current, true);
        return plan;
      }
      const double c = std::cos(n.yaw), s = std::sin(n.yaw);
      for (int k = 0; k < static_cast<int>(primitives.size()); ++k) {
        const Primitive& p = primitives[k];
        std::uint8_t worst = 0;
        Pose2 end;
        for (int q = 0; q < p.samples; ++q) {
          const int i = p.first_sample + q;
          end = apply(n, samples[i], c, s);
          // cos and sin of the end's heading as sums of the node's and the sample's: no libm call.
          worst = std::max(worst, footprint_cost(grid, o.footprint, end, c * sample_cos[i] - s * sample_sin[i],
                                                 s * sample_cos[i] + c * sample_sin[i]));
          if (worst >= Grid::kLethal) break;
        }
        // The rear axle may be off the grid with every circle on it (a footprint all ahead of it).
        if (worst >= Grid::kLethal || cell_of(end.x, end.y) < 0) continue;
        const int state = state_of(end);
        const bool known = stamp[state] == generation;
        if (known && nodes[slot[state]].closed) continue;
        const double length = std::abs(p.length);
        double g = n.g + length * (p.cost_factor + weight * worst);
        if (n.primitive >= 0 && primitives[n.primitive].curvature != p.curvature) g += o.turn_change_penalty * length;
        if (known && g >= nodes[slot[state]].g) continue;
        const double h = heuristic(end, goal);
        if (h == kInf) continue;
        int id;
        if (known) {
          id = slot[state];
        } else {
          id = static_cast<int>(nodes.size());
          nodes.emplace_back();
          stamp[state] = generation;
          slot[state] = id;
        }
        nodes[id] = {end.x, end.y, end.yaw, g, current, static_cast<std::int8_t>(k), false};
        push(id, h);
      }
    }
    plan.failure = "the goal cannot be reached";
    return plan;
  }
};

HybridAStar::HybridAStar(HybridAStarOptions options) {
  validate(options);
  impl_ = std::make_unique<Impl>(std::move(options));
}
HybridAStar::~HybridAStar() = default;
HybridAStar::HybridAStar(HybridAStar&&) noexcept = default;
HybridAStar& HybridAStar::operator=(HybridAStar&&) noexcept = default;

const HybridAStarOptions& HybridAStar::options() const { return impl_->o; }

Plan HybridAStar::plan(const Grid& grid, const Pose2& start, const Pose2& goal) {
  Plan plan;
  Impl& m = *impl_;
  m.prepare(grid);
  const Footprint& fp = m.o.footprint;
  if (!finite(start) || m.cell_of(start.x, start.y) < 0)
    plan.failure = "start is outside the grid";
  else if (!finite(goal) || m.cell_of(goal.x, goal.y) < 0)
    plan.failure = "goal is outside the grid";
  else if (!fp.fits(grid, start))
    plan.failure = "start is in collision";
  else if (!fp.fits(grid, goal))
    plan.failure = "goal is in collision";
  if (!plan.failure.empty()) return plan;
  if (m.direct(plan, grid, start, goal)) return plan;
  m.dijkstra(grid, goal);
  return m.search(grid, start, goal);
}

}  // namespace cpm::reference::planning
