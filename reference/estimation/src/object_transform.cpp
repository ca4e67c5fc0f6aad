#include "cpm/reference/object_transform.hpp"

#include <random>
#include <vector>

namespace cpm::reference {

Vec<3> object_in_receiver(const Vec<9>& s) {
  const double xr = s(0), yr = s(1), tr = s(2), xs = s(3), ys = s(4), ts = s(5), xo = s(6), yo = s(7), to = s(8);
  // sensing frame -> global
  const double gx = xs + std::cos(ts) * xo - std::sin(ts) * yo;
  const double gy = ys + std::sin(ts) * xo + std::cos(ts) * yo;
  // global -> receiver frame
  const double dx = gx - xr, dy = gy - yr;
  Vec<3> out;
  out << std::cos(tr) * dx + std::sin(tr) * dy, -std::sin(tr) * dx + std::cos(tr) * dy, wrap_angle(ts + to - tr);
  return out;
}

Eigen::Matrix<double, 3, 9> object_in_receiver_jacobian(const Vec<9>& s) {
  const double xr = s(0), yr = s(1), tr = s(2), xs = s(3), ys = s(4), ts = s(5), xo = s(6), yo = s(7);
  const double cs = std::cos(ts), ss = std::sin(ts), cr = std::cos(tr), sr = std::sin(tr);
  const double gx = xs + cs * xo - ss * yo, gy = ys + ss * xo + cs * yo;
  const double dx = gx - xr, dy = gy - yr;
  // d(gx, gy)/d(ts), d(gx, gy)/d(xo, yo)
  const double gx_ts = -ss * xo - cs * yo, gy_ts = cs * xo - ss * yo;
  Eigen::Matrix<double, 3, 9> j = Eigen::Matrix<double, 3, 9>::Zero();
  // rx = cr dx + sr dy ; ry = -sr dx + cr dy ; rth = ts + to - tr
  j(0, 0) = -cr, j(0, 1) = -sr, j(0, 2) = -sr * dx + cr * dy;
  j(1, 0) = sr, j(1, 1) = -cr, j(1, 2) = -cr * dx - sr * dy;
  j(0, 3) = cr, j(0, 4) = sr, j(0, 5) = cr * gx_ts + sr * gy_ts;
  j(1, 3) = -sr, j(1, 4) = cr, j(1, 5) = -sr * gx_ts + cr * gy_ts;
  j(0, 6) = cr * cs + sr * ss, j(0, 7) = -cr * ss + sr * cs;
  j(1, 6) = -sr * cs + cr * ss, j(1, 7) = sr * ss + cr * cs;
  j(2, 2) = -1, j(2, 5) = 1, j(2, 8) = 1;
  return j;
}

Gaussian<9> augment(const Pose& receiver, const Pose& sensing, const Pose& object) {
  Gaussian<9> g;
  g.mean << receiver.mean, sensing.mean, object.mean;
  g.cov.block<3, 3>(0, 0) = receiver.cov;
  g.cov.block<3, 3>(3, 3) = sensing.cov;
  g.cov.block<3, 3>(6, 6) = object.cov;
  return g;
}

Pose transform_unscented(const Pose& receiver, const Pose& sensing, const Pose& object, const UtParameters& p) {
  return unscented_transform<3, 9>(augment(receiver, sensing, object), object_in_receiver, kAugmentedAngles,
                                   kPoseAngles, p);
}

Pose transform_linearised(const Pose& receiver, const Pose& sensing, const Pose& object) {
  return linearised_transform<3, 9>(augment(receiver, sensing, object), object_in_receiver,
                                    object_in_receiver_jacobian);
}

std::vector<Vec<3>> monte_carlo_samples(const Pose& receiver, const Pose& sensing, const Pose& object,
                                        std::size_t samples, std::uint64_t seed) {
  const auto g = augment(receiver, sensing, object);
  const Mat<9> s = psd_sqrt<9>(g.cov);
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n01;
  std::vector<Vec<3>> y(samples);
  for (auto& v : y) {
    Vec<9> z;
    for (int i = 0; i < 9; ++i) z(i) = n01(rng);
    v = object_in_receiver(g.mean + s * z);
  }
  return y;
}

Pose sample_moments(const std::vector<Vec<3>>& y) {
  double sx = 0, sy = 0, ss = 0, sc = 0;
  for (const auto& v : y) sx += v(0), sy += v(1), ss += std::sin(v(2)), sc += std::cos(v(2));
  Pose out;
  const double n = static_cast<double>(y.size());
  out.mean << sx / n, sy / n, std::atan2(ss, sc);
  for (const auto& v : y) {
    Vec<3> d = v - out.mean;
    d(2) = wrap_angle(d(2));
    out.cov += d * d.transpose();
  }
  out.cov /= n - 1;
  return out;
}

Pose transform_monte_carlo(const Pose& receiver, const Pose& sensing, const Pose& object, std::size_t samples,
                           std::uint64_t seed) {
  return sample_moments(monte_carlo_samples(receiver, sensing, object, samples, seed));
}

}  // namespace cpm::reference
