#include "cpm/reference/multi_class.hpp"

#include <stdexcept>
#include <string>

namespace cpm::reference {

std::string_view to_string(RoadUserClass c) {
  switch (c) {
    case RoadUserClass::vehicle: return "vehicle";
    case RoadUserClass::pedestrian: return "pedestrian";
    case RoadUserClass::cyclist: return "cyclist";
    case RoadUserClass::animal: return "animal";
    case RoadUserClass::other: return "other";
  }
  return "other";
}

std::optional<RoadUserClass> road_user_class(std::string_view name) {
  auto is = [&](std::string_view p) { return name == p || (name.substr(0, p.size()) == p && name[p.size()] == '/'); };
  if (name.empty() || name == "unknown") return std::nullopt;
  // v2 "vehicle/<TrafficParticipantType>" also names road users that are not vehicles.
  if (is("vehicle/pedestrian") || is("vru/pedestrian") || is("person/pedestrian")) return RoadUserClass::pedestrian;
  if (is("vehicle/cyclist") || is("vehicle/lightVruVehicle") || is("vru/bicyclistAndLightVruVehicle") ||
      is("person/cyclist"))
    return RoadUserClass::cyclist;
  if (is("vehicle/animal") || is("vru/animal") || is("animal")) return RoadUserClass::animal;
  if (is("vehicle/roadSideUnit")) return RoadUserClass::other;
  if (is("vehicle") || is("vru/motorcyclist")) return RoadUserClass::vehicle;  // motorised two-wheelers too
  return RoadUserClass::other;
}

MultiClassTracker::MultiClassTracker(const std::map<RoadUserClass, GmPhdParameters>& classes) {
  if (classes.empty()) throw std::invalid_argument("MultiClassTracker: no class to track");
  for (const auto& [c, p] : classes) filters_.emplace(c, GmPhdFilter(p));
}

std::vector<ClassifiedEstimate> MultiClassTracker::step(std::span<const ClassifiedMeasurement> z) {
  std::map<RoadUserClass, std::vector<Measurement>> split;
  for (const auto& [c, f] : filters_) split[c];
  for (const auto& m : z) {
    auto it = split.find(m.cls);
    if (it == split.end())
      throw std::invalid_argument("MultiClassTracker: no filter for class " + std::string(to_string(m.cls)));
    it->second.push_back(m.z);
  }
  std::vector<ClassifiedEstimate> out;
  for (auto& [c, f] : filters_)
    for (const auto& e : f.step(split[c])) out.push_back({c, e});
  return out;
}

const GmPhdFilter& MultiClassTracker::filter(RoadUserClass c) const {
  auto it = filters_.find(c);
  if (it == filters_.end()) throw std::out_of_range("MultiClassTracker: no filter for class " + std::string(to_string(c)));
  return it->second;
}

}  // namespace cpm::reference
