#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "raycast.hpp"

namespace cpm::reference::sensors {

namespace {

constexpr double kDeg = std::numbers::pi / 180;
constexpr int kGrid = 4;                // samples per face: kGrid x kGrid cell centres
constexpr double kHitTolerance = 1e-6;  // m: the ray reaches the sample, not something before it

double logistic(double x) { return 1 / (1 + std::exp(-x)); }

// Optical-frame coordinates of an IRSU point: z forward, x right, y down.
Vec3 optical(const CameraConfig& camera, const Vec3& irsu) {
  const Vec3 b = camera.mount.to_body(irsu);
  return {-b.y(), -b.z(), b.x()};
}

// The pixel of a point in front of the camera, wherever it falls (not clipped to the image).
std::optional<Pixel> pixel_of(const CameraConfig& camera, const Intrinsics& k, const Vec3& irsu) {
  const Vec3 c = optical(camera, irsu);
  if (c.z() <= 1e-9) return std::nullopt;
  return Pixel(k.fx * c.x() / c.z() + k.cx, k.fy * c.y() / c.z() + k.cy);
}

// The edges belong to the image: a point on the field of view's edge is in it, despite rounding.
bool in_image(const CameraConfig& camera, const Pixel& p) {
  constexpr double e = 1e-6;
  return p.x() >= -e && p.x() <= camera.width_px + e && p.y() >= -e && p.y() <= camera.height_px + e;
}

struct Cell {
  std::array<Vec3, 4> corners;
  double weight = 0;  // solid angle the cell subtends: area * cos / d^2
  bool visible = false;
};

// The cells of the box's faces that face the camera (the bottom never does: it is on the ground),
// each marked visible when its centre is in the image and the ray to it hits nothing first.
std::vector<Cell> sample_faces(const detail::World& world, const detail::Cuboid& c, const CameraConfig& camera,
                               const Intrinsics& k) {
  const Vec3 eye = camera.mount.position_m;
  const double l = c.half_length, w = c.half_width, h = c.height;
  struct Face {
    Vec3 origin, u, v, normal;  // box frame
  };
  const Face faces[] = {
      {{l, -w, 0}, {0, 2 * w, 0}, {0, 0, h}, {1, 0, 0}},      {{-l, -w, 0}, {0, 2 * w, 0}, {0, 0, h}, {-1, 0, 0}},
      {{-l, w, 0}, {2 * l, 0, 0}, {0, 0, h}, {0, 1, 0}},      {{-l, -w, 0}, {2 * l, 0, 0}, {0, 0, h}, {0, -1, 0}},
      {{-l, -w, h}, {2 * l, 0, 0}, {0, 2 * w, 0}, {0, 0, 1}},
  };
  std::vector<Cell> cells;
  for (const Face& f : faces) {
    const Vec3 n = c.rotate_to_world(f.normal);
    const Vec3 centre = c.to_world(f.origin + f.u / 2 + f.v / 2);
    if ((eye - centre).dot(n) <= 0) continue;
    const double cell_area = f.u.norm() * f.v.norm() / (kGrid * kGrid);
    for (int i = 0; i < kGrid; ++i)
      for (int j = 0; j < kGrid; ++j) {
        Cell cell;
        const auto at = [&](double a, double b) { return c.to_world(f.origin + a / kGrid * f.u + b / kGrid * f.v); };
        cell.corners = {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)};
        const Vec3 p = at(i + 0.5, j + 0.5);
        const Vec3 to = p - eye;
        const double d = to.norm();
        if (d < 1e-9) continue;
        const Vec3 dir = to / d;
        cell.weight = cell_area * std::max(0.0, -dir.dot(n)) / (d * d);
        if (cell.weight <= 0) continue;
        const auto px = pixel_of(camera, k, p);
        if (px && in_image(camera, *px)) {
          const auto hit = world.first_hit(eye, dir, d + 1e-3);
          cell.visible = hit && hit->surface == Surface::road_user && hit->road_user == c.road_user &&
                         hit->distance_m >= d - kHitTolerance - 1e-6 * d;
        }
        cells.push_back(cell);
      }
  }
  return cells;
}

double fraction(const std::vector<Cell>& cells) {
  double all = 0, seen = 0;
  for (const auto& c : cells) {
    all += c.weight;
    if (c.visible) seen += c.weight;
  }
  return all > 0 ? seen / all : 0;
}

double visible_fraction(const detail::World& world, const CameraConfig& camera, int road_user) {
  const auto* c = world.cuboid_of(road_user);
  if (!c) return 0;
  return fraction(sample_faces(world, *c, camera, camera.intrinsics()));
}

scene::Kind other_kind(scene::Kind k, Rng& rng) {
  const int shift = std::uniform_int_distribution<int>(1, 2)(rng);
  return static_cast<scene::Kind>((static_cast<int>(k) + shift) % 3);
}

// Clip to the image and keep the box at least a pixel wide and high.
void clip(Box& b, const CameraConfig& camera) {
  const double w = camera.width_px, h = camera.height_px;
  if (b.u_min > b.u_max) std::swap(b.u_min, b.u_max);
  if (b.v_min > b.v_max) std::swap(b.v_min, b.v_max);
  b.u_min = std::clamp(b.u_min, 0.0, w - 1);
  b.u_max = std::clamp(b.u_max, b.u_min + 1, w);
  b.v_min = std::clamp(b.v_min, 0.0, h - 1);
  b.v_max = std::clamp(b.v_max, b.v_min + 1, h);
}

}  // namespace

Intrinsics CameraConfig::intrinsics() const {
  Intrinsics k;
  k.fx = (width_px / 2.0) / std::tan(hfov_deg / 2 * kDeg);
  k.fy = (height_px / 2.0) / std::tan(vfov_deg / 2 * kDeg);
  k.cx = width_px / 2.0;
  k.cy = height_px / 2.0;
  return k;
}

std::optional<Pixel> CameraConfig::project(const Vec3& irsu) const {
  auto p = pixel_of(*this, intrinsics(), irsu);
  if (!p || !in_image(*this, *p)) return std::nullopt;
  return p;
}

const ClassModel& ClassifierModel::of(scene::Kind k) const {
  switch (k) {
    case scene::Kind::pedestrian: return pedestrian;
    case scene::Kind::cyclist: return cyclist;
    case scene::Kind::car: return car;
  }
  return pedestrian;
}

double visible_fraction(const scene::Scenario& scenario, double t_s, const CameraConfig& camera, int road_user) {
  return visible_fraction(detail::World(scenario, t_s), camera, road_user);
}

std::vector<Box> detect(const scene::Scenario& scenario, double t_s, const CameraConfig& camera,
                        const ClassifierModel& model, Rng& rng) {
  const detail::World world(scenario, t_s);
  const Intrinsics k = camera.intrinsics();
  const Vec3 eye = camera.mount.position_m;
  std::uniform_real_distribution<double> uniform(0, 1);
  std::normal_distribution<double> pixel_noise(0, model.pixel_sigma);
  std::normal_distribution<double> score_noise(0, 0.05);
  std::vector<Box> boxes;

  for (const auto& c : world.cuboids()) {
    const ClassModel& m = model.of(scenario.road_users[static_cast<std::size_t>(c.road_user)].kind);
    const double d = std::hypot(c.centre.x() - eye.x(), c.centre.y() - eye.y());
    const double p_range = m.p_max * logistic((m.range50_m - d) / m.range_scale_m);
    const double draw = uniform(rng);  // one per present road user, seen or not: stable streams
    if (draw >= p_range) continue;     // cheaper than the rays, and p only falls with them
    const auto cells = sample_faces(world, c, camera, k);
    const double visible = fraction(cells);
    if (visible < m.min_visible || draw >= p_range * visible) continue;

    // The box around what the camera sees of the road user: the visible cells' corners.
    Box b;
    b.u_min = b.v_min = std::numeric_limits<double>::infinity();
    b.u_max = b.v_max = -std::numeric_limits<double>::infinity();
    for (const auto& cell : cells) {
      if (!cell.visible) continue;
      for (const auto& corner : cell.corners)
        if (auto px = pixel_of(camera, k, corner)) {
          b.u_min = std::min(b.u_min, px->x());
          b.u_max = std::max(b.u_max, px->x());
          b.v_min = std::min(b.v_min, px->y());
          b.v_max = std::max(b.v_max, px->y());
        }
    }
    b.u_min += pixel_noise(rng);
    b.v_min += pixel_noise(rng);
    b.u_max += pixel_noise(rng);
    b.v_max += pixel_noise(rng);
    clip(b, camera);
    b.road_user = c.road_user;
    b.kind = scenario.road_users[static_cast<std::size_t>(c.road_user)].kind;
    if (uniform(rng) < model.p_misclassified) b.kind = other_kind(b.kind, rng);
    // Close by the score is near score_mean; at range50 it has fallen by 15 %, far away by 30 %.
    const double mean = m.score_mean * (0.7 + 0.3 * logistic((m.range50_m - d) / m.range_scale_m));
    b.score = std::clamp(mean + score_noise(rng), 0.05, 1.0);
    boxes.push_back(b);
  }

  // False positives: boxes of a plausible shape for their class anywhere in the image.
  const int n_false =
      model.false_positives_per_frame > 0 ? std::poisson_distribution<int>(model.false_positives_per_frame)(rng) : 0;
  for (int i = 0; i < n_false; ++i) {
    Box b;
    b.kind = static_cast<scene::Kind>(std::uniform_int_distribution<int>(0, 2)(rng));
    const double aspect = b.kind == scene::Kind::pedestrian ? 0.4 : b.kind == scene::Kind::cyclist ? 0.7 : 1.8;
    const double height = std::uniform_real_distribution<double>(20, 200)(rng);
    const double width = height * aspect;
    const double u = uniform(rng) * camera.width_px, v = uniform(rng) * camera.height_px;
    b.u_min = u - width / 2;
    b.u_max = u + width / 2;
    b.v_min = v - height / 2;
    b.v_max = v + height / 2;
    clip(b, camera);
    b.score = std::uniform_real_distribution<double>(0.25, 0.55)(rng);
    b.road_user = -1;
    boxes.push_back(b);
  }
  return boxes;
}

}  // namespace cpm::reference::sensors
