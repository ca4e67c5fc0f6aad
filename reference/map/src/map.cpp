#include "cpm/reference/map.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <pugixml.hpp>

namespace cpm::reference::map {

std::string_view to_string(LineKind k) {
  switch (k) {
    case LineKind::solid: return "solid";
    case LineKind::dashed: return "dashed";
    case LineKind::solid_solid: return "solid_solid";
    case LineKind::dashed_solid: return "dashed_solid";
    case LineKind::solid_dashed: return "solid_dashed";
    case LineKind::curbstone: return "curbstone";
    case LineKind::road_border: return "road_border";
    case LineKind::virtual_line: return "virtual";
  }
  return "solid";
}

bool crossable_left_to_right(LineKind k) { return k == LineKind::dashed || k == LineKind::dashed_solid; }
bool crossable_right_to_left(LineKind k) { return k == LineKind::dashed || k == LineKind::solid_dashed; }

std::string Error::to_string() const { return "map: " + (element.empty() ? "" : element + ": ") + message; }

namespace {

double length(const Polyline& p) {
  double l = 0;
  for (std::size_t i = 1; i < p.size(); ++i) l += (p[i] - p[i - 1]).norm();
  return l;
}

/// The point at arc length s along p.
Point along(const Polyline& p, double s) {
  for (std::size_t i = 1; i < p.size(); ++i) {
    const double d = (p[i] - p[i - 1]).norm();
    if (s <= d || i + 1 == p.size()) return d > 0 ? Point(p[i - 1] + (p[i] - p[i - 1]) * std::min(1.0, s / d)) : p[i];
    s -= d;
  }
  return p.back();
}

bool tag(const pugi::xml_node& n, const char* key, std::string& value) {
  for (auto t : n.children("tag"))
    if (std::string_view(t.attribute("k").as_string()) == key) {
      value = t.attribute("v").as_string();
      return true;
    }
  return false;
}

std::optional<LineKind> line_kind(const std::string& type, const std::string& subtype) {
  if (type == "line_thin" || type == "line_thick") {
    if (subtype == "solid") return LineKind::solid;
    if (subtype == "dashed") return LineKind::dashed;
    if (subtype == "solid_solid") return LineKind::solid_solid;
    if (subtype == "dashed_solid") return LineKind::dashed_solid;
    if (subtype == "solid_dashed") return LineKind::solid_dashed;
    return std::nullopt;
  }
  if (type == "curbstone") return LineKind::curbstone;
  if (type == "road_border") return LineKind::road_border;
  if (type == "virtual") return LineKind::virtual_line;
  return std::nullopt;
}

/// "30" (km/h, Lanelet2's default unit), "30 km/h", "30kmh", "20 mph", "8 m/s", "8 mps".
std::optional<double> speed(const std::string& text) {
  double v = 0;
  const char* b = text.data();
  const char* e = b + text.size();
  while (b < e && *b == ' ') ++b;
  auto [p, ec] = std::from_chars(b, e, v);
  if (ec != std::errc() || !(v >= 0) || !std::isfinite(v)) return std::nullopt;
  std::string unit(p, e);
  unit.erase(std::remove(unit.begin(), unit.end(), ' '), unit.end());
  if (unit.empty() || unit == "km/h" || unit == "kmh" || unit == "kph") return v / 3.6;
  if (unit == "mph") return v * 0.44704;
  if (unit == "m/s" || unit == "mps") return v;
  return std::nullopt;
}

}  // namespace

Polyline Lanelet::centreline(double step_m) const {
  const double ll = length(left.points), lr = length(right.points);
  const int n = std::max(2, static_cast<int>(std::ceil(std::max(ll, lr) / std::max(step_m, 1e-3))) + 1);
  Polyline out;
  for (int i = 0; i < n; ++i) {
    const double f = static_cast<double>(i) / (n - 1);
    out.push_back(0.5 * (along(left.points, f * ll) + along(right.points, f * lr)));
  }
  return out;
}

Polyline Lanelet::strip(double fraction, double step_m) const {
  const double ll = length(left.points), lr = length(right.points);
  const int n = std::max(2, static_cast<int>(std::ceil(std::max(ll, lr) / std::max(step_m, 1e-3))) + 1);
  Polyline l, r;
  for (int i = 0; i < n; ++i) {
    const double f = static_cast<double>(i) / (n - 1);
    const Point a = along(left.points, f * ll), b = along(right.points, f * lr), c = 0.5 * (a + b);
    l.push_back(c + fraction * (a - c));
    r.push_back(c + fraction * (b - c));
  }
  l.insert(l.end(), r.rbegin(), r.rend());
  return l;
}

Polyline Lanelet::outline() const {
  Polyline out = left.points;
  out.insert(out.end(), right.points.rbegin(), right.points.rend());
  return out;
}

bool inside(const Polyline& poly, const Point& p) {
  bool in = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++)
    if ((poly[i].y() > p.y()) != (poly[j].y() > p.y()) &&
        p.x() < (poly[j].x() - poly[i].x()) * (p.y() - poly[i].y()) / (poly[j].y() - poly[i].y()) + poly[i].x())
      in = !in;
  return in;
}

bool Lanelet::contains(const Point& p) const { return inside(outline(), p); }

std::vector<const Lanelet*> Map::at(const Point& p) const {
  std::vector<const Lanelet*> out;
  for (const auto& l : lanelets)
    if (l.contains(p)) out.push_back(&l);
  return out;
}

Loaded parse_osm(std::string_view xml, const LocalFrame& frame) {
  Loaded out;
  auto fail = [&](std::string element, std::string message) {
    out.map.reset();
    out.error = Error{std::move(element), std::move(message)};
    return out;
  };
  pugi::xml_document doc;
  const auto r = doc.load_buffer(xml.data(), xml.size());
  if (!r) return fail("", std::string("not XML: ") + r.description() + " at byte " + std::to_string(r.offset));
  const auto osm = doc.child("osm");
  if (!osm) return fail("", "no <osm> element");

  std::map<std::int64_t, Point> nodes;
  for (auto n : osm.children("node")) {
    const auto id = n.attribute("id").as_llong(0);
    const std::string where = "node " + std::to_string(id);
    if (!n.attribute("lat") || !n.attribute("lon")) return fail(where, "no lat or lon");
    const double lat = n.attribute("lat").as_double(), lon = n.attribute("lon").as_double();
    if (!(std::abs(lat) <= 90) || !(std::abs(lon) <= 180)) return fail(where, "lat/lon out of range");
    if (!nodes.emplace(id, frame.to_local(lat, lon).xy).second) return fail(where, "appears twice");
  }

  struct Way {
    Polyline points;
    std::string type, subtype;
  };
  std::map<std::int64_t, Way> ways;
  out.map.emplace();
  for (auto w : osm.children("way")) {
    const auto id = w.attribute("id").as_llong(0);
    const std::string where = "way " + std::to_string(id);
    Way way;
    for (auto nd : w.children("nd")) {
      const auto ref = nd.attribute("ref").as_llong(0);
      auto it = nodes.find(ref);
      if (it == nodes.end()) return fail(where, "node " + std::to_string(ref) + " is not in the file");
      way.points.push_back(it->second);
    }
    if (way.points.size() < 2) return fail(where, "fewer than 2 nodes");
    tag(w, "type", way.type);
    tag(w, "subtype", way.subtype);
    if (way.type == "stop_line") out.map->stop_lines.push_back({id, way.points});
    if (!ways.emplace(id, std::move(way)).second) return fail(where, "appears twice");
  }

  for (auto rel : osm.children("relation")) {
    std::string type;
    if (!tag(rel, "type", type) || type != "lanelet") continue;
    const auto id = rel.attribute("id").as_llong(0);
    const std::string where = "relation " + std::to_string(id);
    Lanelet l;
    l.id = id;
    int lefts = 0, rights = 0;
    for (auto m : rel.children("member")) {
      const std::string role = m.attribute("role").as_string();
      if (role != "left" && role != "right") continue;
      const auto ref = m.attribute("ref").as_llong(0);
      if (std::string_view(m.attribute("type").as_string()) != "way")
        return fail(where, "member " + std::to_string(ref) + " (" + role + ") is not a way");
      auto it = ways.find(ref);
      if (it == ways.end())
        return fail(where, "member way " + std::to_string(ref) + " (" + role + ") is not in the file");
      const auto kind = line_kind(it->second.type, it->second.subtype);
      if (!kind)
        return fail("way " + std::to_string(ref),
                    "unknown lane boundary type \"" + it->second.type + "\" / \"" + it->second.subtype + "\"");
      Bound& b = role == "left" ? l.left : l.right;
      b = {ref, it->second.points, *kind};
      ++(role == "left" ? lefts : rights);
    }
    if (lefts != 1 || rights != 1) return fail(where, "needs exactly one left and one right way");
    std::string value;
    if (tag(rel, "subtype", value)) l.crosswalk = value == "crosswalk";
    if (tag(rel, "speed_limit", value)) {
      l.speed_limit_mps = speed(value);
      if (!l.speed_limit_mps) return fail(where, "speed_limit \"" + value + "\" is not a speed");
    }
    if (tag(rel, "one_way", value)) l.one_way = value != "no";
    out.map->lanelets.push_back(std::move(l));
  }
  return out;
}

}  // namespace cpm::reference::map
