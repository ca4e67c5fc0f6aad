// The Gaussian-mixture PHD filter of B.-N. Vo and W.-K. Ma, "The Gaussian
// Mixture Probability Hypothesis Density Filter", IEEE Trans. Signal
// Processing 54(11), 2006, built of small stages with one job each, which
// GmPhdFilter composes (docs/tracking.md):
//
//   CvPredictor            constant-velocity prediction, survival p_S    (paper Table I)
//   MeasurementDrivenBirth births from the previous scan's measurements  (Ristic, Clark, Vo & Vo 2012)
//   PhdUpdater             Kalman update of every component with every
//                          measurement, missed-detection terms, clutter  (paper Table I)
//   reduce                 pruning T, merging U, cap J_max               (paper Table II)
//   LabelBook              track labels kept across steps, unique per step
//   extract_states         weight > 0.5, round(w) copies                 (paper Table III)
//
// The state is [x, y, vx, vy] (m, m/s), the paper's order; the measurement is
// the position [x, y] (m). Labels are not part of the PHD: each component
// carries the label of the component it was updated or merged from, so the
// mixture's peaks become tracks (Clark, Panta & Vo 2006).
#pragma once
#include <Eigen/Dense>
#include <cstdint>
#include <map>
#include <set>
#include <span>
#include <vector>

namespace cpm::reference {

using TrackState = Eigen::Vector4d;  ///< [x, y, vx, vy]
using TrackCovariance = Eigen::Matrix4d;
using Measurement = Eigen::Vector2d;  ///< [x, y]
/// A measurement's own error covariance (m^2), when the sensor gives one per detection (a
/// detector whose error grows with range); otherwise the SensorModel's R holds for all.
using MeasurementCovariance = Eigen::Matrix2d;
using TrackLabel = std::uint64_t;  ///< 0 is never issued

/// An axis-aligned rectangle (m): the sensor's field of view and the support of the clutter.
struct SurveillanceRegion {
  double x_min = -1000, x_max = 1000, y_min = -1000, y_max = 1000;
  double area() const { return (x_max - x_min) * (y_max - y_min); }
  bool contains(const Measurement& z) const { return z(0) >= x_min && z(0) <= x_max && z(1) >= y_min && z(1) <= y_max; }
};

/// Constant velocity with white-noise acceleration of standard deviation sigma_v (m/s^2).
struct MotionModel {
  double period_s = 1.0;     ///< T, > 0
  double sigma_v = 5.0;      ///< >= 0
  double p_survival = 0.99;  ///< p_S in (0, 1]
};

/// Linear position measurement with independent errors sigma_position (m) on x and y,
/// detection probability p_D, Poisson clutter uniform over the region.
struct SensorModel {
  double sigma_position = 10.0;      ///< > 0 (R must be invertible)
  double p_detection = 0.98;         ///< p_D in (0, 1]
  double clutter_density = 12.5e-6;  ///< lambda_c, false alarms per m^2 per scan, >= 0
  SurveillanceRegion region;
};

/// Measurement-driven birth: each measurement of the previous scan that the
/// filter did not explain seeds a component at its position with zero velocity.
struct BirthModel {
  /// Expected number of births per scan, shared by the unexplained measurements. Chosen by
  /// measurement (docs/tracking.md): 0.05 beats the paper's fixed-birth mass 0.2 (two
  /// components of 0.1) on the Vo & Ma scenario, with fewer short-lived clutter tracks.
  double birth_rate = 0.05;
  double sigma_position = 10.0;  ///< m: the measurement's own error
  double sigma_velocity = 20.0;  ///< m/s: unknown velocity; the scenario's targets move at 12-20 m/s
};

/// Vo & Ma Table II.
struct ReductionParameters {
  double prune_threshold = 1e-5;     ///< T: components of weight <= T are discarded
  double merge_threshold = 4.0;      ///< U: squared Mahalanobis distance
  std::size_t max_components = 100;  ///< J_max
};

/// How LabelBook keeps labels (see there).
struct LabelPolicy {
  int persistence = 2;          ///< steps a lighter duplicate must last to get a label of its own, >= 1
  int memory = 5;               ///< steps a lost label can be found again, >= 0 (0: never)
  double gate = 13.28;          ///< squared Mahalanobis distance of the states (chi-square 4 dof, 99%), > 0
  double position_gate = 9.21;  ///< of the positions alone (chi-square 2 dof, 99%), > 0
};

struct GmPhdParameters {
  MotionModel motion;
  SensorModel sensor;
  BirthModel birth;
  ReductionParameters reduction;
  double extraction_threshold = 0.5;  ///< components of weight > this are targets (paper Table III)
  LabelPolicy labels;                 ///< how labels are kept (LabelBook)
};

/// Throws std::invalid_argument naming the first bad parameter.
void validate(const GmPhdParameters& p);

struct GmComponent {
  double weight = 0;
  TrackState mean = TrackState::Zero();
  TrackCovariance cov = TrackCovariance::Zero();
  TrackLabel label = 0;
  /// Consecutive steps this component has been above the extraction threshold with a
  /// heavier one of the same label (LabelBook::resolve_duplicates); inherited like the label.
  int duplicate_steps = 0;
};
using GmMixture = std::vector<GmComponent>;

/// Sum of the weights: the expected number of targets.
double expected_count(const GmMixture& m);

// ---------------------------------------------------------------- stages

class CvPredictor {
 public:
  explicit CvPredictor(const MotionModel& model);
  const TrackCovariance& transition() const { return f_; }     ///< F
  const TrackCovariance& process_noise() const { return q_; }  ///< Q = sigma_v^2 G G^T, G = [T^2/2 I; T I]
  /// F m, F P F^T + Q; the weight is multiplied by p_S unless `survival` is false (a birth).
  GmComponent predict(const GmComponent& c, bool survival = true) const;
  GmMixture predict(const GmMixture& m) const;

 private:
  TrackCovariance f_, q_;
  double p_s_;
};

struct UpdateResult {
  GmMixture mixture;
  /// rho(z) per measurement: the part of each measurement that the predicted components
  /// explain, 1 - kappa(z) / (kappa(z) + sum_j p_D w_j q_j(z)). Feeds the next scan's births.
  std::vector<double> explained;
};

class PhdUpdater {
 public:
  explicit PhdUpdater(const SensorModel& model);
  const Eigen::Matrix<double, 2, 4>& observation() const { return h_; }  ///< H
  const Eigen::Matrix2d& measurement_noise() const { return r_; }        ///< R
  /// kappa(z): lambda_c inside the region (uniform clutter of mean lambda_c * area), 0 outside.
  double clutter_intensity(const Measurement& z) const;
  /// The missed-detection terms (1 - p_D) w first, in the order of `predicted`, then for each
  /// measurement the detection terms of every component, in the order of `predicted` (a term
  /// whose weight underflows to 0 is left out: it would only be pruned).
  UpdateResult update(const GmMixture& predicted, std::span<const Measurement> z) const;
  /// The same with each measurement's own covariance `r[i]` in place of R (`r` empty: R for
  /// all; else one per measurement, each symmetric positive definite).
  UpdateResult update(const GmMixture& predicted, std::span<const Measurement> z,
                      std::span<const MeasurementCovariance> r) const;

 private:
  Eigen::Matrix<double, 2, 4> h_;
  Eigen::Matrix2d r_;
  double p_d_;
  double clutter_density_;
  SurveillanceRegion region_;
};

class LabelBook;

class MeasurementDrivenBirth {
 public:
  explicit MeasurementDrivenBirth(const BirthModel& model);
  /// Births at the time of `z` (the previous scan): mean [z, 0, 0], covariance
  /// diag(sigma_p^2, sigma_p^2, sigma_v^2, sigma_v^2), weight
  ///   birth_rate * (1 - rho(z)) / max(1, sum_z' (1 - rho(z'))),
  /// each with a fresh label. `explained` is rho per measurement (UpdateResult::explained);
  /// empty means nothing was explained. Measurements with zero weight make no component.
  GmMixture births(std::span<const Measurement> z, std::span<const double> explained, LabelBook& labels) const;
  /// The same with each measurement's own covariance as the birth's position covariance
  /// (`r` empty: sigma_p^2 I).
  GmMixture births(std::span<const Measurement> z, std::span<const double> explained,
                   std::span<const MeasurementCovariance> r, LabelBook& labels) const;

 private:
  BirthModel model_;
};

/// Discards the components of weight <= threshold.
GmMixture prune(const GmMixture& m, double threshold);
/// Vo & Ma Table II merging: repeatedly takes the heaviest remaining component j and merges
/// every remaining i with (m_i - m_j)^T P_i^-1 (m_i - m_j) <= threshold into one (weights
/// summed, moment-matched mean and covariance), which keeps the label of j.
GmMixture merge(const GmMixture& m, double threshold);
/// Keeps the `max_components` heaviest (stable for equal weights).
GmMixture cap(const GmMixture& m, std::size_t max_components);
/// prune, merge, cap.
GmMixture reduce(const GmMixture& m, const ReductionParameters& p);

struct ExtractedState {
  TrackLabel label = 0;
  TrackState state = TrackState::Zero();
  double weight = 0;
  int copy = 0;  ///< 0 .. round(weight) - 1: the paper reports round(w) copies of a mean
  TrackCovariance cov = TrackCovariance::Zero();  ///< the component's
};
/// Vo & Ma Table III: round(w_i) copies of m_i for every component with w_i > threshold,
/// heaviest component first. Labels are the components' (copies share them).
std::vector<ExtractedState> extract_states(const GmMixture& m, double threshold);

/// Issues labels, keeps them unique in what a step reports, and keeps a track's label when
/// the PHD loses and finds it again. The filter calls, each step, after the reduction:
/// predict_lost, resolve_duplicates, reidentify, then extract_states, drop_duplicate_labels,
/// name_copies, and record.
///
/// Why: labels are not part of the PHD. One track's components split (a child per
/// measurement, each child's weight normalised per measurement, so a clutter detection near a
/// track can give a child as heavy as the true one); two tracks' components merge or trade
/// measurements where targets cross; a target missed twice fades below the extraction
/// threshold and is found again by a birth. So:
///  - a step reports the heaviest component of each label only; a lighter duplicate that is
///    still there `persistence` steps in a row is a target of its own (a spawned target);
///  - a label reported in the last `memory` steps but carried by no component above the
///    threshold now is *lost*; its last report is predicted forward each step. A component
///    that needs a label (a duplicate, a copy, or a track reported for the first time) takes
///    the nearest lost label within the gate: squared Mahalanobis distance of the states
///    (position and velocity: crossing targets differ in velocity) under the sum of both
///    covariances, <= `gate` (13.28: chi-square 4 dof, 99%); failing that, of the positions
///    alone, <= `position_gate` (9.21: 2 dof, 99%), for a duplicate still carries the
///    velocity of the track it split from.
class LabelBook {
 public:
  explicit LabelBook(const LabelPolicy& policy = {});
  TrackLabel fresh() { return next_++; }
  TrackLabel issued() const { return next_ - 1; }  ///< the last label issued, 0 for none
  /// Moves the last reports one step on (F, Q) and forgets those older than `memory`.
  void predict_lost(const CvPredictor& predictor);
  /// Among the components above `threshold` that share a label, the heaviest keeps it (and
  /// its duplicate_steps is reset); each other one counts a duplicate step and is relabelled
  /// in the mixture, so that its new label persists:
  ///  - at once with the secondary label that its track's copy had the step before (see
  ///    name_copies): two targets that shared one component keep their labels when they part;
  ///  - else at `persistence` steps, with the nearest lost label, else a fresh one.
  /// Components not duplicated have duplicate_steps reset.
  void resolve_duplicates(GmMixture& m, double threshold);
  /// A label above `threshold` that has never been reported is a new track: if a lost label
  /// is near, it is the lost track found again, and every component of the new label takes it.
  void reidentify(GmMixture& m, double threshold);
  /// Keeps, for each label, the states of its heaviest component only (the others are
  /// duplicates that resolve_duplicates has not relabelled yet). `states` as from extract_states.
  static std::vector<ExtractedState> drop_duplicate_labels(std::vector<ExtractedState> states);
  /// Labels the copies: copy 0 keeps the component's label; copy i >= 1 of label L keeps the
  /// label it had the step before, else takes the nearest lost label, else a fresh one (never
  /// a label that another state of this step carries). These secondary labels of L are kept
  /// across steps while L's weight rounds to > i.
  std::vector<ExtractedState> name_copies(std::vector<ExtractedState> states);
  /// Notes what this step reported (after name_copies): the last reports of lost labels.
  void record(const std::vector<ExtractedState>& reported);
  /// After record(): the labels reported 1 .. `max_age` steps ago but not now, each with its
  /// last report predicted to now (weight 0), ordered by label.
  std::vector<ExtractedState> lost(int max_age) const;

 private:
  struct Last {
    TrackState mean;
    TrackCovariance cov;
    int age = 0;  ///< steps since reported
  };
  /// The nearest lost label (reported before, not in `used`) within the gate of (mean, cov), or 0.
  TrackLabel nearest_lost(const TrackState& mean, const TrackCovariance& cov, const std::set<TrackLabel>& used) const;

  LabelPolicy policy_;
  TrackLabel next_ = 1;
  std::map<TrackLabel, std::vector<TrackLabel>> copies_;
  std::map<TrackLabel, Last> last_;
  std::set<TrackLabel> reported_;
};

// ---------------------------------------------------------------- filter

struct TrackEstimate {
  TrackLabel label = 0;
  TrackState state = TrackState::Zero();
  double weight = 0;                              ///< of the component it was extracted from
  TrackCovariance cov = TrackCovariance::Zero();  ///< of that component
};

/// One GM-PHD filter: predict, birth, update, reduce, label, extract.
class GmPhdFilter {
 public:
  explicit GmPhdFilter(const GmPhdParameters& p = {});
  /// One scan: the measurements of this time step (any order). Returns the estimates,
  /// one per label, ordered by label.
  std::vector<TrackEstimate> step(std::span<const Measurement> z);
  /// The same with each measurement's own covariance (`r` empty, or one per measurement).
  std::vector<TrackEstimate> step(std::span<const Measurement> z, std::span<const MeasurementCovariance> r);
  const GmMixture& mixture() const { return posterior_; }
  /// After a step: the tracks lost 1 .. `max_steps` steps ago, predicted to now (LabelBook::lost):
  /// what a tracker reports while it coasts through missed detections. Weight 0.
  std::vector<TrackEstimate> coasting(int max_steps) const;
  const GmPhdParameters& parameters() const { return p_; }
  TrackLabel labels_issued() const { return labels_.issued(); }

 private:
  GmPhdParameters p_;
  CvPredictor predictor_;
  PhdUpdater updater_;
  MeasurementDrivenBirth birth_;
  LabelBook labels_;
  GmMixture posterior_;
  std::vector<Measurement> previous_z_;
  std::vector<MeasurementCovariance> previous_r_;
  std::vector<double> previous_explained_;
};

}  // namespace cpm::reference
