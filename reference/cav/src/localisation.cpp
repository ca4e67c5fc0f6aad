#include "cpm/reference/cav/localisation.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace cpm::reference::cav {

namespace {
constexpr double kDeg = std::numbers::pi / 180;
}

Localisation::Localisation(LocalisationOptions options) : options_(std::move(options)), rng_(options_.seed) {
  const auto& o = options_;
  if (!(o.sigma_corrected_m >= 0 && o.position_random_walk_m_per_sqrt_s >= 0 && o.sigma_corrected_heading_deg >= 0 &&
        o.heading_random_walk_deg_per_sqrt_s >= 0))
    throw std::invalid_argument("Localisation: sigmas and random-walk rates must be >= 0");
  if (!(o.correlation_time_s > 0)) throw std::invalid_argument("Localisation: correlation time must be > 0 s");
  if (!(o.correction_period_s >= 0)) throw std::invalid_argument("Localisation: correction period must be >= 0 s");
}

double Localisation::sigma_c(int i) const {
  return i < 2 ? options_.sigma_corrected_m : options_.sigma_corrected_heading_deg * kDeg;
}
double Localisation::rate(int i) const {
  return i < 2 ? options_.position_random_walk_m_per_sqrt_s : options_.heading_random_walk_deg_per_sqrt_s * kDeg;
}

double Localisation::last_correction_s(double t_s) const {
  double last = 0;
  if (options_.correction_period_s > 0)
    last = std::floor(t_s / options_.correction_period_s + 1e-9) *
           options_.correction_period_s;  // 100 x 0.1 s is a correction at 10 s
  for (double c : options_.correction_times_s)
    if (c <= t_s && c > last) last = c;
  return std::max(0.0, last);
}

double Localisation::sigma_position_m(double t_s) const {
  const double r = rate(0);
  return std::sqrt(sigma_c(0) * sigma_c(0) + r * r * (t_s - last_correction_s(t_s)));
}
double Localisation::sigma_heading_rad(double t_s) const {
  const double r = rate(2);
  return std::sqrt(sigma_c(2) * sigma_c(2) + r * r * (t_s - last_correction_s(t_s)));
}

Pose Localisation::estimate(double t_s, const Eigen::Vector3d& truth) {
  if (!(t_s >= 0) || (t_ >= 0 && t_s < t_))
    throw std::invalid_argument("Localisation: times must be >= 0 and must not decrease");
  const double tc = last_correction_s(t_s);
  if (t_ < 0) {
    // The first estimate: b from its stationary distribution, w as if walking since the last fix.
    for (int i = 0; i < 3; ++i) {
      b_(i) = sigma_c(i) * normal_(rng_);
      w_(i) = rate(i) * std::sqrt(t_s - tc) * normal_(rng_);
    }
  } else {
    // Exact discretisation of the Gauss-Markov process over any interval.
    const double phi = std::exp(-(t_s - t_) / options_.correlation_time_s);
    // A correction in (t_, t_s] restarts the walk at tc; else it continues from t_.
    const bool corrected = tc > t_;
    const double walked = corrected ? t_s - tc : t_s - t_;
    for (int i = 0; i < 3; ++i) {
      b_(i) = phi * b_(i) + std::sqrt(1 - phi * phi) * sigma_c(i) * normal_(rng_);
      w_(i) = (corrected ? 0.0 : w_(i)) + rate(i) * std::sqrt(walked) * normal_(rng_);
    }
  }
  t_ = t_s;
  Pose p;
  const Eigen::Vector3d e = b_ + w_;
  p.mean << truth(0) + e(0), truth(1) + e(1), wrap_angle(truth(2) + e(2));
  const double sp = sigma_position_m(t_s), sh = sigma_heading_rad(t_s);
  p.cov.setZero();
  p.cov.diagonal() << sp * sp, sp * sp, sh * sh;
  return p;
}

}  // namespace cpm::reference::cav
