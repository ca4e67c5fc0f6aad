#include "facts.hpp"

#include <cmath>
#include <functional>
#include <numbers>

#include "cpm/de.hpp"
#include "cpm/rules.hpp"
#include "cpm/view.hpp"

namespace cpm::conform {
namespace {

// `own_speed_mps`: a v1 vehicle's speed, whose velocity its objects' xSpeed / ySpeed are relative
// to (TR 103 562: "relative speed ... from the ITS-S's reference point"); nullopt otherwise.
void add_view(MessageFacts& f, const PerceptionView& v, bool rotate_by_heading, bool relative_velocity,
              std::optional<double> own_speed_mps) {
  f.latitude_deg = v.reference_position.latitude_deg;
  f.longitude_deg = v.reference_position.longitude_deg;
  // v1 vehicle frame (x forward, y left) to East/North: heading is clockwise from North.
  double c = 1, s = 0;
  bool can_place = true;
  if (rotate_by_heading) {
    if (v.heading_deg) {
      double h = v.heading_deg->value * std::numbers::pi / 180;
      c = std::sin(h), s = std::cos(h);  // forward axis = (sin h, cos h)
    } else {
      can_place = false;
    }
  }
  auto rot = [&](double x, double y) { return std::pair{x * c - y * s, x * s + y * c}; };
  // The sender's ground velocity, East / North, along its heading.
  const bool can_move = can_place && (!relative_velocity || own_speed_mps);
  const double own_e = relative_velocity && own_speed_mps ? *own_speed_mps * c : 0.0;
  const double own_n = relative_velocity && own_speed_mps ? *own_speed_mps * s : 0.0;
  for (auto& o : v.objects) {
    ObjectFacts of;
    if (o.id) of.id = *o.id;
    if (o.x_m && o.y_m && !o.x_m->value_out_of_range && !o.y_m->value_out_of_range)
      of.x_m = o.x_m->value, of.y_m = o.y_m->value;
    if (can_place && o.x_m && o.y_m && !o.x_m->value_out_of_range && !o.y_m->value_out_of_range) {
      auto [e, n] = rot(o.x_m->value, o.y_m->value);
      of.east_m = e, of.north_m = n;
    }
    if (can_move && o.vx_mps && o.vy_mps && !o.vx_mps->value_out_of_range && !o.vy_mps->value_out_of_range) {
      auto [ve, vn] = rot(o.vx_mps->value, o.vy_mps->value);
      ve += own_e, vn += own_n;
      of.speed_mps = std::hypot(ve, vn);
      of.direction_deg = std::atan2(vn, ve) * 180 / std::numbers::pi;
    }
    of.type_a = rules::type_a(o);
    if (o.age_s) of.age_ms = *o.age_s * 1000;
    for (int id : o.sensor_ids) of.sensor_ids.push_back(id);
    f.objects.push_back(std::move(of));
  }
}

std::uint64_t mix(std::uint64_t h, std::uint64_t v) { return (h ^ v) * 0x100000001b3ull + 0x9e3779b97f4a7c15ull; }

std::uint64_t fingerprint(const PerceptionView& v) {
  std::uint64_t h = 1469598103934665603ull;
  for (auto& s : v.sensors) {
    h = mix(h, static_cast<std::uint64_t>(s.id));
    h = mix(h, static_cast<std::uint64_t>(s.type));
    h = mix(h, std::hash<std::string>{}(s.area_kind));
    h = mix(h, std::hash<double>{}(s.range_m.value_or(-1)));
    h = mix(h, std::hash<double>{}(s.region_confidence.value_or(-1)));
  }
  return h;
}

MessageFacts facts_v1(const v1::CPM& m) {
  MessageFacts f;
  f.version = 1;
  f.station = static_cast<std::uint32_t>(m.header.stationID);
  f.protocol_version = m.header.protocolVersion;
  f.message_id = m.header.messageID;
  f.reference = m.cpm.generationDeltaTime;
  auto& p = m.cpm.cpmParameters;
  if (auto& si = p.managementContainer.perceivedObjectContainerSegmentInfo) {
    f.segment = si->thisSegmentNum;
    f.segments = si->totalMsgSegments;
  }
  f.station_type = p.managementContainer.stationType;
  if (p.stationDataContainer) f.station_data = static_cast<int>(p.stationDataContainer->index()) + 1;
  if (p.sensorInformationContainer) {
    f.has_sensor_information = true;
    for (auto& s : *p.sensorInformationContainer) f.sensor_ids.push_back(s.sensorID);
  }
  if (p.perceivedObjectContainer)
    f.object_counts.emplace_back(p.numberOfPerceivedObjects, p.perceivedObjectContainer->size());
  if (p.freeSpaceAddendumContainer) {
    f.has_free_space = true;
    for (auto& a : *p.freeSpaceAddendumContainer) {
      // a roadside unit's frame is East/North, a vehicle's its own
      f.free_space.push_back({area_of(a.freeSpaceArea, p.stationDataContainer && p.stationDataContainer->index() == 1),
                              a.freeSpaceConfidence});
      f.free_space_sensor_ids.push_back(a.sensorIDList
                                            ? std::vector<std::int64_t>(a.sensorIDList->begin(), a.sensorIDList->end())
                                            : std::vector<std::int64_t>{});
    }
  }
  f.originating = f.station_data == 1 ? 1 : f.station_data == 2 ? 2 : 0;
  if (f.originating == 0 && f.station_type)
    f.originating = *f.station_type == 15 ? 2 : (*f.station_type >= 1 && *f.station_type <= 10 ? 1 : 0);
  std::optional<double> own_speed;
  if (p.stationDataContainer)
    if (auto* veh = std::get_if<v1::OriginatingVehicleContainer>(&*p.stationDataContainer))
      if (de::v1::kSpeed.regular(veh->speed.speedValue)) {
        own_speed = de::v1::kSpeed.si_of(veh->speed.speedValue);
        if (veh->driveDirection == v1::DriveDirection::backward) own_speed = -*own_speed;  // backward
      }
  auto v = view(m);
  add_view(f, v, f.station_data == 1, f.station_data == 1, own_speed);
  f.sensor_fingerprint = fingerprint(v);
  if (p.perceivedObjectContainer) {
    for (std::size_t i = 0; i < f.objects.size() && i < p.perceivedObjectContainer->size(); ++i) {
      auto& o = (*p.perceivedObjectContainer)[i];
      f.objects[i].measurement_raw = o.timeOfMeasurement;
      f.objects[i].age_raw = o.objectAge;
      f.objects[i].age_at_cap = o.objectAge && *o.objectAge >= rules::kObjectAgeMax_ms;
    }
  }
  return f;
}

MessageFacts facts_v2(const v2::CollectivePerceptionMessage& m) {
  MessageFacts f;
  f.version = 2;
  f.station = static_cast<std::uint32_t>(m.header.stationId);
  f.protocol_version = m.header.protocolVersion;
  f.message_id = m.header.messageId;
  auto& mc = m.payload.managementContainer;
  f.reference = mc.referenceTime;
  if (mc.segmentationInfo) {
    f.segment = mc.segmentationInfo->thisMsgNo;
    f.segments = mc.segmentationInfo->totalMsgNo;
  }
  std::vector<const v2::PerceivedObject*> raw;
  for (auto& c : m.payload.cpmContainers) {
    f.container_ids.push_back(c.containerId);
    if (auto* sic = std::get_if<v2::SensorInformationContainer>(&c.containerData)) {
      f.has_sensor_information = true;
      for (auto& s : *sic) f.sensor_ids.push_back(s.sensorId);
    } else if (auto* prc = std::get_if<v2::PerceptionRegionContainer>(&c.containerData)) {
      f.has_regions = true;
      for (auto& r : *prc) {
        RegionFacts rf;
        rf.measurement_raw = r.measurementDeltaTime;
        if (r.sensorIdList) rf.sensor_ids.assign(r.sensorIdList->begin(), r.sensorIdList->end());
        rf.number_of_objects = r.numberOfPerceivedObjects;
        if (r.perceivedObjectIds) rf.object_ids.assign(r.perceivedObjectIds->begin(), r.perceivedObjectIds->end());
        rf.lists_objects = r.perceivedObjectIds.has_value();
        rf.area = area_of(r.perceptionRegionShape);
        f.regions.push_back(std::move(rf));
      }
    } else if (auto* poc = std::get_if<v2::PerceivedObjectContainer>(&c.containerData)) {
      f.object_counts.emplace_back(poc->numberOfPerceivedObjects, poc->perceivedObjects.size());
      for (auto& o : poc->perceivedObjects) raw.push_back(&o);
    }
  }
  if (mc.messageRateRange) {
    auto hz = [](const v2::MessageRateHz& r) {
      return static_cast<double>(r.mantissa) * std::pow(10.0, static_cast<double>(r.exponent));
    };
    f.rate_min_hz = hz(mc.messageRateRange->messageRateMin);
    f.rate_max_hz = hz(mc.messageRateRange->messageRateMax);
  }
  for (auto id : f.container_ids)
    if (id == 1 || id == 2) f.originating = static_cast<int>(id);
  auto v = view(m);
  add_view(f, v, false, false, std::nullopt);
  f.sensor_fingerprint = fingerprint(v);
  for (std::size_t i = 0; i < f.objects.size() && i < raw.size(); ++i) {
    f.objects[i].measurement_raw = raw[i]->measurementDeltaTime;
    f.objects[i].age_raw = raw[i]->objectAge;
    f.objects[i].age_at_cap = raw[i]->objectAge && *raw[i]->objectAge >= rules::kObjectAgeMax_ms;
    f.objects[i].quality_raw = raw[i]->objectPerceptionQuality;
  }
  return f;
}

}  // namespace

MessageFacts facts_of(const Message& m) {
  if (auto* a = std::get_if<v1::CPM>(&m)) return facts_v1(*a);
  return facts_v2(std::get<v2::CollectivePerceptionMessage>(m));
}

}  // namespace cpm::conform
