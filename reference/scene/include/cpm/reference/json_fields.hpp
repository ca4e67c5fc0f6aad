// Reading the members of a JSON file a user wrote, every fault naming its member
// ("road_users[2].trajectory.waypoints[0].speed_mps"): the scene's scenario file and the CAV
// scenario file (reference/scenario) read theirs with these. Include only where nlohmann_json is
// linked.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>

#include "cpm/diagnostic.hpp"
#include "cpm/reference/scene.hpp"

namespace cpm::reference::json_fields {

using nlohmann::json;

/// Parses the document into `out`; on failure the fault, "not JSON: syntax error while parsing
/// ..." (nlohmann's message without its "[json.exception...]" prefix).
inline std::optional<std::string> parse_document(std::string_view text, json& out) {
  try {
    out = json::parse(text.begin(), text.end());
    return std::nullopt;
  } catch (const json::parse_error& e) {
    std::string what = e.what();
    if (auto pos = what.find("] "); pos != std::string::npos) what = what.substr(pos + 2);
    return "not JSON: " + what;
  }
}

/// Thrown by the readers below; the parser turns it into its own error.
struct Fault {
  std::string path, message;
};

[[noreturn]] inline void fail(const std::string& path, const std::string& message) { throw Fault{path, message}; }

/// The members an object may have: any other is a fault (a misspelt member would otherwise be
/// silently ignored).
inline void only(const json& j, const std::string& path, std::initializer_list<std::string_view> names) {
  if (!j.is_object()) fail(path, "must be an object");
  for (auto& [k, v] : j.items())
    if (std::find(names.begin(), names.end(), k) == names.end()) fail(path_member(path, k), "unknown member");
}

inline const json& member(const json& j, const std::string& path, const char* name) {
  auto it = j.find(name);
  if (it == j.end()) fail(path_member(path, name), "missing");
  return *it;
}

inline std::string shortest(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

/// A finite number in [min, max] ((min, max] when `min_open`).
inline double number(const json& j, const std::string& path, double min, double max, bool min_open = false) {
  if (!j.is_number()) fail(path, "must be a number");
  const double v = j.get<double>();
  if (!std::isfinite(v) || v < min || v > max || (min_open && v == min))
    fail(path, "must be " + std::string(min_open ? "> " : ">= ") + shortest(min) + " and <= " + shortest(max));
  return v;
}

/// [x, y] in metres, each within 100 km.
inline scene::Vec2 point(const json& j, const std::string& path) {
  if (!j.is_array() || j.size() != 2) fail(path, "must be [x, y] in metres");
  return {number(j[0], path_element(path, 0), -1e5, 1e5), number(j[1], path_element(path, 1), -1e5, 1e5)};
}

inline std::string text(const json& j, const std::string& path) {
  if (!j.is_string() || j.get<std::string>().empty()) fail(path, "must be a non-empty string");
  return j.get<std::string>();
}

}  // namespace cpm::reference::json_fields
