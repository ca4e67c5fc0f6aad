// How well the reference IRSU tracks what is there: the paper's car-park comparison (ground truth
// sampled at 1 Hz with RTK-like noise against the track at the same time), per distance band, the
// covariance's consistency (NEES), the distance at which each road user is first tracked, and
// whether its label survives (a crossing).
#pragma once
#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "cpm/reference/irsu/pipeline.hpp"

namespace cpm::reference::irsu {

struct MetricsOptions {
  double sample_period_s = 1.0;  ///< the ground truth's rate (RTK at 1 Hz)
  double rtk_sigma_m = 0.014;    ///< its noise per axis
  /// A track of the road user's class within this distance tracks it (one track per road user,
  /// nearest first); beyond it the sample counts as missed.
  double gate_m = 1.5;
  std::vector<double> band_edges_m{0, 5, 10, 15, 22, 30, 45, 80};
  std::uint64_t seed = 1;  ///< of the RTK noise (the run's seed + 1, so it differs from the sensors')
};

struct BandMetrics {
  double from_m = 0, to_m = 0;
  int samples = 0;       ///< 1 Hz truth samples of a road user in the band
  int missed = 0;        ///< of which no track was within the gate
  double rmse_m = 0;     ///< over the tracked samples (0 when none)
  double mean_nees = 0;  ///< e^T P^-1 e of the 2-D position (2 for a consistent covariance)
};

struct RoadUserMetrics {
  std::string name;
  scene::Kind kind = scene::Kind::pedestrian;
  int samples = 0, missed = 0;
  double rmse_m = 0, mean_nees = 0;
  /// When and how far from the IRSU it was first tracked (every step counts, not only samples).
  std::optional<double> first_tracked_s, detection_range_m;
  /// Whether it was present and untracked farther away than detection_range_m before: only then
  /// is that distance a detection range rather than where it appeared.
  bool approached = false;
  std::vector<std::uint64_t> labels;  ///< the labels that tracked it, in order of first use
  int label_switches = 0;             ///< times the tracking label changed
  int tracked_steps = 0, present_steps = 0;
};

struct Metrics {
  std::vector<BandMetrics> bands;
  int samples = 0, missed = 0;
  double rmse_m = 0, mean_nees = 0;
  std::vector<RoadUserMetrics> road_users;
  /// Reported track-steps that tracked no road user (clutter or a duplicate), and all of them.
  int false_track_steps = 0, track_steps = 0;
  int cpms = 0;
  std::uint64_t cpm_bytes = 0;
};

/// One 1 Hz ground-truth sample against its track.
struct Sample {
  double t_s = 0;
  int road_user = 0;
  double distance_m = 0;  ///< of the (noisy) truth from the IRSU
  bool tracked = false;
  double error_m = 0, nees = 0;  ///< when tracked
};

/// Collects what the steps give and computes the metrics at the end.
class MetricsRecorder {
 public:
  MetricsRecorder(const scene::Scenario& scenario, MetricsOptions options);
  void add(const Step& step);
  Metrics finish() const;
  const std::vector<Sample>& samples() const { return samples_; }

 private:
  const scene::Scenario* scenario_;
  MetricsOptions options_;
  std::mt19937_64 rng_;
  std::vector<Sample> samples_;
  std::vector<RoadUserMetrics> users_;
  std::vector<double> farthest_untracked_m_;
  std::vector<std::uint64_t> last_label_;
  int false_track_steps_ = 0, track_steps_ = 0, cpms_ = 0;
  std::uint64_t cpm_bytes_ = 0;
};

/// One step's association: for each truth state (in order), the index of the track that tracks
/// it, or -1; each track used once. As CLEAR MOT does, a road user keeps the track of label
/// `previous[road_user]` (0: none) while that one is within `gate_m`, so that two tracks passing
/// close do not count as switches; the others are paired greedily, nearest first, of the same
/// class within `gate_m`.
std::vector<int> associate(const std::vector<TruthState>& truth, const std::vector<Track>& tracks, double gate_m,
                           const std::vector<std::uint64_t>& previous = {});

}  // namespace cpm::reference::irsu
