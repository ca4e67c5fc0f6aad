// The paper's transformation of a perceived object (x, y, theta) from the
// sensing station's frame into the receiving station's frame, over the
// augmented state [receiver pose, sensing pose, object] whose covariance is
// block-diagonal (the three estimates are independent). Poses are global
// (x, y in m, theta in rad from the x axis, counter-clockwise); the object is
// in the sensing station's frame.
#pragma once
#include <cstdint>
#include <vector>

#include "cpm/reference/unscented.hpp"

namespace cpm::reference {

using Pose = Gaussian<3>;  ///< (x, y, theta)

/// A pose with independent errors: sigma_pos on x and y, sigma_theta on theta (degrees in, radians stored).
inline Pose make_pose(double x, double y, double theta_deg, double sigma_pos, double sigma_theta_deg) {
  constexpr double deg = std::numbers::pi / 180;
  Pose p;
  p.mean << x, y, theta_deg * deg;
  p.cov.diagonal() << sigma_pos * sigma_pos, sigma_pos * sigma_pos, std::pow(sigma_theta_deg * deg, 2);
  return p;
}

/// [xr, yr, thr, xs, ys, ths, xo, yo, tho] -> the object in the receiver's frame.
Vec<3> object_in_receiver(const Vec<9>& s);
Eigen::Matrix<double, 3, 9> object_in_receiver_jacobian(const Vec<9>& s);

/// The augmented Gaussian: means stacked, covariances on the diagonal blocks.
Gaussian<9> augment(const Pose& receiver, const Pose& sensing, const Pose& object);

inline constexpr AngleMask<9> kAugmentedAngles{false, false, true, false, false, true, false, false, true};
inline constexpr AngleMask<3> kPoseAngles{false, false, true};

Pose transform_unscented(const Pose& receiver, const Pose& sensing, const Pose& object, const UtParameters& p = {});
Pose transform_linearised(const Pose& receiver, const Pose& sensing, const Pose& object);
/// `samples` draws of the augmented Gaussian pushed through the transformation (the true distribution,
/// sampled).
std::vector<Vec<3>> monte_carlo_samples(const Pose& receiver, const Pose& sensing, const Pose& object,
                                        std::size_t samples, std::uint64_t seed);
/// Sample mean and covariance of transformed samples (circular mean of theta).
Pose sample_moments(const std::vector<Vec<3>>& samples);
/// Sample mean and covariance (circular mean of theta) of `samples` draws pushed through the
/// transformation: the reference the other two are measured against.
Pose transform_monte_carlo(const Pose& receiver, const Pose& sensing, const Pose& object, std::size_t samples,
                           std::uint64_t seed);

}  // namespace cpm::reference
