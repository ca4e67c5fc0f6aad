#include "cpm/reference/scenario/runner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "cpm/reference/cav/localisation.hpp"
#include "cpm/reference/cav/perception.hpp"
#include "cpm/reference/cav/prediction.hpp"
#include "cpm/reference/cav/reception.hpp"
#include "cpm/reference/control/pure_pursuit.hpp"
#include "cpm/reference/control/speed_profile.hpp"
#include "cpm/reference/costmap.hpp"
#include "cpm/reference/irsu/pipeline.hpp"
#include "cpm/reference/planning/hybrid_astar.hpp"

namespace cpm::reference::scenario {

namespace {

constexpr double kDeg = std::numbers::pi / 180;
constexpr double kStep = 0.1;
constexpr double kOccupied = 1e9;
constexpr double kDefaultLimit = 30 / 3.6;  // a lanelet without speed_limit: urban

/// A polyline with its arc lengths: the route's centreline.
struct Line {
  std::vector<Eigen::Vector2d> p;
  std::vector<double> s;
  void push(const Eigen::Vector2d& q) {
    if (!p.empty() && (q - p.back()).norm() < 1e-6) return;
    s.push_back(p.empty() ? 0 : s.back() + (q - p.back()).norm());
    p.push_back(q);
  }
  double length() const { return s.empty() ? 0 : s.back(); }
  /// The arc length of the point of the line nearest q.
  double project(const Eigen::Vector2d& q) const {
    double best = 1e300, at = 0;
    for (std::size_t i = 1; i < p.size(); ++i) {
      const Eigen::Vector2d d = p[i] - p[i - 1];
      const double l2 = d.squaredNorm();
      const double f = l2 > 0 ? std::clamp((q - p[i - 1]).dot(d) / l2, 0.0, 1.0) : 0;
      const double e = (p[i - 1] + f * d - q).squaredNorm();
      if (e < best) best = e, at = s[i - 1] + f * std::sqrt(l2);
    }
    return at;
  }
  planning::Pose2 pose(double at) const {
    at = std::clamp(at, 0.0, length());
    std::size_t i = 1;
    while (i + 1 < p.size() && s[i] < at) ++i;
    const Eigen::Vector2d d = p[i] - p[i - 1];
    const double l = s[i] - s[i - 1];
    const Eigen::Vector2d q = l > 0 ? Eigen::Vector2d(p[i - 1] + d * ((at - s[i - 1]) / l)) : p[i];
    return {q.x(), q.y(), std::atan2(d.y(), d.x())};
  }
};

using map::inside;

double distance_to_polygon(const std::vector<Eigen::Vector2d>& poly, const Eigen::Vector2d& q) {
  if (inside(poly, q)) return 0;
  double best = 1e300;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Eigen::Vector2d d = poly[i] - poly[j];
    const double f = d.squaredNorm() > 0 ? std::clamp((q - poly[j]).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0;
    best = std::min(best, (poly[j] + f * d - q).norm());
  }
  return best;
}

struct Crossing {
  std::vector<Eigen::Vector2d> outline;
  double stop_line_s = 0;  ///< along the route: the stop line before it, or its own edge
  /// Since when it has been clear: long ago at first, kOccupied while it is occupied.
  double clear_since_s = -1e9;
};

}  // namespace

struct Runner::Impl {
  Definition def;
  RunnerOptions opt;
  control::VehicleParams vehicle;
  LocalFrame frame;
  irsu::Irsu irsu;
  cav::V2xLink link;
  cav::Localisation localisation;
  cav::Perception perception;
  bool manual = false;
  std::size_t manual_index = 0;
  control::VehicleState state;  ///< autonomous: the true state (rear axle)
  std::unique_ptr<costmap::LocalCostmap> costmap;
  planning::HybridAStar planner;
  Line route;
  double goal_s = 0;  ///< the route's end for the rear axle
  std::vector<Crossing> crossings;
  std::int64_t k = 0;

  static irsu::IrsuOptions irsu_options(const Definition& d) {
    irsu::IrsuOptions o;
    o.cpm_version = d.cpm_version;
    o.latitude_deg = d.origin_latitude_deg;
    o.longitude_deg = d.origin_longitude_deg;
    return o;
  }
  static scene::Scenario seeded(scene::Scenario s, std::uint64_t seed) {
    s.seed += seed;
    return s;
  }
  static cav::LinkOptions link_options(const Definition& d, std::uint64_t seed) {
    cav::LinkOptions o;
    o.enabled = d.cav.v2x.enabled;
    o.latency_s = d.cav.v2x.latency_s;
    o.loss_probability = d.cav.v2x.loss_probability;
    o.seed = 1000 + seed;
    return o;
  }
  static cav::LocalisationOptions localisation_options(const Definition& d, std::uint64_t seed) {
    cav::LocalisationOptions o;
    const auto& l = d.cav.localisation;
    o.sigma_corrected_m = l.sigma_corrected_m;
    o.sigma_corrected_heading_deg = l.sigma_heading_deg;
    o.position_random_walk_m_per_sqrt_s = l.random_walk_m_per_sqrt_s;
    o.correction_period_s = l.correction_period_s;
    o.correction_times_s = l.corrections_s;
    o.seed = 2000 + seed;
    return o;
  }

  static cav::PerceptionOptions perception_options() {
    cav::PerceptionOptions o;
    // The IRSU measures a car's visible side, up to its half width off its centre: the CAV's own
    // report lands up to about 1.5 m from its footprint's centre line.
    o.footprint_margin_m = 1.0;
    return o;
  }

  Impl(Definition d, RunnerOptions o)
      : def(std::move(d)),
        opt(o),
        frame(def.origin_latitude_deg, def.origin_longitude_deg),
        irsu(seeded(def.scene, o.seed), irsu_options(def)),
        link(link_options(def, o.seed)),
        localisation(localisation_options(def, o.seed)),
        perception(perception_options()) {
    vehicle.length_m = def.cav.length_m;
    vehicle.width_m = def.cav.width_m;
    manual = !def.cav.manual_road_user.empty();
    if (manual) {
      for (std::size_t i = 0; i < def.scene.road_users.size(); ++i)
        if (def.scene.road_users[i].name == def.cav.manual_road_user) manual_index = i;
      return;
    }
    const double h = def.cav.heading_deg * kDeg;
    state.x = def.cav.start_m.x - vehicle.centre_offset_m() * std::cos(h);
    state.y = def.cav.start_m.y - vehicle.centre_offset_m() * std::sin(h);
    state.yaw = h;
    state.speed_mps = def.cav.speed_mps;
    for (auto id : def.cav.route)
      for (const auto& l : def.map.lanelets)
        if (l.id == id)
          for (const auto& q : l.centreline(1.0)) route.push(q);
    if (route.p.size() < 2) throw std::invalid_argument("scenario: the route has no centreline");
    const Eigen::Vector2d goal(def.cav.goal_m->x, def.cav.goal_m->y);
    goal_s = route.project(goal) - vehicle.centre_offset_m();
    for (const auto& l : def.map.lanelets) {
      if (!l.crosswalk) continue;
      Crossing c;
      c.outline = l.outline();
      // Where the route enters it, then the stop line just before, if the map has one.
      double entry = -1;
      for (double s = 0; s <= route.length(); s += 0.5) {
        const auto q = route.pose(s);
        if (inside(c.outline, {q.x, q.y})) {
          entry = s;
          break;
        }
      }
      if (entry < 0) continue;
      c.stop_line_s = entry - 1.0;
      for (const auto& sl : def.map.stop_lines) {
        const Eigen::Vector2d mid = 0.5 * (sl.points.front() + sl.points.back());
        const double s = route.project(mid);
        const auto on = route.pose(s);
        if (s <= entry && s > entry - 10 && (Eigen::Vector2d(on.x, on.y) - mid).norm() < 4) c.stop_line_s = s;
      }
      crossings.push_back(std::move(c));
    }
    costmap::CostmapOptions co;
    planning::HybridAStarOptions po;
    po.turning_radius_m = vehicle.turning_radius_m() * 1.1;  // some steering left for the controller
    // Replans that search mostly find a free curve within a few expansions: trying it every 5
    // rather than 10 ends them sooner (docs/benchmarks.md).
    po.analytic_every = 5;
    const double third = vehicle.length_m / 3;
    po.footprint.circle_offsets_m = {vehicle.centre_offset_m() - third, vehicle.centre_offset_m(),
                                     vehicle.centre_offset_m() + third};
    po.footprint.circle_radius_m = std::hypot(third / 2, vehicle.width_m / 2);
    co.inflation_radius_m = po.footprint.circle_radius_m;
    costmap = std::make_unique<costmap::LocalCostmap>(def.map, def.cav.route, co);
    planner = planning::HybridAStar(po);
  }

  double limit_at(const Eigen::Vector2d& q) const {
    std::optional<double> v;
    for (const auto& l : def.map.lanelets)
      if (!l.crosswalk && l.contains(q) &&
          std::find(def.cav.route.begin(), def.cav.route.end(), l.id) != def.cav.route.end())
        v = v ? std::min(*v, l.speed_limit_mps.value_or(kDefaultLimit)) : l.speed_limit_mps.value_or(kDefaultLimit);
    return v.value_or(kDefaultLimit);
  }

  bool occupied(const Crossing& c, const std::vector<cav::Track>& tracks) const {
    const double k95 = std::sqrt(-2 * std::log(0.05));
    for (const auto& t : tracks) {
      if (t.cls != RoadUserClass::pedestrian && t.cls != RoadUserClass::cyclist) continue;
      auto touches = [&](const Eigen::Vector4d& x, const Eigen::Matrix4d& p) {
        const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> e(p.topLeftCorner<2, 2>());
        const double semi = k95 * std::sqrt(std::max(0.0, e.eigenvalues().maxCoeff()));
        return distance_to_polygon(c.outline, x.head<2>()) <= semi + opt.crossing_margin_m;
      };
      if (touches(t.state, t.cov)) return true;
      // A track born a step ago has no velocity yet: its prediction would cover every direction
      // and close a crossing it is walking away from.
      if (t.cov.bottomRightCorner<2, 2>().trace() > 2 * opt.max_velocity_sigma_mps * opt.max_velocity_sigma_mps)
        continue;
      for (const auto& p : cav::predict(t, opt.horizon_s, kStep))
        if (touches(p.state, p.cov)) return true;
    }
    return false;
  }

  void drive(StepRecord& r, const Pose& estimate, const std::vector<cav::Track>& tracks) {
    const planning::Pose2 believed{estimate.mean(0), estimate.mean(1), estimate.mean(2)};
    std::vector<costmap::Obstacle> obstacles;
    for (const auto& t : tracks) {
      obstacles.push_back({t.state.head<2>(), t.cov.topLeftCorner<2, 2>()});
      if (t.cls == RoadUserClass::vehicle) continue;  // the IRSU's cars are parked or far: no sweep
      const auto ahead = cav::predict(t, opt.horizon_s, kStep);
      for (std::size_t i = 2; i < ahead.size(); i += 3)  // every 0.3 s: the bloated ellipses overlap
        obstacles.push_back({ahead[i].state.head<2>(), ahead[i].cov.topLeftCorner<2, 2>()});
    }
    costmap->update(believed, obstacles);
    const auto& grid = costmap->grid();
    const double s_cav = route.project({believed.x, believed.y});
    const auto& fp = planner.options().footprint;

    // The goal: along the route, pulled back while it is in collision.
    // Four seconds ahead, within limits: a goal far ahead makes the analytic (Dubins) expansion a
    // long shallow diagonal, so a CAV that moved over to pass would take that long to come back.
    const double ahead = std::clamp(4 * state.speed_mps, opt.goal_min_m, opt.goal_ahead_m);
    const double far = std::min(s_cav + ahead, goal_s);
    planning::Plan plan;
    const auto t0 = std::chrono::steady_clock::now();
    for (double s = far; s > s_cav + 5; s -= 3) {
      const auto g = costmap->to_grid(route.pose(s));
      if (!fp.fits(grid, g)) continue;
      plan = planner.plan(grid, costmap->to_grid(believed), g);
      break;
    }
    r.planning_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    r.planned = plan.found;
    r.plan_failure = plan.found ? "" : plan.failure.empty() ? "no free goal" : plan.failure;
    std::optional<double> stop;
    if (plan.found) {
      for (const auto& q : planning::smooth(plan.path, grid, fp)) r.path.push_back(costmap->to_world(q));
    } else {
      // No way through: follow the lane and stop before what blocks it.
      for (double s = s_cav; s <= std::min(s_cav + opt.goal_ahead_m, route.length()); s += 0.2)
        r.path.push_back(route.pose(s));
      for (std::size_t i = 0; i < r.path.size(); ++i)
        if (!fp.fits(grid, costmap->to_grid(r.path[i]))) {
          stop = std::max(0.0, 0.2 * static_cast<double>(i) - 1.0);
          r.stop_reason = "path blocked";
          break;
        }
    }
    // The route's end and the crossings: rear-axle distances from here.
    const double front = vehicle.length_m - vehicle.rear_overhang_m;
    auto stop_before = [&](double s, const char* why) {
      if (!stop || s < *stop) stop = std::max(0.0, s), r.stop_reason = why;
    };
    if (goal_s - s_cav < opt.goal_ahead_m) stop_before(goal_s - s_cav, "goal");
    for (auto& c : crossings) {
      const double rest = c.stop_line_s - front - opt.stop_margin_m - s_cav;
      if (rest < -0.5 || rest > 40) continue;  // passed (it cannot stop any more), or far
      // Clear only once it has stayed clear for a while: a track the CPMs skip for a step must
      // not start the CAV toward a crossing someone is still on.
      if (occupied(c, tracks))
        c.clear_since_s = kOccupied;
      else if (c.clear_since_s == kOccupied)
        c.clear_since_s = r.t_s;
      if (r.t_s - c.clear_since_s < opt.clear_hold_s) stop_before(rest, "crossing occupied");
    }
    r.stop_at_m = stop;

    std::vector<double> limits;
    limits.reserve(r.path.size());
    for (const auto& q : r.path) limits.push_back(limit_at({q.x, q.y}));
    const auto profile = control::speed_profile(r.path, limits, stop, state.speed_mps, kStep);
    control::VehicleState seen = state;  // the controller works on the estimate
    seen.x = believed.x, seen.y = believed.y, seen.yaw = believed.yaw;
    const double steer = control::pure_pursuit(seen, r.path, vehicle);
    state = control::step(state, steer, profile.accel_mps2, kStep, vehicle);
  }
};

Runner::Runner(Definition definition, RunnerOptions options)
    : impl_(std::make_unique<Impl>(std::move(definition), options)) {}
Runner::~Runner() = default;

bool Runner::done() const { return impl_->irsu.done(); }
const Definition& Runner::definition() const { return impl_->def; }
const cav::V2xLink& Runner::link() const { return impl_->link; }
const control::VehicleParams& Runner::vehicle() const { return impl_->vehicle; }
const planning::Grid* Runner::costmap(planning::Pose2* origin) const {
  if (!impl_->costmap) return nullptr;
  if (origin) *origin = impl_->costmap->origin();
  return &impl_->costmap->grid();
}

StepRecord Runner::step() {
  auto& m = *impl_;
  StepRecord r;
  r.t_s = static_cast<double>(m.k) * kStep;
  // The CAV's true pose now: the driver's path, or where its own control took it.
  const double off = m.vehicle.centre_offset_m();
  ActorState cav{"cav"};
  Eigen::Vector3d rear;
  if (m.manual) {
    const auto st = m.def.scene.road_users[m.manual_index].at(r.t_s);
    const double h = st.heading_deg * kDeg;
    cav.x = st.position_m.x, cav.y = st.position_m.y, cav.heading_deg = st.heading_deg;
    cav.speed_mps = std::hypot(st.velocity_mps.x, st.velocity_mps.y);
    rear << cav.x - off * std::cos(h), cav.y - off * std::sin(h), h;
  } else {
    cav.x = m.state.x + off * std::cos(m.state.yaw), cav.y = m.state.y + off * std::sin(m.state.yaw);
    cav.heading_deg = m.state.yaw / kDeg, cav.speed_mps = m.state.speed_mps;
    rear << m.state.x, m.state.y, m.state.yaw;
  }
  r.actors.push_back(cav);
  for (const auto& u : m.def.scene.road_users) {
    if (m.manual && u.name == m.def.cav.manual_road_user) continue;
    const auto st = u.at(r.t_s);
    if (!st.present) continue;
    r.actors.push_back(
        {u.name, st.position_m.x, st.position_m.y, st.heading_deg, std::hypot(st.velocity_mps.x, st.velocity_mps.y)});
  }

  std::vector<irsu::Actor> actors;
  if (!m.manual)
    actors.push_back(
        {scene::Kind::car, m.vehicle.length_m, m.vehicle.width_m, 1.5, {cav.x, cav.y}, cav.heading_deg, cav.speed_mps});
  const auto sensed = m.irsu.step(actors);
  for (const auto& c : sensed.cpms) m.link.send(c, m.irsu.options(), r.t_s);
  std::vector<cav::Reception> receptions;
  for (const auto& f : m.link.deliver(r.t_s)) {
    auto got = cav::receive(f.frame, m.frame);
    if (got)
      receptions.push_back(std::move(*got.value));
    else
      ++r.reception_errors;
  }
  r.receptions = static_cast<int>(receptions.size());
  const Pose estimate = m.localisation.estimate(r.t_s, rear);
  r.sigma_position_m = m.localisation.sigma_position_m(r.t_s);
  cav::Footprint fp{m.vehicle.length_m, m.vehicle.width_m, off};
  const auto perceived = m.perception.step(r.t_s, receptions, estimate, fp);
  r.tracks = perceived.tracks;
  if (!m.manual) m.drive(r, estimate, r.tracks);
  ++m.k;
  return r;
}

}  // namespace cpm::reference::scenario
