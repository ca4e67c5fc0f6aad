#include "cpm/rules.hpp"

namespace cpm::rules {

bool type_a(std::string_view n) {
  if (is_under(n, kVruMotorcyclist)) return false;
  return is_under(n, kVru) || is_under(n, kGroup) || is_under(n, kOther) || is_under(n, kPerson) ||
         is_under(n, kAnimal);
}

const PerceptionView::Class* most_confident_class(const PerceptionView::Object& o) {
  const PerceptionView::Class* best = nullptr;
  for (const auto& c : o.classes)
    if (!best || c.confidence.value_or(0) > best->confidence.value_or(0)) best = &c;
  return best;
}

bool type_a(const PerceptionView::Object& o) {
  const auto* c = most_confident_class(o);
  return c && type_a(c->name);
}

std::string_view to_string(RoadUserKind k) {
  switch (k) {
    case RoadUserKind::vehicle: return "vehicle";
    case RoadUserKind::pedestrian: return "pedestrian";
    case RoadUserKind::cyclist: return "cyclist";
    case RoadUserKind::animal: return "animal";
    case RoadUserKind::other: return "other";
  }
  return "other";
}

std::optional<RoadUserKind> road_user_kind(std::string_view n) {
  if (n.empty() || n == kUnknown) return std::nullopt;
  auto is = [&](std::string_view p) { return is_under(n, p); };
  // v2 "vehicle/<TrafficParticipantType>" also names road users that are not vehicles.
  if (is("vehicle/pedestrian") || is(kVruPedestrian) || is("person/pedestrian")) return RoadUserKind::pedestrian;
  if (is("vehicle/cyclist") || is("vehicle/lightVruVehicle") || is(kVruBicyclist) || is("person/cyclist"))
    return RoadUserKind::cyclist;
  if (is("vehicle/animal") || is(kVruAnimal) || is(kAnimal)) return RoadUserKind::animal;
  if (is("vehicle/roadSideUnit")) return RoadUserKind::other;
  if (is(kVehicle) || is(kVruMotorcyclist)) return RoadUserKind::vehicle;  // motorised two-wheelers too
  return RoadUserKind::other;
}

}  // namespace cpm::rules
