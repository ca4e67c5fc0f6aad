// From a decoded CPM (either version) to the Gaussians the object
// transformation needs: the pose of the frame the perceived objects are given
// in, and each object's (x, y, yaw) with its covariance, in SI units.
//
// Frames (docs/estimation.md "From a CPM to Gaussians"):
//  * v1 vehicle: objects are in the vehicle's frame (ISO 8855); its pose is the
//    reference position with its confidence ellipse and the heading (yaw
//    90 deg - heading) with HeadingConfidence.
//  * v1 RSU (station data container originatingRSUContainer, or stationType
//    roadSideUnit without one) and every v2 station: objects are East/North
//    at the reference position, so the frame's yaw is 0. A v2 vehicle rotated
//    them with its own heading estimate, so the frame's yaw error is that
//    estimate's (orientationAngle confidence); an RSU's is a tiny epsilon
//    (options.rsu_heading_sigma_deg), which keeps the augmented covariance
//    regular without claiming anything.
//  * 95 % confidences become sigmas through the DE's bound (cpm::view):
//    sigma = conf95 / 1.96 (1-D), ellipse semi-axes / 2.4477 (2-D).
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "cpm/codec.hpp"
#include "cpm/diagnostic.hpp"
#include "cpm/reference/local_frame.hpp"
#include "cpm/reference/object_transform.hpp"
#include "cpm/view.hpp"

namespace cpm::reference {

struct GaussianOptions {
  double rsu_heading_sigma_deg = 1e-3;  ///< the RSU's epsilon
  /// An object without a yaw gets yaw 0 with this sigma: no information, in effect (its x, y
  /// do not depend on it).
  double unknown_yaw_sigma_deg = 180;
};

struct CpmGaussians {
  int version = 0;
  std::uint32_t station_id = 0;
  OriginatingStation station = OriginatingStation::unknown;
  double reference_time_s = 0;  ///< as cpm::view gives it
  /// Pose of the objects' frame in the local frame (m, rad).
  Pose frame;
  struct Object {
    std::string path;  ///< cpm::view's path of the object
    std::optional<int> id;
    Pose pose;  ///< in `frame`
    bool yaw_known = true;
    double measurement_time_offset_s = 0;
    std::string class_name;  ///< the most confident class, "" when none
  };
  std::vector<Object> objects;
  /// Objects that cannot be a Gaussian (position or its confidence unavailable or out of
  /// range), as warnings naming the field; they are left out of `objects`.
  Diagnostics skipped;
};

struct CpmGaussiansResult {
  std::optional<CpmGaussians> value;  ///< set exactly when `error` is not
  std::optional<Diagnostic> error;    ///< the station's pose cannot be formed; names the field
  explicit operator bool() const { return value.has_value(); }
};

/// Never throws.
CpmGaussiansResult cpm_gaussians(const Message& m, const LocalFrame& local, const GaussianOptions& options = {});

}  // namespace cpm::reference
