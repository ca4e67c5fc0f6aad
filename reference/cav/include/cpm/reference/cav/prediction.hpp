// Constant-velocity prediction of a track over the planner's horizon: the mean moves at the
// track's velocity, the covariance grows as F P F^T + Q with white-noise acceleration
// (Q = sigma_a^2 G G^T, G = [dt^2/2 I; dt I], the tracker's own motion model).
#pragma once
#include <Eigen/Dense>
#include <optional>
#include <vector>

#include "cpm/reference/cav/track.hpp"

namespace cpm::reference::cav {

struct PredictedState {
  double dt_s = 0;  ///< ahead of the track's time
  Eigen::Vector4d state = Eigen::Vector4d::Zero();
  Eigen::Matrix4d cov = Eigen::Matrix4d::Zero();
};

/// The process noise per class (m/s^2): the CAV tracker's sigma_v (perception.hpp), which is the
/// IRSU's: pedestrian 0.8, cyclist 1.5, vehicle 2.0, animal and other 1.5.
double sigma_acceleration_mps2(RoadUserClass c);

/// The states at dt, 2 dt, ... up to `horizon_s` (15 for the defaults). `sigma_a_mps2`: the
/// process noise; nullopt: the class's. Throws std::invalid_argument for dt <= 0, horizon < 0,
/// or sigma_a < 0.
std::vector<PredictedState> predict(const Track& track, double horizon_s = 1.5, double dt_s = 0.1,
                                    std::optional<double> sigma_a_mps2 = std::nullopt);

}  // namespace cpm::reference::cav
