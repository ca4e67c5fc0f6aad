// Confidence discretisation (see cpm/confidence.hpp for the conventions and
// the DE table with its sources).
#include "cpm/confidence.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace cpm::confidence {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kDegToRad = std::numbers::pi / 180.0;

bool is_binned(const Scale& s) { return s.bins != nullptr; }

/// Bound of a regular code (no range check).
double bound(const Scale& s, int code) {
  if (is_binned(s)) return s.bins[code - s.min_code];
  return static_cast<double>(code) * s.unit;  // the same product view.cpp uses
}

/// Smallest regular code with bound >= hw, for hw >= 0 (may be +inf);
/// outOfRange above the largest bound.
int code_for(const Scale& s, double hw) {
  if (hw > bound(s, s.max_code)) return s.out_of_range;
  if (is_binned(s)) {
    int c = s.min_code;
    while (bound(s, c) < hw) ++c;
    return c;
  }
  // hw <= max_code * unit, so the quotient is small and finite.
  double q = std::ceil(hw / s.unit);
  int c = std::clamp(static_cast<int>(q), s.min_code, s.max_code);
  // The quotient can be one off in floating point; settle on the exact
  // "smallest code whose bound() is >= hw".
  while (c > s.min_code && bound(s, c - 1) >= hw) --c;
  while (c < s.max_code && bound(s, c) < hw) ++c;
  return c;
}

bool regular(const Scale& s, int code) { return code >= s.min_code && code <= s.max_code; }

}  // namespace

std::span<const Scale* const> all_scales() {
  static constexpr const Scale* kAll[] = {
      &v1::kDistanceConfidence,     &v1::kSpeedConfidence,
      &v1::kHeadingConfidence,      &v1::kAngleConfidence,
      &v1::kAccelerationConfidence, &v1::kObjectDimensionConfidence,
      &v1::kSemiAxisLength,         &v1::kAltitudeConfidence,
      &v1::kYawRateConfidence,      &v1::kLongitudinalLanePositionConfidence,
      &v2::kCoordinateConfidence,   &v2::kSpeedConfidence,
      &v2::kAngleConfidence,        &v2::kWgs84AngleConfidence,
      &v2::kAccelerationConfidence, &v2::kObjectDimensionConfidence,
      &v2::kSemiAxisLength,         &v2::kAltitudeConfidence,
      &v2::kAngularSpeedConfidence, &v2::kLongitudinalLanePositionConfidence,
  };
  return kAll;
}

double half_width(const Scale& s, int code) { return regular(s, code) ? bound(s, code) : kNaN; }

int to_code_half_width(const Scale& s, double half_width95) {
  if (!(half_width95 >= 0) || std::isinf(half_width95)) return s.unavailable;  // NaN, negative, inf
  return code_for(s, half_width95);
}

int to_code(const Scale& s, double sigma) {
  if (!(sigma >= 0) || std::isinf(sigma)) return s.unavailable;
  // k1 * sigma may overflow to +inf for a finite sigma: that is out of range.
  return code_for(s, k1_95 * sigma);
}

const char* to_string(Kind k) {
  switch (k) {
    case Kind::value: return "value";
    case Kind::out_of_range: return "outOfRange";
    case Kind::unavailable: return "unavailable";
    case Kind::invalid: return "invalid";
  }
  return "invalid";
}

bool is_defined_code(const Scale& s, int code) {
  return regular(s, code) || code == s.out_of_range || code == s.unavailable;
}

Bound from_code(const Scale& s, int code) {
  Bound b;
  b.half_width95 = kInf;
  b.sigma_upper = kInf;
  b.half_width95_above = 0;
  if (regular(s, code)) {
    b.kind = Kind::value;
    b.half_width95 = bound(s, code);
    b.half_width95_above = code > s.min_code ? bound(s, code - 1) : 0.0;
    double sigma = b.half_width95 / k1_95;
    // Idempotence: k1 * sigma_upper must not exceed the bound in floating point.
    // The largest double with k1 * sigma <= the bound: every sigma that
    // to_code maps to `code` is <= sigma_upper.
    while (k1_95 * sigma > b.half_width95) sigma = std::nextafter(sigma, 0.0);
    while (k1_95 * std::nextafter(sigma, kInf) <= b.half_width95) sigma = std::nextafter(sigma, kInf);
    b.sigma_upper = sigma;
  } else if (code == s.out_of_range) {
    b.kind = Kind::out_of_range;
    b.half_width95_above = bound(s, s.max_code);
  } else if (code == s.unavailable) {
    b.kind = Kind::unavailable;
  } else {
    b.kind = Kind::invalid;
  }
  return b;
}

// ------------------------------------------------------------------ 2-D --

bool is_covariance(std::span<const double> m, std::size_t n) {
  if (n == 0 || m.size() != n * n) return false;
  double scale = 0;
  for (double x : m) {
    if (!std::isfinite(x)) return false;
    scale = std::max(scale, std::abs(x));
  }
  if (scale == 0) return true;
  Eigen::MatrixXd a(n, n);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) a(i, j) = m[i * n + j] / scale;
  for (std::size_t i = 0; i < n; ++i) {
    if (a(i, i) < 0) return false;
    for (std::size_t j = 0; j < i; ++j)
      if (std::abs(a(i, j) - a(j, i)) > 1e-12) return false;
  }
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(a, Eigen::EigenvaluesOnly);
  if (es.info() != Eigen::Success) return false;
  double lo = es.eigenvalues().minCoeff(), hi = es.eigenvalues().maxCoeff();
  return lo >= -1e-9 * std::max(hi, 0.0);
}

namespace {

/// The 0.1 deg orientation code, in [0, 1800), of an undirected axis at
/// `deg` from North clockwise.
int orientation_code(double deg) {
  double d = std::fmod(deg, 180.0);
  if (d < 0) d += 180.0;
  long q = std::lround(d * 10.0);
  return static_cast<int>(q % 1800);
}

/// Variances (p', r') along the axes u, w of an ellipse at a given
/// orientation that dominate the 2x2 matrix [[p, c], [c, r]] (expressed in
/// those axes): diag(p + |c| t, r + |c| / t) - [[p, c], [c, r]] is PSD with
/// determinant 0 for every t > 0. Chooses t minimising the larger of the two
/// standard-deviation excesses over sqrt(l1), sqrt(l2) (the true semi-axes),
/// and never worse than t = 1.
std::pair<double, double> dominating_axes(double p, double r, double c, double l1, double l2) {
  p = std::max(p, 0.0);
  r = std::max(r, 0.0);
  double ac = std::abs(c);
  if (ac == 0) return {p, r};
  double s1 = std::sqrt(l1), s2 = std::sqrt(l2);
  auto excess = [&](double t) {
    double ea = std::sqrt(p + ac * t) - s1;
    double eb = std::sqrt(r + ac / t) - s2;
    return std::pair{ea, eb};
  };
  // ea increases and eb decreases with t: bisect on ln t for ea == eb.
  double lo = -600, hi = 600;
  for (int i = 0; i < 200; ++i) {
    double mid = 0.5 * (lo + hi);
    auto [ea, eb] = excess(std::exp(mid));
    if (ea < eb)
      lo = mid;
    else
      hi = mid;
  }
  double t = std::exp(hi);
  auto [ea, eb] = excess(t);
  auto [ea1, eb1] = excess(1.0);
  if (std::max(ea1, eb1) < std::max(ea, eb)) t = 1.0;
  return {p + ac * t, r + ac / t};
}

}  // namespace

EllipseCodes to_ellipse(const Scale& sa, const CovarianceEN& cov) {
  const EllipseCodes unavailable{sa.unavailable, sa.unavailable, 3601};
  if (!std::isfinite(cov.ee) || !std::isfinite(cov.en) || !std::isfinite(cov.nn)) return unavailable;
  double scale = std::max({std::abs(cov.ee), std::abs(cov.en), std::abs(cov.nn)});
  if (scale == 0) return {code_for(sa, 0.0), code_for(sa, 0.0), 0};
  // Work on cov / scale (entries in [-1, 1]) so that huge and tiny inputs
  // neither overflow nor underflow.
  Eigen::Matrix2d a;
  a << cov.ee / scale, cov.en / scale, cov.en / scale, cov.nn / scale;
  if (a(0, 0) < 0 || a(1, 1) < 0) return unavailable;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(a);
  if (es.info() != Eigen::Success) return unavailable;
  double l1 = es.eigenvalues()(1), l2 = es.eigenvalues()(0);  // ascending
  if (!(l1 >= 0) || l2 < -1e-9 * l1) return unavailable;
  l2 = std::max(l2, 0.0);
  Eigen::Vector2d v = es.eigenvectors().col(1);  // (east, north) of the major axis

  int q = 0;
  if (l1 - l2 > 1e-12 * l1) q = orientation_code(std::atan2(v(0), v(1)) / kDegToRad);
  double th = q * 0.1 * kDegToRad;
  Eigen::Vector2d u(std::sin(th), std::cos(th));   // major axis (east, north)
  Eigen::Vector2d w(std::cos(th), -std::sin(th));  // minor axis
  double p = u.dot(a * u), r = w.dot(a * w), c = u.dot(a * w);
  // Floating-point noise of the products above is ~1e-16 of the largest entry
  // (1 here), absolute: in the short axis of a long thin ellipse it is large
  // relative to that axis, and the minimax of dominating_axes would move it
  // onto the long axis. An off-diagonal below kNoise is taken as 0 and
  // variances within kNoise above a bound as that bound, so that
  // codes -> from_ellipse -> to_ellipse gives the same codes; containment
  // then holds up to 2 kNoise x the largest entry (a few 1e-11 m of a semi-axis).
  constexpr double kNoise = 1e-13;
  if (std::abs(c) <= kNoise) c = 0;
  auto [pp, rr] = dominating_axes(p, r, c, l1, l2);
  pp = std::max(0.0, pp - kNoise);
  rr = std::max(0.0, rr - kNoise);
  double root = std::sqrt(scale);
  double major = k2_95 * std::sqrt(pp) * root, minor = k2_95 * std::sqrt(rr) * root;
  EllipseCodes out{code_for(sa, major), code_for(sa, minor), q};
  // Rounding noise of a near circle: never send minor > major (grow the major).
  if (out.semi_minor != sa.out_of_range && out.semi_major != sa.out_of_range && out.semi_minor > out.semi_major)
    out.semi_major = out.semi_minor;
  if (out.semi_minor == sa.out_of_range) out.semi_major = sa.out_of_range;
  return out;
}

EllipseCodes to_ellipse_axes(const Scale& sa, double semi_major95_m, double semi_minor95_m, double orientation_deg) {
  if (!std::isfinite(semi_major95_m) || !std::isfinite(semi_minor95_m) || semi_major95_m < 0 || semi_minor95_m < 0)
    return {sa.unavailable, sa.unavailable, 3601};
  double a = std::max(semi_major95_m, semi_minor95_m), b = std::min(semi_major95_m, semi_minor95_m);
  if (!std::isfinite(orientation_deg)) {
    // Orientation unknown: the circle of the larger axis bounds every orientation.
    orientation_deg = 0;
    b = a;
  }
  if (semi_minor95_m > semi_major95_m) orientation_deg += 90;  // the given "major" is the shorter one
  if (a > 1e150) {
    // Far beyond any SemiAxisLength (and its square would overflow).
    return {sa.out_of_range, b > 1e150 ? sa.out_of_range : code_for(sa, b), orientation_code(orientation_deg)};
  }
  double th = orientation_deg * kDegToRad;
  double sn = std::sin(th), cs = std::cos(th);
  double va = (a / k2_95) * (a / k2_95), vb = (b / k2_95) * (b / k2_95);
  return to_ellipse(sa, {va * sn * sn + vb * cs * cs, (va - vb) * sn * cs, va * cs * cs + vb * sn * sn});
}

EllipseBound from_ellipse(const Scale& sa, const EllipseCodes& codes) {
  EllipseBound out;
  Bound major = from_code(sa, codes.semi_major);
  out.kind = major.kind;
  if (major.kind != Kind::value) {
    out.semi_major_m = out.semi_minor_m = kInf;
    out.covariance_upper = {kInf, 0, kInf};
    return out;
  }
  double a = major.half_width95;
  Bound minor = from_code(sa, codes.semi_minor);
  double b = (minor.kind == Kind::value && minor.half_width95 <= a) ? minor.half_width95 : a;
  if (codes.orientation >= 0 && codes.orientation < 3600) {
    out.orientation_deg = std::fmod(codes.orientation * 0.1, 180.0);
  } else {
    b = a;  // orientation unknown: the circle
  }
  out.semi_major_m = a;
  out.semi_minor_m = b;
  double va = (a / k2_95) * (a / k2_95), vb = (b / k2_95) * (b / k2_95);
  if (!out.orientation_deg) {
    out.covariance_upper = {va, 0, va};
    return out;
  }
  // The same angle as to_ellipse used (code x 0.1 deg).
  double th = codes.orientation * 0.1 * kDegToRad;
  double sn = std::sin(th), cs = std::cos(th);
  // major axis u = (sin, cos), minor w = (cos, -sin) in (east, north)
  out.covariance_upper = {va * sn * sn + vb * cs * cs, (va - vb) * sn * cs, va * cs * cs + vb * sn * sn};
  return out;
}

// ---------------------------------------------------------- correlation --

int correlation_code(double rho) {
  if (std::isnan(rho) || std::abs(rho) > 1 + 1e-9) return kCorrelationUnavailable;
  rho = std::clamp(rho, -1.0, 1.0);
  return static_cast<int>(std::lround(rho * 100.0));
}

double correlation_value(int code) {
  if (code < -100 || code > 100) return kNaN;
  return code / 100.0;
}

namespace {

bool decoded_psd(const std::vector<std::vector<int>>& cols, std::size_t n) {
  Eigen::MatrixXd r = Eigen::MatrixXd::Identity(n, n);
  for (std::size_t j = 0; j + 1 < n; ++j)
    for (std::size_t i = j + 1; i < n; ++i) {
      double v = correlation_value(cols[j][i - j - 1]);
      r(i, j) = r(j, i) = std::isnan(v) ? 0.0 : v;
    }
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(r, Eigen::EigenvaluesOnly);
  return es.info() == Eigen::Success && es.eigenvalues().minCoeff() >= -1e-12;
}

}  // namespace

std::vector<std::vector<int>> correlation_columns(std::span<const double> cov, std::size_t n) {
  if (n < 2 || n > 13 || cov.size() != n * n) return {};
  std::vector<double> sigma(n);
  for (std::size_t i = 0; i < n; ++i) {
    double v = cov[i * n + i];
    sigma[i] = (std::isfinite(v) && v >= 0) ? std::sqrt(v) : kNaN;
  }
  // rho(i, j) for i > j, as doubles (NaN: unavailable)
  std::vector<std::vector<double>> rho(n - 1);
  for (std::size_t j = 0; j + 1 < n; ++j)
    for (std::size_t i = j + 1; i < n; ++i) {
      double c = 0.5 * cov[i * n + j] + 0.5 * cov[j * n + i];
      double r;
      if (std::isnan(sigma[i]) || std::isnan(sigma[j]) || !std::isfinite(c))
        r = kNaN;
      else if (sigma[i] == 0 || sigma[j] == 0)
        r = 0;
      else
        r = c / sigma[i] / sigma[j];
      rho[j].push_back(r);
    }
  auto cells = [&](double shrink) {
    std::vector<std::vector<int>> cols(n - 1);
    for (std::size_t j = 0; j + 1 < n; ++j)
      for (double r : rho[j]) cols[j].push_back(correlation_code(std::isnan(r) ? r : r * shrink));
    return cols;
  };
  for (int m = 0; m < 100; ++m) {
    auto cols = cells(1.0 - m / 100.0);
    if (decoded_psd(cols, n)) return cols;
  }
  return cells(0.0);  // the identity (or unavailable cells): always PSD
}

std::vector<double> correlation_from_columns(const std::vector<std::vector<int>>& columns, std::size_t n) {
  std::vector<double> r(n * n, kNaN);
  for (std::size_t i = 0; i < n; ++i) r[i * n + i] = 1.0;
  for (std::size_t j = 0; j + 1 < n && j < columns.size(); ++j)
    for (std::size_t i = j + 1; i < n && i - j - 1 < columns[j].size(); ++i)
      r[i * n + j] = r[j * n + i] = correlation_value(columns[j][i - j - 1]);
  return r;
}

std::vector<double> covariance_from_correlation(std::span<const double> corr, std::span<const double> sigmas) {
  std::size_t n = sigmas.size();
  std::vector<double> c(n * n, 0.0);
  if (corr.size() != n * n) return c;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) {
      double r = i == j ? 1.0 : corr[i * n + j];
      if (std::isnan(r)) r = 0;
      c[i * n + j] = sigmas[i] * r * sigmas[j];
    }
  return c;
}

}  // namespace cpm::confidence
