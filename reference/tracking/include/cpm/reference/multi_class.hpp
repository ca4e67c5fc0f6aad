// A multi-class front: one GM-PHD filter per road-user class, so that a
// pedestrian's detection never updates, confirms or gives birth to a vehicle
// track (and each class keeps its own motion model, e.g. a smaller sigma_v for
// pedestrians). Labels are per filter: a track is (class, label).
#pragma once
#include <map>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "cpm/reference/gm_phd.hpp"
#include "cpm/rules.hpp"

namespace cpm::reference {

/// The road-user kinds of cpm::rules (vehicle, pedestrian, cyclist, animal, other).
using RoadUserClass = rules::RoadUserKind;
using rules::to_string;

/// The class of a cpm::view class name: cpm::rules::road_user_kind (the kind of road user,
/// not the standard's Type-A / Type-B: a v2 "vehicle/pedestrian" is tracked as a pedestrian).
/// nullopt for "unknown" and "" (no class to sort the detection by).
inline std::optional<RoadUserClass> road_user_class(std::string_view view_class_name) {
  return rules::road_user_kind(view_class_name);
}

struct ClassifiedMeasurement {
  RoadUserClass cls = RoadUserClass::other;
  Measurement z = Measurement::Zero();
  /// The measurement's own covariance; zero: its class's SensorModel R. A scan gives either
  /// every measurement of a class its covariance or none.
  MeasurementCovariance r = MeasurementCovariance::Zero();
};

struct ClassifiedEstimate {
  RoadUserClass cls = RoadUserClass::other;
  TrackEstimate estimate;
};

class MultiClassTracker {
 public:
  /// One filter per entry; throws std::invalid_argument when `classes` is empty or a
  /// parameter set is invalid.
  explicit MultiClassTracker(const std::map<RoadUserClass, GmPhdParameters>& classes);
  /// One scan: each measurement goes to its class's filter only; every filter steps (one
  /// with no measurement this scan sees an empty scan). Throws std::invalid_argument for a
  /// measurement of a class that has no filter, and for a
  /// class whose measurements mix own covariances and none. Estimates ordered by class, then label.
  std::vector<ClassifiedEstimate> step(std::span<const ClassifiedMeasurement> z);
  /// After a step: every filter's tracks lost 1 .. `max_steps` steps ago, predicted to now
  /// (GmPhdFilter::coasting), ordered by class, then label.
  std::vector<ClassifiedEstimate> coasting(int max_steps) const;
  /// Throws std::out_of_range for a class without a filter.
  const GmPhdFilter& filter(RoadUserClass c) const;

 private:
  std::map<RoadUserClass, GmPhdFilter> filters_;
};

}  // namespace cpm::reference
