#include "cpm/reference/scenario/definition.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "cpm/reference/json_fields.hpp"

namespace cpm::reference::scenario {

std::string Error::to_string() const { return "scenario: " + (path.empty() ? "(document)" : path) + ": " + message; }

namespace {

using nlohmann::json;

using namespace json_fields;

double optional_number(const json& j, const std::string& path, const char* name, double fallback, double min,
                       double max) {
  return j.contains(name) ? number(j[name], path_member(path, name), min, max) : fallback;
}

scene::Vec2 point(const json& j, const std::string& path) {
  if (!j.is_array() || j.size() != 2) fail(path, "must be [x, y] in metres");
  return {number(j[0], path_element(path, 0), -1e5, 1e5), number(j[1], path_element(path, 1), -1e5, 1e5)};
}

std::string text(const json& j, const std::string& path) {
  if (!j.is_string() || j.get<std::string>().empty()) fail(path, "must be a non-empty string");
  return j.get<std::string>();
}

Cav cav(const json& j, const Definition& d) {
  const std::string p = "cav";
  only(j, p, {"start", "route", "goal_m", "manual_road_user", "size_m", "v2x", "localisation"});
  Cav c;
  if (j.contains("manual_road_user")) {
    c.manual_road_user = text(j["manual_road_user"], "cav.manual_road_user");
    const auto& users = d.scene.road_users;
    auto it = std::find_if(users.begin(), users.end(), [&](const auto& u) { return u.name == c.manual_road_user; });
    if (it == users.end())
      fail("cav.manual_road_user", "no road user of the scene is named \"" + c.manual_road_user + "\"");
    if (it->kind != scene::Kind::car) fail("cav.manual_road_user", "\"" + c.manual_road_user + "\" is not a car");
    if (j.contains("start") || j.contains("route") || j.contains("goal_m"))
      fail(p, "a CAV driven by hand (manual_road_user) has no start, route or goal_m");
    c.length_m = it->length_m, c.width_m = it->width_m;
  } else {
    const json& s = member(j, p, "start");
    only(s, "cav.start", {"position_m", "heading_deg", "speed_mps"});
    c.start_m = point(member(s, "cav.start", "position_m"), "cav.start.position_m");
    c.heading_deg = optional_number(s, "cav.start", "heading_deg", 0, -360, 360);
    c.speed_mps = optional_number(s, "cav.start", "speed_mps", 0, 0, 40);
    const json& r = member(j, p, "route");
    if (!r.is_array() || r.empty()) fail("cav.route", "must be a list of lanelet ids (OSM relations)");
    for (std::size_t i = 0; i < r.size(); ++i) {
      const std::string pi = path_element("cav.route", i);
      if (!r[i].is_number_integer()) fail(pi, "must be a lanelet id");
      const auto id = r[i].get<std::int64_t>();
      const auto& ls = d.map.lanelets;
      auto it = std::find_if(ls.begin(), ls.end(), [&](const auto& l) { return l.id == id; });
      if (it == ls.end()) fail(pi, "lanelet " + std::to_string(id) + " is not in the map");
      if (it->crosswalk) fail(pi, "lanelet " + std::to_string(id) + " is a crosswalk");
      c.route.push_back(id);
    }
    c.goal_m = point(member(j, p, "goal_m"), "cav.goal_m");
  }
  if (j.contains("size_m")) {
    if (!c.manual_road_user.empty()) fail("cav.size_m", "a CAV driven by hand has its road user's size");
    const json& z = j["size_m"];
    if (!z.is_array() || z.size() != 2) fail("cav.size_m", "must be [length, width] in metres");
    c.length_m = number(z[0], "cav.size_m[0]", 1, 20);
    c.width_m = number(z[1], "cav.size_m[1]", 0.5, 4);
  }
  if (j.contains("v2x")) {
    const json& v = j["v2x"];
    only(v, "cav.v2x", {"enabled", "latency_s", "loss_probability"});
    if (v.contains("enabled")) {
      if (!v["enabled"].is_boolean()) fail("cav.v2x.enabled", "must be true or false");
      c.v2x.enabled = v["enabled"].get<bool>();
    }
    c.v2x.latency_s = optional_number(v, "cav.v2x", "latency_s", c.v2x.latency_s, 0, 10);
    c.v2x.loss_probability = optional_number(v, "cav.v2x", "loss_probability", 0, 0, 1);
  }
  if (j.contains("localisation")) {
    const json& l = j["localisation"];
    const std::string pl = "cav.localisation";
    only(
        l, pl,
        {"sigma_corrected_m", "sigma_heading_deg", "random_walk_m_per_sqrt_s", "correction_period_s", "corrections_s"});
    auto& o = c.localisation;
    o.sigma_corrected_m = optional_number(l, pl, "sigma_corrected_m", o.sigma_corrected_m, 0, 100);
    o.sigma_heading_deg = optional_number(l, pl, "sigma_heading_deg", o.sigma_heading_deg, 0, 90);
    o.random_walk_m_per_sqrt_s = optional_number(l, pl, "random_walk_m_per_sqrt_s", o.random_walk_m_per_sqrt_s, 0, 100);
    o.correction_period_s = optional_number(l, pl, "correction_period_s", o.correction_period_s, 0, 86400);
    if (l.contains("corrections_s")) {
      const json& t = l["corrections_s"];
      if (!t.is_array()) fail("cav.localisation.corrections_s", "must be a list of times in seconds");
      for (std::size_t i = 0; i < t.size(); ++i)
        o.corrections_s.push_back(number(t[i], path_element("cav.localisation.corrections_s", i), 0, 86400));
    }
  }
  return c;
}

}  // namespace

Parsed parse(std::string_view json_text,
             const std::function<std::optional<std::string>(const std::string&)>& read_map) {
  Parsed out;
  json j;
  if (auto fault = json_fields::parse_document(json_text, j)) {
    out.error = Error{"", *fault};
    return out;
  }
  try {
    only(j, "", {"name", "summary", "origin_deg", "cpm_version", "scene", "map", "cav"});
    Definition d;
    d.name = text(member(j, "", "name"), "name");
    if (j.contains("summary")) d.summary = text(j["summary"], "summary");
    if (j.contains("origin_deg")) {
      const json& o = j["origin_deg"];
      if (!o.is_array() || o.size() != 2) fail("origin_deg", "must be [latitude, longitude] in degrees");
      d.origin_latitude_deg = number(o[0], "origin_deg[0]", -89, 89);
      d.origin_longitude_deg = number(o[1], "origin_deg[1]", -180, 180);
    }
    if (j.contains("cpm_version")) {
      if (!j["cpm_version"].is_number_integer() || (j["cpm_version"] != 1 && j["cpm_version"] != 2))
        fail("cpm_version", "must be 1 or 2");
      d.cpm_version = j["cpm_version"].get<int>();
    }
    // The scene is reference/scene's format: its parser, its faults under "scene.".
    const json& sc = member(j, "", "scene");
    auto scene = scene::parse(sc.dump());
    if (!scene) fail(path_member("scene", scene.error->path), scene.error->message);
    d.scene = std::move(*scene.scenario);
    d.map_file = text(member(j, "", "map"), "map");
    const auto osm = read_map(d.map_file);
    if (!osm) fail("map", "cannot read \"" + d.map_file + "\"");
    auto m = map::parse_osm(*osm, LocalFrame(d.origin_latitude_deg, d.origin_longitude_deg));
    if (!m) fail("map", d.map_file + ": " + m.error->to_string());
    d.map = std::move(*m.map);
    d.cav = cav(member(j, "", "cav"), d);
    out.definition = std::move(d);
  } catch (const Fault& f) {
    out.error = Error{f.path, f.message};
  }
  return out;
}

namespace {

std::optional<std::string> read_file(const std::filesystem::path& p) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(p, ec)) return std::nullopt;
  std::ifstream f(p, std::ios::binary);
  if (!f) return std::nullopt;
  std::ostringstream ss;
  ss << f.rdbuf();
  if (!f && !f.eof()) return std::nullopt;
  return ss.str();
}

}  // namespace

Parsed load(const std::string& path) {
  const std::filesystem::path file(path);
  const auto text = read_file(file);
  if (!text) {
    Parsed out;
    out.error = Error{"", "cannot read the file"};
    return out;
  }
  const auto dir = file.parent_path();
  return parse(*text, [&](const std::string& name) {
    const std::filesystem::path m(name);
    return read_file(m.is_absolute() ? m : dir / m);
  });
}

std::vector<Bundled> bundled(const std::string& directory) {
  std::vector<Bundled> out;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(directory, ec))
    if (e.path().extension() == ".json") {
      const auto text = read_file(e.path());
      if (!text) continue;
      const json j = json::parse(*text, nullptr, false);
      if (j.is_discarded() || !j.is_object()) continue;
      out.push_back({e.path().stem().string(), j.value("summary", std::string())});
    }
  std::sort(out.begin(), out.end(), [](const Bundled& a, const Bundled& b) { return a.name < b.name; });
  return out;
}

}  // namespace cpm::reference::scenario
