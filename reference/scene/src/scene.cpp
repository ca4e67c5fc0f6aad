#include "cpm/reference/scene.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "cpm/reference/json_fields.hpp"

namespace cpm::reference::scene {

std::string_view to_string(Kind k) {
  switch (k) {
    case Kind::pedestrian: return "pedestrian";
    case Kind::cyclist: return "cyclist";
    case Kind::car: return "car";
  }
  return "?";
}

std::optional<Kind> kind_of(std::string_view name) {
  for (Kind k : {Kind::pedestrian, Kind::cyclist, Kind::car})
    if (to_string(k) == name) return k;
  return std::nullopt;
}

Trajectory::Trajectory(std::vector<Waypoint> points, bool loop) : points_(std::move(points)), loop_(loop) {
  if (loop_) points_.push_back({points_.front().position_m, points_.front().speed_mps});
  times_.push_back(0);
  for (std::size_t i = 0; i + 1 < points_.size(); ++i) {
    const double d = std::hypot(points_[i + 1].position_m.x - points_[i].position_m.x,
                                points_[i + 1].position_m.y - points_[i].position_m.y);
    times_.push_back(times_.back() + d / points_[i].speed_mps);
  }
}

Trajectory Trajectory::figure_eight(Vec2 c, double r, double speed) {
  // 5 degree steps: the chords are 0.03 % shorter than the arcs
  constexpr int kSteps = 72;
  std::vector<Waypoint> w;
  for (int i = 0; i < kSteps; ++i) {  // the right circle (centre c + r) clockwise from its leftmost point
    const double a = std::numbers::pi - 2 * std::numbers::pi * i / kSteps;
    w.push_back({{c.x + r + r * std::cos(a), c.y + r * std::sin(a)}, speed});
  }
  for (int i = 0; i < kSteps; ++i) {  // then the left circle (centre c - r) counter-clockwise from its rightmost
    const double a = 2 * std::numbers::pi * i / kSteps;
    w.push_back({{c.x - r + r * std::cos(a), c.y + r * std::sin(a)}, speed});
  }
  return Trajectory(std::move(w), true);
}

Trajectory::State Trajectory::at(double t) const {
  State s;
  const double end = times_.back();
  if (t < 0 || end <= 0 || (!loop_ && t > end)) return s;
  if (loop_) t = std::fmod(t, end);
  auto it = std::upper_bound(times_.begin(), times_.end(), t);
  std::size_t i = static_cast<std::size_t>(std::max<std::ptrdiff_t>(it - times_.begin() - 1, 0));
  if (i + 1 >= points_.size()) i = points_.size() - 2;  // t == end of an open path: its last point
  const Vec2 a = points_[i].position_m, b = points_[i + 1].position_m;
  const double len = std::hypot(b.x - a.x, b.y - a.y);
  const double f = times_[i + 1] > times_[i] ? (t - times_[i]) / (times_[i + 1] - times_[i]) : 0.0;
  s.present = true;
  s.position_m = {a.x + (b.x - a.x) * f, a.y + (b.y - a.y) * f};
  if (len > 0) {
    const double v = points_[i].speed_mps;
    s.velocity_mps = {(b.x - a.x) / len * v, (b.y - a.y) / len * v};
    s.heading_deg = std::atan2(b.y - a.y, b.x - a.x) * 180 / std::numbers::pi;
  }
  return s;
}

std::string Error::to_string() const { return "scenario: " + (path.empty() ? "(document)" : path) + ": " + message; }

namespace {

using nlohmann::json;

using namespace json_fields;

constexpr double kMaxSpeed_mps = 70;  // beyond any road user

Trajectory trajectory(const json& j, const std::string& path) {
  only(j, path, {"figure_eight", "waypoints", "loop"});
  if (j.contains("figure_eight") == j.contains("waypoints"))
    fail(path, "needs exactly one of figure_eight and waypoints");
  if (j.contains("figure_eight")) {
    if (j.contains("loop")) fail(path_member(path, "loop"), "a figure-eight always loops");
    const std::string p = path_member(path, "figure_eight");
    const json& f = j["figure_eight"];
    only(f, p, {"centre_m", "radius_m", "speed_mps"});
    return Trajectory::figure_eight(
        point(member(f, p, "centre_m"), path_member(p, "centre_m")),
        number(member(f, p, "radius_m"), path_member(p, "radius_m"), 0, 1e4, true),
        number(member(f, p, "speed_mps"), path_member(p, "speed_mps"), 0, kMaxSpeed_mps, true));
  }
  const std::string p = path_member(path, "waypoints");
  const json& w = j["waypoints"];
  if (!w.is_array() || w.size() < 2) fail(p, "must be a list of at least 2 waypoints");
  std::vector<Waypoint> points;
  for (std::size_t i = 0; i < w.size(); ++i) {
    const std::string pi = path_element(p, i);
    only(w[i], pi, {"position_m", "speed_mps"});
    points.push_back({point(member(w[i], pi, "position_m"), path_member(pi, "position_m")),
                      number(member(w[i], pi, "speed_mps"), path_member(pi, "speed_mps"), 0, kMaxSpeed_mps, true)});
  }
  bool loop = false;
  if (j.contains("loop")) {
    if (!j["loop"].is_boolean()) fail(path_member(path, "loop"), "must be true or false");
    loop = j["loop"].get<bool>();
  }
  return Trajectory(std::move(points), loop);
}

Scenario scenario(const json& j) {
  only(j, "", {"name", "seed", "duration_s", "buildings", "road_users"});
  Scenario s;
  const json& name = member(j, "", "name");
  if (!name.is_string() || name.get<std::string>().empty()) fail("name", "must be a non-empty string");
  s.name = name.get<std::string>();
  if (j.contains("seed")) {
    if (!j["seed"].is_number_unsigned()) fail("seed", "must be an integer >= 0");
    s.seed = j["seed"].get<std::uint64_t>();
  }
  s.duration_s = number(member(j, "", "duration_s"), "duration_s", 0, 86400, true);
  if (j.contains("buildings")) {
    const json& b = j["buildings"];
    if (!b.is_array()) fail("buildings", "must be a list");
    for (std::size_t i = 0; i < b.size(); ++i) {
      const std::string p = path_element("buildings", i);
      only(b[i], p, {"footprint_m", "height_m"});
      Building out;
      const json& f = member(b[i], p, "footprint_m");
      const std::string pf = path_member(p, "footprint_m");
      if (!f.is_array() || f.size() < 3) fail(pf, "must be a list of at least 3 corners [x, y]");
      for (std::size_t k = 0; k < f.size(); ++k) out.footprint_m.push_back(point(f[k], path_element(pf, k)));
      out.height_m = number(member(b[i], p, "height_m"), path_member(p, "height_m"), 0, 1000, true);
      s.buildings.push_back(std::move(out));
    }
  }
  const json& r = member(j, "", "road_users");
  if (!r.is_array()) fail("road_users", "must be a list");
  for (std::size_t i = 0; i < r.size(); ++i) {
    const std::string p = path_element("road_users", i);
    only(r[i], p, {"name", "kind", "size_m", "start_s", "trajectory"});
    RoadUser u;
    const json& n = member(r[i], p, "name");
    if (!n.is_string() || n.get<std::string>().empty()) fail(path_member(p, "name"), "must be a non-empty string");
    u.name = n.get<std::string>();
    for (auto& other : s.road_users)
      if (other.name == u.name) fail(path_member(p, "name"), "\"" + u.name + "\" names another road user too");
    const json& k = member(r[i], p, "kind");
    auto kind = k.is_string() ? kind_of(k.get<std::string>()) : std::nullopt;
    if (!kind) fail(path_member(p, "kind"), "unknown class " + k.dump() + " (pedestrian, cyclist, car)");
    u.kind = *kind;
    const json& z = member(r[i], p, "size_m");
    const std::string pz = path_member(p, "size_m");
    if (!z.is_array() || z.size() != 3) fail(pz, "must be [length, width, height] in metres");
    u.length_m = number(z[0], path_element(pz, 0), 0, 30, true);
    u.width_m = number(z[1], path_element(pz, 1), 0, 5, true);
    u.height_m = number(z[2], path_element(pz, 2), 0, 5, true);
    if (r[i].contains("start_s")) u.start_s = number(r[i]["start_s"], path_member(p, "start_s"), 0, 86400);
    u.trajectory = trajectory(member(r[i], p, "trajectory"), path_member(p, "trajectory"));
    s.road_users.push_back(std::move(u));
  }
  return s;
}

}  // namespace

Parsed parse(std::string_view text) {
  Parsed out;
  json j;
  if (auto fault = json_fields::parse_document(text, j)) {
    out.error = Error{"", *fault};
    return out;
  }
  try {
    out.scenario = scenario(j);
  } catch (const Fault& f) {
    out.error = Error{f.path, f.message};
  }
  return out;
}

}  // namespace cpm::reference::scene
