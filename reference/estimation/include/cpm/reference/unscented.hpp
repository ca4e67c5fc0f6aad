// The unscented transform (Julier & Uhlmann; the scaled form of Wan & van der
// Merwe), generic over the state and result sizes, for states with angle
// components (radians): sigma-point means of angles are circular means, and
// residuals are wrapped into (-pi, pi].
//
// Parameters (UtParameters): alpha spreads the sigma points (0 < alpha <= 1),
// beta weighs the central point in the covariance (2 is optimal for a
// Gaussian), kappa is the secondary scaling. lambda = alpha^2 (n + kappa) - n.
// The defaults (alpha 0.1, beta 2, kappa 0) were chosen by measurement:
// cpm-ut-parameters (reference/estimation/bench, docs/estimation.md) compares
// the object transformation of the paper's study against Monte Carlo, and
// small alpha fits it 50x better (Gaussian KL divergence) than alpha = 1; 0.1
// is as good as 1e-3 with central weights near -100 rather than -10^6. A
// negative central weight can leave the covariance sum indefinite, so the
// result is then projected onto the positive semi-definite matrices.
#pragma once
#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace cpm::reference {

template <int N>
using Vec = Eigen::Matrix<double, N, 1>;
template <int N>
using Mat = Eigen::Matrix<double, N, N>;

template <int N>
struct Gaussian {
  Vec<N> mean = Vec<N>::Zero();
  Mat<N> cov = Mat<N>::Zero();
};

/// true for the components that are angles (radians).
template <int N>
using AngleMask = std::array<bool, N>;

template <int N>
constexpr AngleMask<N> no_angles() {
  AngleMask<N> m{};
  m.fill(false);
  return m;
}

inline double wrap_angle(double a) {
  a = std::remainder(a, 2 * std::numbers::pi);  // [-pi, pi]
  return a <= -std::numbers::pi ? a + 2 * std::numbers::pi : a;
}

struct UtParameters {
  double alpha = 0.1;
  double beta = 2.0;
  double kappa = 0.0;
};

template <int N>
struct SigmaPoints {
  std::array<Vec<N>, 2 * N + 1> x;
  std::array<double, 2 * N + 1> wm, wc;  ///< mean and covariance weights
};

/// A symmetric square root S (S S^T = P) of a positive semi-definite matrix, by
/// eigendecomposition: unlike a Cholesky factor it exists for singular P (an
/// RSU heading known exactly), and tiny negative eigenvalues of rounding are clamped.
template <int N>
Mat<N> psd_sqrt(const Mat<N>& p) {
  Eigen::SelfAdjointEigenSolver<Mat<N>> es(0.5 * (p + p.transpose()));
  Vec<N> d = es.eigenvalues().cwiseMax(0.0).cwiseSqrt();
  return es.eigenvectors() * d.asDiagonal() * es.eigenvectors().transpose();
}

template <int N>
SigmaPoints<N> sigma_points(const Gaussian<N>& g, const AngleMask<N>& angles, const UtParameters& p = {}) {
  constexpr double n = N;
  const double lambda = p.alpha * p.alpha * (n + p.kappa) - n;
  const Mat<N> s = psd_sqrt<N>((n + lambda) * g.cov);
  SigmaPoints<N> sp;
  sp.x[0] = g.mean;
  for (int i = 0; i < N; ++i) {
    sp.x[1 + i] = g.mean + s.col(i);
    sp.x[1 + N + i] = g.mean - s.col(i);
  }
  for (auto& x : sp.x)
    for (int i = 0; i < N; ++i)
      if (angles[i]) x(i) = wrap_angle(x(i));
  sp.wm.fill(1.0 / (2 * (n + lambda)));
  sp.wc = sp.wm;
  sp.wm[0] = lambda / (n + lambda);
  sp.wc[0] = sp.wm[0] + (1 - p.alpha * p.alpha + p.beta);
  return sp;
}

/// Weighted mean (circular for angles) and covariance of points, residuals wrapped.
template <int M, std::size_t K>
Gaussian<M> weighted_gaussian(const std::array<Vec<M>, K>& y, const std::array<double, K>& wm,
                              const std::array<double, K>& wc, const AngleMask<M>& angles) {
  Gaussian<M> out;
  for (int i = 0; i < M; ++i) {
    if (angles[i]) {
      double s = 0, c = 0;
      for (std::size_t k = 0; k < K; ++k) s += wm[k] * std::sin(y[k](i)), c += wm[k] * std::cos(y[k](i));
      out.mean(i) = std::atan2(s, c);
    } else {
      double m = 0;
      for (std::size_t k = 0; k < K; ++k) m += wm[k] * y[k](i);
      out.mean(i) = m;
    }
  }
  for (std::size_t k = 0; k < K; ++k) {
    Vec<M> d = y[k] - out.mean;
    for (int i = 0; i < M; ++i)
      if (angles[i]) d(i) = wrap_angle(d(i));
    out.cov += wc[k] * d * d.transpose();
  }
  out.cov = (0.5 * (out.cov + out.cov.transpose())).eval();  // eval: no aliasing
  // A negative central weight (alpha < 1 with kappa = 0) can leave the sum indefinite: project
  // onto the nearest positive semi-definite matrix (negative eigenvalues to 0).
  if (*std::min_element(wc.begin(), wc.end()) < 0) {
    Eigen::SelfAdjointEigenSolver<Mat<M>> es(out.cov);
    if (es.eigenvalues().minCoeff() < 0) {
      out.cov = es.eigenvectors() * es.eigenvalues().cwiseMax(0.0).asDiagonal() * es.eigenvectors().transpose();
      out.cov = (0.5 * (out.cov + out.cov.transpose())).eval();
    }
  }
  return out;
}

/// y = f(x) for x ~ `in`: the Gaussian that the sigma points of `in`, pushed
/// through f, describe. `in_angles` / `out_angles` mark the angle components.
template <int M, int N, class F>
Gaussian<M> unscented_transform(const Gaussian<N>& in, F&& f, const AngleMask<N>& in_angles,
                                const AngleMask<M>& out_angles, const UtParameters& p = {}) {
  const auto sp = sigma_points<N>(in, in_angles, p);
  std::array<Vec<M>, 2 * N + 1> y;
  for (std::size_t k = 0; k < y.size(); ++k) y[k] = f(sp.x[k]);
  return weighted_gaussian<M>(y, sp.wm, sp.wc, out_angles);
}

/// First-order (Jacobian) propagation, for comparison: mean f(mu), covariance J P J^T.
template <int M, int N, class F, class J>
Gaussian<M> linearised_transform(const Gaussian<N>& in, F&& f, J&& jacobian) {
  Gaussian<M> out;
  out.mean = f(in.mean);
  const Eigen::Matrix<double, M, N> j = jacobian(in.mean);
  out.cov = j * in.cov * j.transpose();
  out.cov = (0.5 * (out.cov + out.cov.transpose())).eval();
  return out;
}

}  // namespace cpm::reference
