#include "cpm/reference/cav/prediction.hpp"

#include <cmath>
#include <stdexcept>

namespace cpm::reference::cav {

double sigma_acceleration_mps2(RoadUserClass c) {
  switch (c) {
    case RoadUserClass::pedestrian: return 0.8;
    case RoadUserClass::cyclist: return 1.5;
    case RoadUserClass::vehicle: return 2.0;
    default: return 1.5;
  }
}

std::vector<PredictedState> predict(const Track& track, double horizon_s, double dt_s,
                                    std::optional<double> sigma_a_mps2) {
  const double sa = sigma_a_mps2.value_or(sigma_acceleration_mps2(track.cls));
  if (!(dt_s > 0)) throw std::invalid_argument("predict: dt must be > 0 s");
  if (!(horizon_s >= 0)) throw std::invalid_argument("predict: horizon must be >= 0 s");
  if (!(sa >= 0)) throw std::invalid_argument("predict: sigma_a must be >= 0");
  Eigen::Matrix4d f = Eigen::Matrix4d::Identity();
  f(0, 2) = f(1, 3) = dt_s;
  Eigen::Matrix<double, 4, 2> g = Eigen::Matrix<double, 4, 2>::Zero();
  g(0, 0) = g(1, 1) = dt_s * dt_s / 2;
  g(2, 0) = g(3, 1) = dt_s;
  const Eigen::Matrix4d q = sa * sa * g * g.transpose();
  std::vector<PredictedState> out;
  // Counted in steps, not by adding dt: 1.5 / 0.1 gives 15 states, not 14 or 16.
  const auto n = static_cast<int>(std::floor(horizon_s / dt_s + 1e-9));
  Eigen::Vector4d x = track.state;
  Eigen::Matrix4d p = track.cov;
  for (int k = 1; k <= n; ++k) {
    x = f * x;
    p = f * p * f.transpose() + q;
    out.push_back({k * dt_s, x, p});
  }
  return out;
}

}  // namespace cpm::reference::cav
