#include "areas.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <tuple>
#include <type_traits>

#include "cpm/de.hpp"

namespace cpm::conform {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

// A point in the area's own axes (u along a, v along b).
std::pair<double, double> local(const Area& ar, double x, double y) {
  double dx = x - ar.cx, dy = y - ar.cy, t = *ar.axis_deg * kDeg;
  return {dx * std::cos(t) + dy * std::sin(t), -dx * std::sin(t) + dy * std::cos(t)};
}

double edge_distance(const Area& ar, double x, double y) {
  double best = INFINITY;
  for (std::size_t i = 0; i < ar.points.size(); ++i) {
    auto [x1, y1] = ar.points[i];
    auto [x2, y2] = ar.points[(i + 1) % ar.points.size()];
    double dx = x2 - x1, dy = y2 - y1, len2 = dx * dx + dy * dy;
    double t = len2 > 0 ? std::clamp(((x - x1) * dx + (y - y1) * dy) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, std::hypot(x - x1 - t * dx, y - y1 - t * dy));
  }
  return best;
}

bool in_polygon(const Area& ar, double x, double y) {
  bool in = false;
  for (std::size_t i = 0, j = ar.points.size() - 1; i < ar.points.size(); j = i++) {
    auto [xi, yi] = ar.points[i];
    auto [xj, yj] = ar.points[j];
    if ((yi > y) != (yj > y) && x < (xj - xi) * (y - yi) / (yj - yi) + xi) in = !in;
  }
  return in;
}

// Wgs84 angle (from North, clockwise) to the East/North frame's counter-clockwise angle from East.
double from_north(std::int64_t code) { return 90.0 - static_cast<double>(code) * de::v2::kAngle.unit; }

}  // namespace

bool surely_inside(const Area& ar, double x, double y, double m) {
  if (ar.kind == Area::Kind::polygon)
    return ar.points.size() >= 3 && in_polygon(ar, x, y) && edge_distance(ar, x, y) >= m;
  const double r_in = std::min(ar.a, ar.b);
  if (ar.kind == Area::Kind::circle || !ar.axis_deg) return std::hypot(x - ar.cx, y - ar.cy) <= r_in - m;
  auto [u, v] = local(ar, x, y);
  if (ar.a <= m || ar.b <= m) return false;
  if (ar.kind == Area::Kind::rectangle) return std::abs(u) <= ar.a - m && std::abs(v) <= ar.b - m;
  return std::pow(u / (ar.a - m), 2) + std::pow(v / (ar.b - m), 2) <= 1;
}

bool surely_outside(const Area& ar, double x, double y, double m) {
  if (ar.kind == Area::Kind::polygon)
    return ar.points.size() >= 3 && !in_polygon(ar, x, y) && edge_distance(ar, x, y) > m;
  const double r_out = ar.kind == Area::Kind::rectangle ? std::hypot(ar.a, ar.b) : std::max(ar.a, ar.b);
  if (ar.kind == Area::Kind::circle || !ar.axis_deg) return std::hypot(x - ar.cx, y - ar.cy) > r_out + m;
  auto [u, v] = local(ar, x, y);
  if (ar.kind == Area::Kind::rectangle) return std::abs(u) > ar.a + m || std::abs(v) > ar.b + m;
  return std::pow(u / (ar.a + m), 2) + std::pow(v / (ar.b + m), 2) > 1;
}

std::optional<Area> area_of(const v2::Shape& shape) {
  const auto& coord = de::v2::kCoordinate;
  const auto& len = de::v2::kStandardLength12b;
  auto point = [&](const std::optional<v2::CartesianPosition3d>& p) {
    return p ? std::pair{coord.si_of(p->xCoordinate), coord.si_of(p->yCoordinate)} : std::pair{0.0, 0.0};
  };
  auto axis = [&](const std::optional<std::int64_t>& o) -> std::optional<double> {
    if (o && de::v2::kAngle.regular(*o)) return from_north(*o);
    return std::nullopt;
  };
  auto oriented = [&](Area::Kind kind, const std::optional<v2::CartesianPosition3d>& centre, std::int64_t a,
                      std::int64_t b, const std::optional<std::int64_t>& orientation) {
    Area ar;
    ar.kind = kind;
    std::tie(ar.cx, ar.cy) = point(centre);
    ar.a = len.si_of(a), ar.b = len.si_of(b);
    ar.axis_deg = axis(orientation);
    return ar;
  };
  return std::visit(
      [&](const auto& s) -> std::optional<Area> {
        using S = std::decay_t<decltype(s)>;
        Area ar;
        if constexpr (std::is_same_v<S, v2::CircularShape>) {
          std::tie(ar.cx, ar.cy) = point(s.shapeReferencePoint);
          ar.a = ar.b = len.si_of(s.radius);
          return ar;
        } else if constexpr (std::is_same_v<S, v2::EllipticalShape>) {
          return oriented(Area::Kind::ellipse, s.shapeReferencePoint, s.semiMajorAxisLength, s.semiMinorAxisLength,
                          s.orientation);
        } else if constexpr (std::is_same_v<S, v2::RectangularShape>) {
          return oriented(Area::Kind::rectangle, s.centerPoint, s.semiLength, s.semiBreadth, s.orientation);
        } else if constexpr (std::is_same_v<S, v2::PolygonalShape>) {
          ar.kind = Area::Kind::polygon;
          auto [rx, ry] = point(s.shapeReferencePoint);
          for (auto& p : s.polygon)
            ar.points.emplace_back(rx + coord.si_of(p.xCoordinate), ry + coord.si_of(p.yCoordinate));
          return ar;
        } else {
          return std::nullopt;  // radial shapes (sensor-relative), unknown alternatives
        }
      },
      shape);
}

namespace {

std::optional<std::pair<double, double>> offset(const v1::OffsetPoint& p) {
  return std::visit(
      [](const auto& xy) -> std::optional<std::pair<double, double>> {
        if constexpr (requires {
                        xy.x;
                        xy.y;
                      })
          return std::pair{de::v1::kNodeOffset.si_of(xy.x), de::v1::kNodeOffset.si_of(xy.y)};
        else
          return std::nullopt;  // latitude / longitude, regional
      },
      p.nodeOffsetPointxy);
}

}  // namespace

std::optional<Area> area_of(const v1::FreeSpaceArea& area, bool east_north) {
  auto centre = [&](const std::optional<v1::OffsetPoint>& p, Area& ar) {
    if (!p) return true;
    auto o = offset(*p);
    if (!o) return false;
    std::tie(ar.cx, ar.cy) = *o;
    return true;
  };
  auto axis = [&](std::int64_t code) -> std::optional<double> {
    if (east_north && de::v1::kAngle.regular(code)) return 90.0 - static_cast<double>(code) * de::v1::kAngle.unit;
    return std::nullopt;
  };
  const auto& semi = de::v1::kSemiRangeLength;
  return std::visit(
      [&](const auto& s) -> std::optional<Area> {
        using S = std::decay_t<decltype(s)>;
        Area ar;
        if constexpr (std::is_same_v<S, v1::AreaCircular>) {
          if (!centre(s.nodeCenterPoint, ar)) return std::nullopt;
          ar.a = ar.b = de::v1::kRadius.si_of(s.radius);
          return ar;
        } else if constexpr (std::is_same_v<S, v1::AreaEllipse> || std::is_same_v<S, v1::AreaRectangle>) {
          ar.kind = std::is_same_v<S, v1::AreaEllipse> ? Area::Kind::ellipse : Area::Kind::rectangle;
          if (!centre(s.nodeCenterPoint, ar)) return std::nullopt;
          ar.a = semi.si_of(s.semiMajorRangeLength), ar.b = semi.si_of(s.semiMinorRangeLength);
          ar.axis_deg = axis(s.semiMajorRangeOrientation);
          return ar;
        } else if constexpr (std::is_same_v<S, v1::AreaPolygon>) {
          ar.kind = Area::Kind::polygon;
          for (auto& p : s.polyPointList) {
            auto o = offset(p);
            if (!o) return std::nullopt;
            ar.points.push_back(*o);
          }
          return ar;
        } else {
          return std::nullopt;
        }
      },
      area);
}

}  // namespace cpm::conform
