// A received radio frame made into what the CAV's perception uses: GeoNetworking/BTP taken
// apart (cpm::capture), the CPM decoded (cpm::decode, the real decoder), and its content as
// Gaussians (cpm_gaussians): the sensing station's pose in the CAV's local frame and each
// perceived object in the sensing station's frame.
#pragma once
#include <Eigen/Dense>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "cpm/diagnostic.hpp"
#include "cpm/reference/cpm_gaussians.hpp"
#include "cpm/reference/local_frame.hpp"
#include "cpm/reference/multi_class.hpp"
#include "cpm/reference/object_transform.hpp"
#include "cpm/view.hpp"

namespace cpm::reference::cav {

struct ReceivedObject {
  std::optional<int> id;  ///< objectId (v1 objectID): unique per station, not over stations
  /// The most confident class's road-user kind; `other` for an unclassified object.
  RoadUserClass cls = RoadUserClass::other;
  bool classified = false;
  /// (x, y, yaw) in the sensing station's frame (m, rad), as cpm_gaussians gives it; a yaw the
  /// CPM does not carry has sigma 180 deg (the position does not depend on it).
  Pose pose;
  /// Velocity in the same frame (m/s); zero with `velocity_known` false when not sent.
  Eigen::Vector2d velocity_mps = Eigen::Vector2d::Zero();
  Eigen::Matrix2d velocity_cov = Eigen::Matrix2d::Zero();  ///< diagonal: the CPM's per-axis confidences
  bool velocity_known = false;
  double measurement_time_offset_s = 0;  ///< measurement time minus the CPM's reference time
};

struct Reception {
  int version = 0;
  std::uint32_t station_id = 0;
  OriginatingStation station = OriginatingStation::unknown;
  /// The sensing station's pose in the local frame (x, y, yaw of the objects' frame): the
  /// reference position with its confidence ellipse; for an RSU (whose objects are East/North)
  /// yaw 0 with cpm_gaussians' epsilon sigma (GaussianOptions::rsu_heading_sigma_deg, 0.001 deg).
  Pose sensing;
  /// The CPM's reference time as cpm::view gives it: v2 TAI s since 2004; v1 generationDeltaTime
  /// (TimestampIts mod 65.536 s). generation_time_its_s() makes either absolute.
  double reference_time_s = 0;
  std::vector<ReceivedObject> objects;
  /// Objects left out (no position or confidence), as cpm_gaussians names them, and the decoder's
  /// warnings.
  Diagnostics warnings;
};

struct ReceptionError {
  enum class Kind {
    not_its,      ///< the frame holds no unsecured GN/BTP packet (truncated, inconsistent, encrypted)
    not_cpm,      ///< well-formed, but another port or packet type
    undecodable,  ///< the BTP payload does not decode as a CPM
    no_pose,      ///< it decodes, but the sensing station's pose cannot be formed
  };
  Kind kind = Kind::not_its;
  std::string path;  ///< the CPM field, where the decoder or cpm_gaussians names one
  std::string message;
  /// "undecodable: payload.cpmContainers[0].containerId: value 17 outside (1..16)"
  std::string to_string() const;
};
const char* to_string(ReceptionError::Kind k);

struct ReceptionResult {
  std::optional<Reception> value;  ///< set exactly when `error` is not
  std::optional<ReceptionError> error;
  explicit operator bool() const { return value.has_value(); }
};

/// One LINKTYPE_ETHERNET frame (as V2xLink delivers it). Never throws.
ReceptionResult receive(std::span<const std::uint8_t> frame, const LocalFrame& local,
                        const GaussianOptions& options = {});
/// A bare UPER CPM (no GN/BTP). Never throws.
ReceptionResult receive_cpm(std::span<const std::uint8_t> uper, const LocalFrame& local,
                            const GaussianOptions& options = {});

/// The reception's reference time as TAI s since 2004. v2 carries it; v1 only modulo 65.536 s,
/// so the one nearest `receiver_its_s` (the receiver's clock) is taken: right while the two
/// clocks agree within 32 s.
double generation_time_its_s(const Reception& r, double receiver_its_s);

}  // namespace cpm::reference::cav
