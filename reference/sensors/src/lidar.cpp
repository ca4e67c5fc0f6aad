#include <cmath>
#include <cstdint>
#include <numbers>

#include "raycast.hpp"

namespace cpm::reference::sensors {

namespace {

// Standard normal draws, two per accepted pair (Marsaglia's polar method), each pair's uniforms
// from one 64-bit draw: std::normal_distribution costs as much as the ray casting of a scan.
class Gaussian {
 public:
  explicit Gaussian(Rng& rng) : rng_(rng) {}
  double operator()() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    constexpr double to_unit = 2.0 / 4294967296.0;  // 32 bits to [0, 2)
    double x, y, s;
    do {
      const std::uint64_t bits = rng_();
      x = static_cast<double>(bits >> 32) * to_unit - 1;
      y = static_cast<double>(bits & 0xffffffffu) * to_unit - 1;
      s = x * x + y * y;
    } while (s >= 1 || s == 0);
    const double f = std::sqrt(-2 * std::log(s) / s);
    spare_ = y * f;
    has_spare_ = true;
    return x * f;
  }

 private:
  Rng& rng_;
  double spare_ = 0;
  bool has_spare_ = false;
};

}  // namespace

std::vector<LidarPoint> scan(const scene::Scenario& scenario, double t_s, const LidarConfig& config, Rng& rng) {
  constexpr double deg = std::numbers::pi / 180;
  const detail::World world(scenario, t_s);
  const Eigen::Matrix3d r = config.mount.rotation();
  const Vec3& origin = config.mount.position_m;
  const int columns = std::max(1, static_cast<int>(std::lround(360.0 / config.azimuth_step_deg)));
  const int beams = std::max(1, config.beams);
  const double elevation_step = beams > 1 ? (config.elevation_max_deg - config.elevation_min_deg) / (beams - 1) : 0;

  // Per beam its elevation's sine and cosine; per column its azimuth's: the directions are their
  // products, so the trigonometry is done once per scan, not once per ray.
  std::vector<double> ce(beams), se(beams);
  for (int b = 0; b < beams; ++b) {
    const double e = (config.elevation_min_deg + b * elevation_step) * deg;
    ce[b] = std::cos(e);
    se[b] = std::sin(e);
  }
  Gaussian noise(rng);
  std::vector<LidarPoint> points;
  points.reserve(static_cast<std::size_t>(columns) * beams / 2);
  // Column by column, as a spinning lidar reports them.
  for (int k = 0; k < columns; ++k) {
    const double azimuth = k * config.azimuth_step_deg;
    const double ca = std::cos(azimuth * deg), sa = std::sin(azimuth * deg);
    for (int b = 0; b < beams; ++b) {
      const Vec3 dir = r * Vec3(ce[b] * ca, ce[b] * sa, se[b]);
      const auto hit = world.first_hit(origin, dir, config.max_range_m);
      if (!hit) continue;
      const double range = hit->distance_m + (config.range_sigma_m > 0 ? config.range_sigma_m * noise() : 0.0);
      if (range < config.min_range_m || range > config.max_range_m) continue;
      LidarPoint p;
      p.position_m = origin + range * dir;
      p.range_m = range;
      p.beam = b;
      p.azimuth_deg = azimuth;
      p.surface = hit->surface;
      p.road_user = hit->road_user;
      points.push_back(p);
    }
  }
  return points;
}

}  // namespace cpm::reference::sensors
