// The reference pipeline's world: a deterministic scene read from a scenario file (JSON,
// reference/scene/README.md): flat ground, buildings that occlude (footprints with heights),
// and road users that follow trajectories. Metres, seconds, radians nowhere: angles in degrees.
// The scene frame: x East, y North, z up, origin at the IRSU's ground point.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace cpm::reference::scene {

struct Vec2 {
  double x = 0, y = 0;
};

/// What a road user is: the classes the IRSU's camera classifier reports.
enum class Kind { pedestrian, cyclist, car };
std::string_view to_string(Kind k);
std::optional<Kind> kind_of(std::string_view name);

struct Waypoint {
  Vec2 position_m;
  double speed_mps = 0;  ///< on the segment that starts here
};

/// A path through waypoints, each segment at the speed of its first waypoint; a loop returns
/// to the first waypoint and starts over.
class Trajectory {
 public:
  struct State {
    Vec2 position_m, velocity_mps;
    double heading_deg = 0;  ///< of the velocity, from the x axis, counter-clockwise
    bool present = false;    ///< false before the start and after the end of an open path
  };

  /// `points.size() >= 2`, every speed > 0 (the caller checks; parse() does).
  Trajectory(std::vector<Waypoint> points, bool loop);
  /// Two circles of `radius_m` side by side along x, touching at `centre_m`: the first
  /// counter-clockwise, the second clockwise, at `speed_mps`, starting at the centre heading +x.
  static Trajectory figure_eight(Vec2 centre_m, double radius_m, double speed_mps);

  /// The state `t_s` seconds after the road user's start.
  State at(double t_s) const;
  /// The time of one pass through every segment.
  double period_s() const { return times_.back(); }
  const std::vector<Waypoint>& points() const { return points_; }
  bool loop() const { return loop_; }

 private:
  std::vector<Waypoint> points_;
  bool loop_ = false;
  std::vector<double> times_;  ///< time at which each segment starts; the last: the end
};

struct RoadUser {
  std::string name;
  Kind kind = Kind::pedestrian;
  double length_m = 0, width_m = 0, height_m = 0;
  double start_s = 0;  ///< scene time at which it appears at the trajectory's start
  Trajectory trajectory{{{{0, 0}, 1}, {{1, 0}, 1}}, false};
  /// Its state at scene time `t_s`.
  Trajectory::State at(double t_s) const { return trajectory.at(t_s - start_s); }
};

struct Building {
  std::vector<Vec2> footprint_m;  ///< a simple polygon, >= 3 corners
  double height_m = 0;
};

struct Scenario {
  std::string name;
  std::uint64_t seed = 1;  ///< the sensors' noise; the same seed gives the same run
  double duration_s = 0;
  std::vector<Building> buildings;
  std::vector<RoadUser> road_users;
};

/// A scenario file's fault: the JSON member ("road_users[2].trajectory.waypoints[0].speed_mps")
/// and what is wrong with it.
struct Error {
  std::string path;  ///< empty: the document itself
  std::string message;
  /// "scenario: road_users[2].kind: unknown class "truck" (pedestrian, cyclist, car)"
  std::string to_string() const;
};

struct Parsed {
  std::optional<Scenario> scenario;  ///< set exactly when `error` is not
  std::optional<Error> error;
  explicit operator bool() const { return scenario.has_value(); }
};

/// Reads a scenario file's text. Never throws; unknown members are errors (a misspelt member
/// would otherwise be silently ignored).
Parsed parse(std::string_view json_text);

}  // namespace cpm::reference::scene
