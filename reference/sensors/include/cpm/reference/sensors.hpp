// The reference IRSU's sensors, simulated against a scene (cpm/reference/scene.hpp): a 16-beam
// lidar ray-cast with occlusion, and pinhole cameras whose simulated classifier reports boxes of
// the road users it sees (reference/sensors/README.md has the models and their tuning).
//
// Frames. The IRSU frame is the scene frame: x East, y North, z up, origin at the IRSU's ground
// point. A sensor's body frame is x forward, y left, z up; its Mount places it in the IRSU frame.
// A camera's optical frame is z forward (= body x), x right (= -body y), y down (= -body z);
// pixels (u right, v down) from the top-left corner of the image.
#pragma once
#include <Eigen/Dense>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "cpm/reference/scene.hpp"

namespace cpm::reference::sensors {

using Vec3 = Eigen::Vector3d;
using Pixel = Eigen::Vector2d;  ///< (u, v)
/// The sensors' noise: one generator per run, seeded from Scenario::seed, so the same seed gives
/// the same run.
using Rng = std::mt19937_64;

/// Where a sensor sits in the IRSU frame (its extrinsics).
struct Mount {
  Vec3 position_m = Vec3::Zero();
  double yaw_deg = 0;    ///< body x from IRSU x, counter-clockwise about z
  double pitch_deg = 0;  ///< positive: body x tilted down
  /// Body to IRSU: p_irsu = rotation() * p_body + position_m.
  Eigen::Matrix3d rotation() const;
  Vec3 to_irsu(const Vec3& body) const;
  Vec3 to_body(const Vec3& irsu) const;
};

// ------------------------------------------------------------------------------ lidar --

struct LidarConfig {
  Mount mount{Vec3(0, 0, 2.0), 0, 0};  ///< on a tripod, 2 m above the ground
  int beams = 16;                      ///< evenly spaced from elevation_min to elevation_max
  double elevation_min_deg = -15, elevation_max_deg = 15;
  double azimuth_step_deg = 0.2;  ///< a full turn per scan
  double scan_period_s = 0.1;     ///< 10 Hz
  double min_range_m = 0.5, max_range_m = 100;
  double range_sigma_m = 0.02;  ///< Gaussian noise on each return's range
};

/// What a lidar ray hit first.
enum class Surface { ground, building, road_user };

struct LidarPoint {
  Vec3 position_m = Vec3::Zero();  ///< IRSU frame, with the range noise
  double range_m = 0;              ///< from the lidar, with the noise
  int beam = 0;                    ///< 0 = lowest
  double azimuth_deg = 0;          ///< body frame, from body x, counter-clockwise
  Surface surface = Surface::ground;
  /// Index into Scenario::road_users when surface is road_user, else -1. Truth: for tests and
  /// metrics only; the detector never reads it.
  int road_user = -1;
};

/// One scan at scene time `t_s` (the whole turn at that instant: the scene does not move during a
/// scan). Rays that hit nothing within max_range_m give no point. Each road user is an upright box
/// (length along its heading, width, height) on the ground; each building a prism of its footprint.
std::vector<LidarPoint> scan(const scene::Scenario& scenario, double t_s, const LidarConfig& config, Rng& rng);

// ----------------------------------------------------------------------------- camera --

struct Intrinsics {
  double fx = 0, fy = 0, cx = 0, cy = 0;  ///< pixels
};

struct CameraConfig {
  std::string name = "camera";
  Mount mount{Vec3(0, 0, 2.2), 0, 5};
  double hfov_deg = 54, vfov_deg = 42;
  int width_px = 1280, height_px = 960;
  /// From the fields of view: fx = (width / 2) / tan(hfov / 2), centre at the image's middle.
  Intrinsics intrinsics() const;
  /// The pixel of an IRSU-frame point, or nullopt when it is behind the camera or outside the image.
  std::optional<Pixel> project(const Vec3& irsu) const;
};

/// The simulated classifier (a YOLO-like detector's behaviour, not its internals): per class, the
/// probability of a detection falls with distance as a logistic curve and with occlusion; boxes get
/// pixel noise; false positives appear at random. A road user at ground distance d from the camera,
/// with visible fraction f, is detected with probability
///   p_max * logistic((range50_m - d) / range_scale_m) * (f < min_visible ? 0 : f).
struct ClassModel {
  double p_max = 0.97;       ///< detection probability close by, fully visible
  double range50_m = 22;     ///< distance at which it has fallen to p_max / 2
  double range_scale_m = 2;  ///< width of the fall
  double min_visible = 0.3;  ///< below this visible fraction: never detected
  double score_mean = 0.85;  ///< score of a true detection close by (it falls with distance)
};

/// The defaults put the half-probability distances at the paper's detection ranges (about 20 m
/// for pedestrians, 40 m for cars); README.md has the curves.
struct ClassifierModel {
  ClassModel pedestrian{0.97, 21, 2.0, 0.3, 0.85};
  ClassModel cyclist{0.97, 30, 3.0, 0.3, 0.85};
  ClassModel car{0.98, 42, 4.0, 0.25, 0.9};
  double pixel_sigma = 3;                   ///< on each box edge
  double false_positives_per_frame = 0.02;  ///< Poisson mean, per camera
  double p_misclassified = 0.01;            ///< a true detection reported with another class
  const ClassModel& of(scene::Kind k) const;
};

struct Box {
  double u_min = 0, v_min = 0, u_max = 0, v_max = 0;  ///< pixels, clipped to the image
  scene::Kind kind = scene::Kind::pedestrian;
  double score = 0;  ///< (0, 1]
  /// Index into Scenario::road_users, or -1 for a false positive. Truth: tests and metrics only.
  int road_user = -1;
  bool contains(const Pixel& p) const { return p.x() >= u_min && p.x() <= u_max && p.y() >= v_min && p.y() <= v_max; }
};

/// The fraction (0..1) of a road user's surface points that the camera sees unoccluded by
/// buildings and other road users, and inside the image.
double visible_fraction(const scene::Scenario& scenario, double t_s, const CameraConfig& camera, int road_user);

/// The classifier's boxes for one image at scene time `t_s`.
std::vector<Box> detect(const scene::Scenario& scenario, double t_s, const CameraConfig& camera,
                        const ClassifierModel& model, Rng& rng);

// -------------------------------------------------------------------------------- rig --

/// The paper's IRSU: two cameras 45 deg apart (about 100 deg together), facing +x, and the lidar.
struct Rig {
  LidarConfig lidar;
  std::vector<CameraConfig> cameras;
  ClassifierModel classifier;
};
Rig default_rig();

}  // namespace cpm::reference::sensors
