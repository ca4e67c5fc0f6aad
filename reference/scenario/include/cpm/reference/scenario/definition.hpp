// A reference CAV scenario (issue 16): the IRSU's scene (reference/scene's format, under
// "scene"), the Lanelet2 map beside it, and the CAV: where it starts, whether it drives itself
// along a route or is driven by hand along a path, its V2X link and its localisation. The frame
// is the scene's: x East, y North, metres, origin at the IRSU's ground point, which is also the
// map's projection origin.
#pragma once
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "cpm/reference/map.hpp"
#include "cpm/reference/scene.hpp"

namespace cpm::reference::scenario {

struct V2x {
  bool enabled = true;
  double latency_s = 0.05;
  double loss_probability = 0;
};

/// The CAV's localisation error model (reference/cav/localisation.hpp): its standard deviation
/// right after a correction, its random walk between corrections, and when corrections come.
struct Localisation {
  double sigma_corrected_m = 0.1;
  double sigma_heading_deg = 0.5;
  double random_walk_m_per_sqrt_s = 0.1;
  double correction_period_s = 10;  ///< 0: only at `corrections_s`
  std::vector<double> corrections_s;
};

struct Cav {
  /// Autonomous: the footprint's centre, the heading (degrees counter-clockwise from x) and the
  /// speed at t = 0.
  scene::Vec2 start_m;
  double heading_deg = 0;
  double speed_mps = 0;
  double length_m = 4.5, width_m = 1.8;
  /// Autonomous: the lanelets to drive along, in order, and the goal (footprint centre) at the end.
  std::vector<std::int64_t> route;
  std::optional<scene::Vec2> goal_m;
  /// Driven by hand instead: the scene's road user of this name is the CAV (a car whose
  /// trajectory is the driver's; the IRSU senses it as any road user). Empty: autonomous.
  std::string manual_road_user;
  V2x v2x;
  Localisation localisation;
};

struct Definition {
  std::string name, summary;
  double origin_latitude_deg = 48.26470, origin_longitude_deg = 11.67110;
  scene::Scenario scene;
  std::string map_file;  ///< as written in the file: relative to the scenario file's folder
  map::Map map;          ///< read by load()
  Cav cav;
  int cpm_version = 2;
};

struct Error {
  std::string path;  ///< the JSON member, "cav.route[2]"; empty: the document
  std::string message;
  std::string to_string() const;  ///< "scenario: cav.route[2]: lanelet 7 is not in the map"
};

struct Parsed {
  std::optional<Definition> definition;  ///< set exactly when `error` is not
  std::optional<Error> error;
  explicit operator bool() const { return definition.has_value(); }
};

/// Reads a scenario's text; `read_map` returns the text of the map file it names (nullopt: it
/// cannot be read). Unknown members are errors. The route's lanelets must be in the map.
Parsed parse(std::string_view json_text, const std::function<std::optional<std::string>(const std::string&)>& read_map);

/// Reads the scenario file and its map beside it.
Parsed load(const std::string& path);

/// The bundled scenarios' names, in the order of `cpm-reference scenario --list`, with their
/// one-line summaries.
struct Bundled {
  std::string name, summary;
};
std::vector<Bundled> bundled(const std::string& directory);

}  // namespace cpm::reference::scenario
