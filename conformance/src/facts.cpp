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
  // (resize, then each element emptied: the objects kept keep their sensor_ids' storage)
  f.objects.resize(v.objects.size());
  for (std::size_t i = 0; i < v.objects.size(); ++i) {
    auto& o = v.objects[i];
    ObjectFacts& of = f.objects[i];
    {
      auto ids = std::move(of.sensor_ids);
      ids.clear();
      of = ObjectFacts{};
      of.sensor_ids = std::move(ids);
    }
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
    of.sensor_ids.assign(o.sensor_ids.begin(), o.sensor_ids.end());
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

// Empties `f` but keeps the storage of its vectors.
void reset(MessageFacts& f) {
  auto sensor_ids = std::move(f.sensor_ids);
  auto regions = std::move(f.regions);
  auto container_ids = std::move(f.container_ids);
  auto object_counts = std::move(f.object_counts);
  auto objects = std::move(f.objects);  // (add_view sizes it, keeping each object's storage)
  auto free_space_sensor_ids = std::move(f.free_space_sensor_ids);
  auto free_space = std::move(f.free_space);
  sensor_ids.clear();
  regions.clear();
  container_ids.clear();
  object_counts.clear();
  free_space_sensor_ids.clear();
  free_space.clear();
  f = MessageFacts{};
  f.sensor_ids = std::move(sensor_ids);
  f.regions = std::move(regions);
  f.container_ids = std::move(container_ids);
  f.object_counts = std::move(object_counts);
  f.objects = std::move(objects);
  f.free_space_sensor_ids = std::move(free_space_sensor_ids);
  f.free_space = std::move(free_space);
}

void facts_v1(const v1::CPM& m, MessageFacts& f) {
  reset(f);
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
}

void facts_v2(const v2::CollectivePerceptionMessage& m, MessageFacts& f) {
  reset(f);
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
  // the perceived objects of every container, in order (as the view lists them)
  std::size_t i = 0;
  for (auto& c : m.payload.cpmContainers)
    if (auto* poc = std::get_if<v2::PerceivedObjectContainer>(&c.containerData))
      for (auto& o : poc->perceivedObjects) {
        if (i >= f.objects.size()) break;
        auto& of = f.objects[i++];
        of.measurement_raw = o.measurementDeltaTime;
        of.age_raw = o.objectAge;
        of.age_at_cap = o.objectAge && *o.objectAge >= rules::kObjectAgeMax_ms;
        of.quality_raw = o.objectPerceptionQuality;
      }
}

}  // namespace

void facts_of(const Message& m, MessageFacts& into) {
  if (auto* a = std::get_if<v1::CPM>(&m))
    facts_v1(*a, into);
  else
    facts_v2(std::get<v2::CollectivePerceptionMessage>(m), into);
}

MessageFacts facts_of(const Message& m) {
  MessageFacts f;
  facts_of(m, f);
  return f;
}

}  // namespace cpm::conform
