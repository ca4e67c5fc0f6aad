// The CAV's perception from CPMs: each 100 ms step, the objects of the CPMs received since the
// last step (and those held, see below) are
//  1. moved to the step's time along their CPM velocity (a report is at least the link's latency
//     old, and one generation period more: 0.17 m for a walker);
//  2. transformed into the CAV's frame with the unscented transform over [CAV estimate, sensing
//     station pose, object] (object_transform.hpp), then into the CAV's believed global frame
//     by the estimate's mean (the covariance rotated): that covariance holds the CAV's own pose
//     uncertainty, and a localisation correction shrinks it;
//  3. dropped when they land inside the CAV's own footprint plus a margin (the IRSU sees the
//     CAV, and may see its driver as a pedestrian: any class is dropped);
//  4. fed to one GM-PHD filter per class with their own covariances (measurement-driven birth);
//  5. reported with the CAV's pose uncertainty added to each track's covariance (see
//     PerceptionOptions::pose_in_measurements for why there and not in the measurements).
// A CPM does not carry every object every time (a walker at least every 0.5 s, a car about every
// 0.8 s; a lost frame doubles that), and a GM-PHD filter would count each step without it as a
// missed detection (p_D 0.9: one miss takes a track below extraction). So the last report of each
// (station, objectId) is held for `hold_s` and fed every step, moved along its CPM velocity; its
// k-th use (k >= 2) counts k (k - 1) times its object covariance, so that all uses of one report
// carry less than twice its information.
#pragma once
#include <Eigen/Dense>
#include <cstdint>
#include <map>
#include <span>
#include <vector>

#include "cpm/reference/cav/reception.hpp"
#include "cpm/reference/cav/track.hpp"
#include "cpm/reference/gm_phd.hpp"
#include "cpm/reference/multi_class.hpp"
#include "cpm/reference/unscented.hpp"

namespace cpm::reference::cav {

/// The CAV's outline, a rectangle in its own frame (x forward, y left) around the pose's origin
/// shifted `centre_ahead_m` forward.
struct Footprint {
  double length_m = 4.5, width_m = 1.8;
  double centre_ahead_m = 0;
};

/// The GM-PHD parameters per class (all five, so that any CPM class has a filter) at 10 Hz over
/// `region` of the local frame: the IRSU's (irsu::default_tracking: motion models, p_D 0.9, label
/// memory 2 s) with clutter 0.01 per scan over the region.
std::map<RoadUserClass, GmPhdParameters> default_cav_tracking(const SurveillanceRegion& region = {-200, 200, -200,
                                                                                                  200});

struct PerceptionOptions {
  std::map<RoadUserClass, GmPhdParameters> tracking = default_cav_tracking();
  double step_s = 0.1;  ///< must equal the tracking's period
  /// Around the footprint: covers 3 sigma of a loosely corrected localisation plus the IRSU's
  /// detection offset (it measures the visible surface's centroid).
  double footprint_margin_m = 0.5;
  /// TAI s since 2004 at scene time 0 (the IRSU's start_unix_s by default): the CPMs' times on
  /// the CAV's clock.
  double its_time_at_zero_s;
  /// A CPM older than this at the step (or from the future by more than a step) is ignored.
  double max_age_s = 1.0;
  /// false (the default): the tracker's measurements carry the sensing station's and the CPM's
  /// uncertainty, and the CAV's pose uncertainty is added to each reported track (linearised
  /// over the pose). true: the measurements carry it too, as `PerceivedMeasurement::cov` does.
  /// That pose error is common to every object of a step and correlated over seconds, so as
  /// measurement noise the filter would average it away: it lags (walker RMSE 0.44 m against
  /// 0.21 m on 30 s of the figure-eight, perception_test) and claims too small a relative
  /// uncertainty.
  bool pose_in_measurements = false;
  /// How long the last report of an object is fed (see above): two of a walker's inclusion
  /// periods. 1.5 s bridges two lost CPMs but extrapolates a turning walker too far (30 % loss:
  /// tracked 97 % of the time, RMSE 0.42 m, against 90 % and 0.34 m).
  double hold_s = 1.0;
  int coast_steps = 5;  ///< a lost track is reported on its prediction this many steps
  UtParameters ut;
  PerceptionOptions();
};

/// A CPM object as it was fed to the tracker (or dropped as the CAV itself).
struct PerceivedMeasurement {
  std::uint32_t station_id = 0;
  std::optional<int> object_id;
  RoadUserClass cls = RoadUserClass::other;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  ///< believed global frame, at the step's time
  /// With the CAV's pose uncertainty (and a held report's inflation, see above).
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  /// What the tracker got (without it unless pose_in_measurements); zero when dropped.
  Eigen::Matrix2d tracker_cov = Eigen::Matrix2d::Zero();
  Eigen::Vector2d in_cav_frame = Eigen::Vector2d::Zero();  ///< x forward, y left
  bool own = false;                                        ///< inside the footprint + margin: dropped
  double report_age_s = 0;                                 ///< the step's time minus the report's measurement time
  int uses = 0;                                            ///< of the report, this one included (see above)
};

struct PerceptionStep {
  double t_s = 0;
  /// Updated this step first (by class, then the filter's label), then coasting ones.
  std::vector<Track> tracks;
  std::vector<PerceivedMeasurement> measurements;
  std::size_t receptions_used = 0, receptions_stale = 0;
};

class Perception {
 public:
  /// Throws std::invalid_argument for a step <= 0 or one that differs from a filter's period,
  /// and for tracking parameters the filter refuses.
  explicit Perception(PerceptionOptions options = {});
  /// One step at scene time `t_s` (steps `step_s` apart): `receptions` are those delivered since
  /// the last step, `cav` the CAV's pose estimate (localisation.hpp) at `t_s`. Of an object that
  /// several receptions of a station carry, the latest report is used (and held).
  PerceptionStep step(double t_s, std::span<const Reception> receptions, const Pose& cav,
                      const Footprint& footprint = {});
  const PerceptionOptions& options() const { return options_; }

 private:
  PerceptionOptions options_;
  MultiClassTracker tracker_;
  std::map<std::pair<RoadUserClass, TrackLabel>, std::uint64_t> labels_;
  struct Held {
    ReceivedObject object;
    Pose sensing;
    std::uint32_t station_id = 0;
    double measured_its = 0;
    int uses = 0;
  };
  std::map<std::pair<std::uint32_t, int>, Held> held_;
};

}  // namespace cpm::reference::cav
