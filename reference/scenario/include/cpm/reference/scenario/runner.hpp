// The closed loop of a reference CAV scenario, one 100 ms step at a time: the IRSU senses the
// scene (the CAV in it) and broadcasts CPMs; the V2X link carries them; the CAV localises itself,
// receives and decodes them, tracks what they hold, predicts it 1.5 s ahead, fills its cost map,
// plans with hybrid A* toward a goal along its route, decides whether to stop before a crossing,
// and drives (speed profile, pure pursuit, kinematic bicycle). A CAV driven by hand (urban-corner)
// only perceives. Free of files: run.hpp writes what the steps return.
#pragma once
#include <Eigen/Dense>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cpm/reference/cav/link.hpp"
#include "cpm/reference/cav/track.hpp"
#include "cpm/reference/control/bicycle.hpp"
#include "cpm/reference/planning/grid.hpp"
#include "cpm/reference/scenario/definition.hpp"

namespace cpm::reference::scenario {

struct RunnerOptions {
  /// Added to the scene's and the CAV's seeds: another draw of every noise, the same scenario.
  std::uint64_t seed = 0;
  double horizon_s = 1.5;  ///< of the pedestrians' constant-velocity prediction
  /// The planner's goal along the route: 4 s ahead at the CAV's speed, within these.
  double goal_min_m = 15, goal_ahead_m = 35;
  /// A crossing counts as occupied when a road user's current or predicted 95 % ellipse comes
  /// within this of it.
  double crossing_margin_m = 0.5;
  double stop_margin_m = 0.5;  ///< between the CAV's front and the stop line at rest
  double clear_hold_s = 1.0;   ///< a crossing counts as clear once it has been for this long
  /// A track whose velocity is less certain than this (per axis) is not predicted onto a
  /// crossing: its current position counts only.
  double max_velocity_sigma_mps = 1.0;
};

/// A road user's or the CAV's true state (the CAV's: the footprint centre).
struct ActorState {
  std::string actor;  ///< "cav" or the road user's name
  double x = 0, y = 0, heading_deg = 0, speed_mps = 0;
};

struct StepRecord {
  double t_s = 0;
  std::vector<ActorState> actors;  ///< the CAV first
  std::vector<cav::Track> tracks;  ///< the CAV's, in the global frame
  double sigma_position_m = 0;     ///< the CAV's localisation, as it claims
  // Planning (autonomous CAVs only):
  bool planned = false;               ///< hybrid A* found a path this step
  std::string plan_failure;           ///< why not (Plan::failure, or "no free goal")
  std::vector<planning::Pose2> path;  ///< the path followed, world frame, rear axle
  std::optional<double> stop_at_m;    ///< along the path: where the CAV's rear axle must rest
  std::string stop_reason;            ///< "crossing occupied", "path blocked"
  double planning_ms = 0;             ///< wall time of the planner (for information only)
  int receptions = 0, reception_errors = 0;
};

class Runner {
 public:
  /// Throws std::invalid_argument when the definition cannot run (e.g. a route whose lanelets
  /// hold no centreline).
  Runner(Definition definition, RunnerOptions options = {});
  ~Runner();
  bool done() const;
  StepRecord step();
  const Definition& definition() const;
  const cav::V2xLink& link() const;
  /// The cost map of the last step (autonomous CAVs), for the figure.
  const planning::Grid* costmap(planning::Pose2* origin) const;
  const control::VehicleParams& vehicle() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace cpm::reference::scenario
