// The CAV's own pose estimate, as a documented error model rather than a localisation stack:
// estimate = truth + e, per component (x, y, heading) independently, with
//   e = b + w,
//   b  a first-order Gauss-Markov process, stationary sigma `sigma_corrected`, correlation time
//      `correlation_time_s` (the corrected fix's slowly varying error: multipath, map offsets);
//   w  a random walk started at 0 at each correction, Var w = rate^2 (t - t_correction)
//      (dead reckoning between fixes).
// So Var e = sigma_corrected^2 + rate^2 (t - t_correction): the sigma grows from
// sigma_corrected between corrections and drops back at each one. The estimate claims exactly
// this covariance (diagonal), so it is consistent: NEES over (x, y, heading) averages 3.
// Scene time 0 counts as a correction.
#pragma once
#include <Eigen/Dense>
#include <cstdint>
#include <random>
#include <vector>

#include "cpm/reference/object_transform.hpp"

namespace cpm::reference::cav {

struct LocalisationOptions {
  double sigma_corrected_m = 0.10;                  ///< per axis, just after a correction
  double position_random_walk_m_per_sqrt_s = 0.10;  ///< 10 s without a fix: 0.33 m
  double sigma_corrected_heading_deg = 0.5;
  double heading_random_walk_deg_per_sqrt_s = 0.3;  ///< 10 s without a fix: 1.04 deg
  double correlation_time_s = 2.0;                  ///< of b
  /// Corrections at these scene times (any order) and, when > 0, every `correction_period_s`.
  std::vector<double> correction_times_s = {};
  double correction_period_s = 10.0;
  std::uint64_t seed = 1;
};

class Localisation {
 public:
  /// Throws std::invalid_argument for a negative sigma or rate, a correlation time <= 0, or a
  /// negative period.
  explicit Localisation(LocalisationOptions options = {});
  /// The estimate at `t_s` of the true pose (x, y m, theta rad): mean truth + e, covariance the
  /// model's. Times must not decrease (throws std::invalid_argument); the first call may be at
  /// any t >= 0.
  Pose estimate(double t_s, const Eigen::Vector3d& truth);
  /// The claimed standard deviations at `t_s` (after the last estimate's correction history).
  double sigma_position_m(double t_s) const;
  double sigma_heading_rad(double t_s) const;
  /// The last correction at or before `t_s` (0 if none).
  double last_correction_s(double t_s) const;
  const LocalisationOptions& options() const { return options_; }

 private:
  LocalisationOptions options_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_;
  double t_ = -1;  ///< of the last estimate; < 0 before the first
  Eigen::Vector3d b_ = Eigen::Vector3d::Zero(), w_ = Eigen::Vector3d::Zero();
  double sigma_c(int i) const;
  double rate(int i) const;
};

}  // namespace cpm::reference::cav
