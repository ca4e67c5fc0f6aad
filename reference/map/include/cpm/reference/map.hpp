// A Lanelet2 map read from its OSM XML format (pugixml), projected into the pipeline's local
// metric frame (cpm/reference/local_frame.hpp: x East, y North from an origin): the lanelets with
// their left and right bounds and the bounds' line types (whether they may be crossed), crosswalks,
// speed limits, and stop lines. Only what the reference CAV's cost map and speed profile need;
// regulatory elements other than the stop line's way are not read.
#pragma once
#include <Eigen/Dense>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "cpm/reference/local_frame.hpp"

namespace cpm::reference::map {

using Point = Eigen::Vector2d;
using Polyline = std::vector<Point>;

/// A lane boundary's type (Lanelet2 LinestringTagging: type line_thin / line_thick with its
/// subtype, curbstone, road_border, virtual).
enum class LineKind { solid, dashed, solid_solid, dashed_solid, solid_dashed, curbstone, road_border, virtual_line };
std::string_view to_string(LineKind k);

struct Bound {
  std::int64_t id = 0;  ///< the OSM way
  Polyline points;
  LineKind kind = LineKind::solid;
};

/// Whether a vehicle may cross a bound from its left side to its right (in the bound's own
/// direction), as Lanelet2 decides lane changes: dashed both ways, dashed_solid left to right,
/// solid_dashed right to left.
bool crossable_left_to_right(LineKind k);
bool crossable_right_to_left(LineKind k);

struct Lanelet {
  std::int64_t id = 0;  ///< the OSM relation
  Bound left, right;
  bool crosswalk = false;                 ///< subtype crosswalk
  std::optional<double> speed_limit_mps;  ///< tag speed_limit ("30", "30 km/h", "20 mph", "8 m/s")
  bool one_way = true;
  /// Midpoints of the two bounds resampled to the same number of points (`step_m` apart at most
  /// along the longer one).
  Polyline centreline(double step_m = 1.0) const;
  /// The area between the bounds: left as it goes, right back.
  Polyline outline() const;
  /// The strip about the centreline reaching `fraction` of the way to each bound (1: outline()'s
  /// area, resampled as centreline(step_m) is).
  Polyline strip(double fraction, double step_m = 1.0) const;
  bool contains(const Point& p) const;
};

/// Whether `p` is inside the simple polygon `polygon` (even-odd rule).
bool inside(const Polyline& polygon, const Point& p);

struct StopLine {
  std::int64_t id = 0;  ///< the OSM way (type stop_line)
  Polyline points;
};

struct Map {
  std::vector<Lanelet> lanelets;
  std::vector<StopLine> stop_lines;
  /// The lanelets containing `p`.
  std::vector<const Lanelet*> at(const Point& p) const;
};

/// A map file's fault: the OSM element ("relation 12", "way 7", "node 3"; empty: the document)
/// and what is wrong.
struct Error {
  std::string element;
  std::string message;
  std::string to_string() const;  ///< "map: relation 12: member way 7 (left) is not in the file"
};

struct Loaded {
  std::optional<Map> map;  ///< set exactly when `error` is not
  std::optional<Error> error;
  explicit operator bool() const { return map.has_value(); }
};

/// Reads an OSM XML text. Never throws. Nodes give lat/lon (projected by `frame`); lanelets are
/// relations with type lanelet and one left and one right member way.
Loaded parse_osm(std::string_view xml, const LocalFrame& frame);

}  // namespace cpm::reference::map
