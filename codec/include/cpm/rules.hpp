// The standard's values and rules that more than one component applies (the generation
// service, the judge, the tracker), written once. Clauses: v2 ETSI TS 103 324 V2.1.1, v1 ETSI
// TR 103 562 V2.1.1, whose generation rules use the same values. Classes are cpm::view class
// names (PerceptionView::Class::name); v1 and v2 share "vehicle/..." and "other/...".
#pragma once
#include <cstdint>
#include <optional>
#include <string_view>

#include "cpm/view.hpp"

namespace cpm::rules {

// ------------------------------------------------- timings and thresholds --

// Times in ms (as TimestampIts counts), distances m, speeds m/s, angles deg.
inline constexpr std::int64_t kGenCpmMin_ms = 100;  // TS 103 324 Annex F: T_GenCpmMin
// Not confirmed in the TS's text: restatements of its Annex F let a roadside unit generate
// down to this interval, so an RSU between it and T_GenCpmMin is no proven violation.
inline constexpr std::int64_t kGenCpmMinRsu_ms = 50;
inline constexpr std::int64_t kGenCpmMax_ms = 1000;                 // TS 103 324 Annex F: T_GenCpmMax
inline constexpr std::int64_t kAddSensorInformation_ms = 1000;      // TS 103 324 Annex F: T_AddSensorInformation
inline constexpr std::int64_t kTypeAPeriod_ms = kGenCpmMax_ms / 2;  // TS 103 324 clause 6.1.2.3: Type-A objects
// A Type-B object is due again when it moved, changed speed or turned by more than these since
// its last inclusion (TS 103 324 clause 6.1.2.3).
inline constexpr double kPositionChange_m = 4.0;     // TS 103 324 Annex F: position change
inline constexpr double kSpeedChange_mps = 0.5;      // TS 103 324 Annex F: ground speed change
inline constexpr double kDirectionChange_deg = 4.0;  // TS 103 324 Annex F: ground velocity direction change
// Not the TS's: below this ground speed a velocity direction is noise, so its change triggers
// nothing. Here because the generation service and the judge have to agree on it.
inline constexpr double kMinSpeedForDirection_mps = 0.5;
// objectAge saturates: TR 103 562 ObjectAge (0..1500); TS 102 894-2 PerceivedObject "Value 1500 ... more than 1.5s".
inline constexpr std::int64_t kObjectAgeMax_ms = 1500;
inline constexpr int kMaxPerceptionRegions = 8;  // TS 103 324 clause 6.1.2.4: MaxPerceptionRegions
// TS 103 324 Annex F: ObjectPerceptionQualityThreshold. With ObjectInclusionConfig 1 an object
// is a candidate only above it (Artery drops objectPerceptionQuality <= 3).
inline constexpr std::int64_t kObjectPerceptionQualityThreshold = 3;
// GeoNetworking parameters of a CPM as open stacks send them (TS 103 324 clause 5.3.3 by their
// restatements): packet lifetime at most 1 s, traffic class DP2.
inline constexpr std::int64_t kPacketLifetime_ms = 1000;
inline constexpr int kTrafficClassId = 2;

// ------------------------------------------------------------ class names --

// The stems of cpm::view class names ("<stem>/<subclass>[/<sub-profile>]").
inline constexpr std::string_view kVehicle = "vehicle";  // v1 vehicle; v2 vehicleSubClass (a TrafficParticipantType)
inline constexpr std::string_view kPerson = "person";    // v1
inline constexpr std::string_view kAnimal = "animal";    // v1
inline constexpr std::string_view kVru = "vru";          // v2 vruSubClass: "vru/<profile>[/<sub-profile>]"
inline constexpr std::string_view kGroup = "group";      // v2 groupSubClass (a whole name)
inline constexpr std::string_view kOther = "other";      // both
inline constexpr std::string_view kUnknown = "unknown";  // an ObjectClass alternative the schema does not know
// v2 VRU profiles (the VruProfileAndSubprofile alternatives).
inline constexpr std::string_view kVruPedestrian = "vru/pedestrian";
inline constexpr std::string_view kVruBicyclist = "vru/bicyclistAndLightVruVehicle";
inline constexpr std::string_view kVruMotorcyclist = "vru/motorcyclist";
inline constexpr std::string_view kVruAnimal = "vru/animal";

/// `name` is `path` or lies below it ("vru/pedestrian/road-worker" is under "vru/pedestrian",
/// "vru/pedestrianX" is not).
constexpr bool is_under(std::string_view name, std::string_view path) {
  return name.substr(0, path.size()) == path && (name.size() == path.size() || name[path.size()] == '/');
}

// ------------------------------------------------------------------ rules --

/// TS 103 324 clause 6.1.2.3: Type-A objects are VRU pedestrians, bicyclists and animals, groups
/// and "other"; everything else (VRU motorcyclists, vehicles, an unknown class) is Type-B.
/// v1 (TR 103 562): persons and animals; v1's "other/..." names are those of v2's other class
/// and count as Type-A too. The rule goes by the class container the sender chose: a v2
/// "vehicle/pedestrian" (a TrafficParticipantType in the vehicle container) is Type-B.
bool type_a(std::string_view view_class_name);

/// The class that counts for the rules: the most confident one (the first of equals; an
/// unavailable confidence counts as 0). nullptr for an unclassified object.
const PerceptionView::Class* most_confident_class(const PerceptionView::Object& o);
/// type_a() of the most confident class; an unclassified object is Type-B.
bool type_a(const PerceptionView::Object& o);

/// What kind of road user a class names, for a motion model or a filter per kind (the
/// tracker's question, not the standard's): motorised two-wheelers are vehicles, and a v2
/// TrafficParticipantType in the vehicle container names the road user it says, so
/// "vehicle/pedestrian" is a pedestrian here although type_a() calls it Type-B.
enum class RoadUserKind { vehicle, pedestrian, cyclist, animal, other };
std::string_view to_string(RoadUserKind k);

/// pedestrian: "vru/pedestrian...", "person/pedestrian", v2 "vehicle/pedestrian";
/// cyclist: "vru/bicyclistAndLightVruVehicle...", "person/cyclist", v2 "vehicle/cyclist",
///          "vehicle/lightVruVehicle";
/// animal: "animal/...", "vru/animal...", v2 "vehicle/animal";
/// vehicle: every other "vehicle/..." (mopeds and motorcycles too: vehicle dynamics), and
///          "vru/motorcyclist...";
/// other: anything else with a class ("other/...", "group", the other "person/..." and "vru/...",
///        v2 "vehicle/roadSideUnit").
/// nullopt for "unknown" and "" (no class to sort the object by).
std::optional<RoadUserKind> road_user_kind(std::string_view view_class_name);

}  // namespace cpm::rules
