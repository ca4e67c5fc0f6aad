// Areas a CPM describes (v2 perception region shapes, v1 free space addendum areas) in the
// station's object frame, and whether a point lies surely inside or outside one: the judge
// compares them with the message's objects (CPMn-FMT-015).
#pragma once
#include <optional>
#include <utility>
#include <vector>

#include "cpm/codec.hpp"

namespace cpm::conform {

struct Area {
  enum class Kind { circle, ellipse, rectangle, polygon } kind = Kind::circle;
  double cx = 0, cy = 0;  ///< centre, m, relative to the reference position
  double a = 0, b = 0;    ///< semi-axes (a along `axis_deg`), m; a circle's radius twice
  /// From the frame's x axis to the a axis, counter-clockwise; nullopt: not known in this frame
  /// (then only the circles inscribed in and around the area are used).
  std::optional<double> axis_deg;
  std::vector<std::pair<double, double>> points;  ///< polygon corners, m
};

/// The point is inside the area by at least `margin_m`.
bool surely_inside(const Area& area, double x, double y, double margin_m);
/// The point is outside the area by more than `margin_m`.
bool surely_outside(const Area& area, double x, double y, double margin_m);

/// A v2 shape (radial shapes: nullopt, they are relative to a sensor). Wgs84 orientations are
/// taken into the East/North frame.
std::optional<Area> area_of(const v2::Shape& shape);
/// A v1 free space area; `east_north`: the station's frame is East/North (a roadside unit), so
/// its WGS84 orientations can be used.
std::optional<Area> area_of(const v1::FreeSpaceArea& area, bool east_north);

}  // namespace cpm::conform
