// The reference IRSU end to end: the scene at each 100 ms step, a lidar scan and one image per
// camera, the detector (ground removal, clustering, projection, fusion), one GM-PHD tracker per
// class, and the CPM generation service (v1 or v2) from the IRSU's surveyed pose. Free of any
// file or command line: cpm-reference irsu writes what a step returns.
#pragma once
#include <Eigen/Dense>
#include <cstdint>
#include <map>
#include <optional>
#include <vector>

#include "cpm/codec.hpp"
#include "cpm/reference/generation.hpp"
#include "cpm/reference/irsu/detector.hpp"
#include "cpm/reference/multi_class.hpp"
#include "cpm/reference/scene.hpp"
#include "cpm/reference/sensors.hpp"

namespace cpm::reference::irsu {

/// The tracker's class of a scene road user's kind (a car is a vehicle).
RoadUserClass tracked_class(scene::Kind k);
/// The class name the CPMs of `version` carry for it (physical input names: "pedestrian",
/// "passengerCar"; a cyclist is v1 "person/cyclist", v2 "bicyclist").
const char* cpm_class_name(scene::Kind k, int version);

/// The GM-PHD parameters per class at 10 Hz (reference/irsu/README.md says why each).
std::map<RoadUserClass, GmPhdParameters> default_tracking();

struct IrsuOptions {
  int cpm_version = 2;  ///< 1: TR 103 562, 2: TS 103 324
  sensors::Rig rig = sensors::default_rig();
  DetectorModel detector;
  std::map<RoadUserClass, GmPhdParameters> tracking = default_tracking();
  double step_s = 0.1;  ///< the lidar's period; the CPMs' T_GenCpm
  /// The surveyed position of the IRSU frame's origin (WGS84) and its standard deviation.
  double latitude_deg = 48.26470, longitude_deg = 11.67110;
  double sigma_position_m = 0.005;
  std::uint32_t station_id = 1501;
  /// UTC of scene time 0 (Unix seconds; 2026-06-01T10:00:00Z): the CPMs' reference times.
  std::int64_t start_unix_s = 1780308000;
  /// A track is broadcast once it has been reported this many steps (a one-step clutter track
  /// would otherwise reach other stations).
  int confirm_steps = 3;
  /// A track the filter loses is reported on its prediction for this many steps: at 10 Hz the
  /// classifier misses a pedestrian at 20 m every other image, and one miss takes a GM-PHD
  /// component below the extraction threshold.
  int coast_steps = 5;
};

struct TruthState {
  int road_user = 0;  ///< index into Scenario::road_users
  scene::Kind kind = scene::Kind::pedestrian;
  Eigen::Vector2d position_m = Eigen::Vector2d::Zero(), velocity_mps = Eigen::Vector2d::Zero();
};

struct Track {
  /// Unique over the run and all classes (the per-class filters' labels are not); the CPMs'
  /// objectId is this modulo the version's range.
  std::uint64_t label = 0;
  scene::Kind kind = scene::Kind::pedestrian;
  Eigen::Vector4d state = Eigen::Vector4d::Zero();  ///< x, y, vx, vy
  Eigen::Matrix2d position_covariance = Eigen::Matrix2d::Zero();
  double weight = 0;
  double age_s = 0;        ///< since first reported
  bool broadcast = false;  ///< confirmed: offered to this step's CPM generation
  /// Not detected this step: its last report predicted (the filter lost it at most
  /// `coast_steps` ago); weight 0.
  bool coasted = false;
};

/// A CPM as sent: the UPER message and when (capture clock = reference time + 2 ms).
struct SentCpm {
  Bytes uper;
  std::int64_t reference_its_ms = 0;  ///< TimestampIts of the generation event
  double capture_unix_s = 0;
};

struct Step {
  double t_s = 0;
  std::vector<TruthState> truth;                 ///< the road users present
  std::vector<sensors::LidarPoint> scan;         ///< the whole scan
  std::vector<std::vector<sensors::Box>> boxes;  ///< per camera
  DetectorOutput detector;
  std::vector<Track> tracks;
  std::vector<SentCpm> cpms;
};

/// A road user whose motion the scenario does not hold, e.g. the CAV, driven by its own
/// planner: where it is at this step. The IRSU senses it as it senses the scenario's.
struct Actor {
  scene::Kind kind = scene::Kind::car;
  double length_m = 4.5, width_m = 1.8, height_m = 1.5;
  Eigen::Vector2d position_m = Eigen::Vector2d::Zero();  ///< its footprint's centre
  double heading_deg = 0;                                ///< from the x axis, counter-clockwise
  double speed_mps = 0;
};

class Irsu {
 public:
  /// Throws std::invalid_argument for options that cannot run (a version other than 1 or 2, a
  /// step <= 0, tracking parameters the filter refuses).
  Irsu(scene::Scenario scenario, IrsuOptions options = {});
  /// Whether the scenario's duration has been stepped through.
  bool done() const;
  /// The next 100 ms step (the first at t = 0), with `actors` in the scene besides the
  /// scenario's road users (their TruthState::road_user: scenario's count + their index).
  Step step(const std::vector<Actor>& actors = {});
  const scene::Scenario& scenario() const { return scenario_; }
  const IrsuOptions& options() const { return options_; }

 private:
  scene::Scenario scenario_;
  IrsuOptions options_;
  sensors::Rng rng_;
  MultiClassTracker tracker_;
  GenerationService generation_;
  std::int64_t k_ = 0;
  Background background_;  ///< of the scenario's buildings, scanned once at set-up
  std::map<std::pair<RoadUserClass, TrackLabel>, std::uint64_t> labels_;
  struct Seen {
    double first_s = 0;
    int steps = 0;
  };
  std::map<std::uint64_t, Seen> seen_;
};

}  // namespace cpm::reference::irsu
