#include "raycast.hpp"

#include <cmath>
#include <limits>
#include <numbers>

namespace cpm::reference::sensors::detail {

namespace {

constexpr double kEps = 1e-9;  // a hit this close to the origin is the surface the ray starts on

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// Cheap rejection before the exact test: can the ray, within `best` of travel, reach the
// vertical cylinder of the object's bounding circle?
bool may_reach(const Vec2& centre, double radius, const Vec3& o, const Vec3& d, double best) {
  const Vec2 w(centre.x() - o.x(), centre.y() - o.y());
  const Vec2 d2(d.x(), d.y());
  const double len2 = d2.squaredNorm();
  if (len2 < 1e-18) return w.squaredNorm() <= radius * radius;  // vertical ray
  const double along = w.dot(d2);
  const double perp2 = w.squaredNorm() - along * along / len2;
  if (perp2 > radius * radius) return false;
  const double len = std::sqrt(len2);
  const double along_m = along / len;  // horizontal distance to the centre's foot on the ray
  if (along_m < -radius) return false;
  return along_m - radius <= best * len;
}

bool inside(const std::vector<Vec2>& poly, const Vec2& p) {
  bool in = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Vec2& a = poly[i];
    const Vec2& b = poly[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) && p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x())
      in = !in;
  }
  return in;
}

// Slab test in the box frame: the entry distance, when the ray enters the box from outside.
std::optional<double> hit_cuboid(const Cuboid& c, const Vec3& origin, const Vec3& dir) {
  const Vec3 o = c.to_local(origin);
  const Vec3 d = c.rotate_to_local(dir);
  const Vec3 lo(-c.half_length, -c.half_width, 0), hi(c.half_length, c.half_width, c.height);
  double t_in = -std::numeric_limits<double>::infinity(), t_out = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k) {
    if (std::abs(d[k]) < 1e-15) {
      if (o[k] < lo[k] || o[k] > hi[k]) return std::nullopt;
      continue;
    }
    double t1 = (lo[k] - o[k]) / d[k], t2 = (hi[k] - o[k]) / d[k];
    if (t1 > t2) std::swap(t1, t2);
    t_in = std::max(t_in, t1);
    t_out = std::min(t_out, t2);
    if (t_in > t_out) return std::nullopt;
  }
  if (t_in <= kEps) return std::nullopt;  // behind, or starting inside
  return t_in;
}

std::optional<double> hit_prism(const Prism& p, const Vec3& o, const Vec3& d) {
  double best = std::numeric_limits<double>::infinity();
  const Vec2 o2(o.x(), o.y()), d2(d.x(), d.y());
  for (std::size_t i = 0; i < p.footprint.size(); ++i) {
    const Vec2& a = p.footprint[i];
    const Vec2 e = p.footprint[(i + 1) % p.footprint.size()] - a;
    const double denom = cross(d2, e);
    if (std::abs(denom) < 1e-15) continue;  // parallel to the wall
    const Vec2 w = a - o2;
    const double t = cross(w, e) / denom;
    const double s = cross(w, d2) / denom;
    if (t <= kEps || t >= best || s < 0 || s > 1) continue;
    const double z = o.z() + t * d.z();
    if (z >= 0 && z <= p.height) best = t;
  }
  if (std::abs(d.z()) > 1e-15) {
    const double t = (p.height - o.z()) / d.z();
    if (t > kEps && t < best && inside(p.footprint, o2 + t * d2)) best = t;
  }
  if (!std::isfinite(best)) return std::nullopt;
  return best;
}

}  // namespace

Vec3 Cuboid::rotate_to_local(const Vec3& d) const {
  return {cos_h * d.x() + sin_h * d.y(), -sin_h * d.x() + cos_h * d.y(), d.z()};
}
Vec3 Cuboid::rotate_to_world(const Vec3& d) const {
  return {cos_h * d.x() - sin_h * d.y(), sin_h * d.x() + cos_h * d.y(), d.z()};
}
Vec3 Cuboid::to_local(const Vec3& p) const { return rotate_to_local(p - Vec3(centre.x(), centre.y(), 0)); }
Vec3 Cuboid::to_world(const Vec3& local) const { return rotate_to_world(local) + Vec3(centre.x(), centre.y(), 0); }

std::array<Vec3, 8> Cuboid::corners() const {
  std::array<Vec3, 8> out;
  int n = 0;
  for (double x : {-half_length, half_length})
    for (double y : {-half_width, half_width})
      for (double z : {0.0, height}) out[n++] = to_world({x, y, z});
  return out;
}

World::World(const scene::Scenario& scenario, double t_s) {
  for (std::size_t i = 0; i < scenario.road_users.size(); ++i) {
    const auto& ru = scenario.road_users[i];
    const auto st = ru.at(t_s);
    if (!st.present) continue;
    Cuboid c;
    c.road_user = static_cast<int>(i);
    c.centre = {st.position_m.x, st.position_m.y};
    const double h = st.heading_deg * std::numbers::pi / 180;
    c.cos_h = std::cos(h);
    c.sin_h = std::sin(h);
    c.half_length = ru.length_m / 2;
    c.half_width = ru.width_m / 2;
    c.height = ru.height_m;
    c.radius = std::hypot(c.half_length, c.half_width);
    cuboids_.push_back(c);
  }
  for (const auto& b : scenario.buildings) {
    Prism p;
    p.height = b.height_m;
    for (const auto& v : b.footprint_m) p.footprint.emplace_back(v.x, v.y);
    if (p.footprint.size() < 3) continue;
    for (const auto& v : p.footprint) p.centre += v;
    p.centre /= static_cast<double>(p.footprint.size());
    for (const auto& v : p.footprint) p.radius = std::max(p.radius, (v - p.centre).norm());
    prisms_.push_back(std::move(p));
  }
}

const Cuboid* World::cuboid_of(int road_user) const {
  for (const auto& c : cuboids_)
    if (c.road_user == road_user) return &c;
  return nullptr;
}

std::optional<Hit> World::first_hit(const Vec3& o, const Vec3& d, double max_range_m) const {
  Hit hit;
  double best = max_range_m;
  bool found = false;
  if (d.z() < 0 && o.z() > 0) {
    const double t = -o.z() / d.z();
    if (t <= best) {
      best = t;
      found = true;
    }
  }
  for (const auto& c : cuboids_) {
    if (o.z() > c.height && d.z() >= 0) continue;  // above it and not descending
    if (!may_reach(c.centre, c.radius, o, d, best)) continue;
    if (auto t = hit_cuboid(c, o, d); t && *t <= best) {
      best = *t;
      found = true;
      hit.surface = Surface::road_user;
      hit.road_user = c.road_user;
    }
  }
  for (const auto& p : prisms_) {
    if (o.z() > p.height && d.z() >= 0) continue;
    if (!may_reach(p.centre, p.radius, o, d, best)) continue;
    if (auto t = hit_prism(p, o, d); t && *t <= best) {
      best = *t;
      found = true;
      hit.surface = Surface::building;
      hit.road_user = -1;
    }
  }
  if (!found) return std::nullopt;
  hit.distance_m = best;
  return hit;
}

}  // namespace cpm::reference::sensors::detail
