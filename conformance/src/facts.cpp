// The facts are read straight from the decoded model: only the fields the test purposes use are
// converted, with cpm::view()'s conventions (cpm/view.hpp) and the DE tables (cpm/de.hpp), so a
// fact is the value view() would give; no PerceptionView, its strings and vectors, is built.
#include "facts.hpp"

#include <array>
#include <cmath>
#include <functional>
#include <numbers>
#include <string_view>

#include "cpm/de.hpp"
#include "cpm/rules.hpp"

namespace cpm::conform {
namespace {

// How the objects' coordinates are placed: a v1 vehicle's frame (x forward, y left) is rotated
// into East / North by its heading (clockwise from North), and its objects' velocities, relative
// to its own (TR 103 562: "relative speed ... from the ITS-S's reference point"), get its own
// ground velocity added.
struct Frame {
  double c = 1, s = 0;
  bool can_place = true, can_move = true;
  double own_e = 0, own_n = 0;
  std::pair<double, double> rot(double x, double y) const { return {x * c - y * s, x * s + y * c}; }
};

Frame frame_of(bool rotate_by_heading, std::optional<double> heading_deg, bool relative_velocity,
               std::optional<double> own_speed_mps) {
  Frame fr;
  if (rotate_by_heading) {
    if (heading_deg) {
      double h = *heading_deg * std::numbers::pi / 180;
      fr.c = std::sin(h), fr.s = std::cos(h);  // forward axis = (sin h, cos h)
    } else {
      fr.can_place = false;
    }
  }
  fr.can_move = fr.can_place && (!relative_velocity || own_speed_mps);
  fr.own_e = relative_velocity && own_speed_mps ? *own_speed_mps * fr.c : 0.0;
  fr.own_n = relative_velocity && own_speed_mps ? *own_speed_mps * fr.s : 0.0;
  return fr;
}

// A position or velocity the rules can use: both components there and neither at its
// out-of-range code.
struct Xy {
  double x = 0, y = 0;
};

void place(ObjectFacts& of, const Frame& fr, std::optional<Xy> pos, std::optional<Xy> vel) {
  if (pos) {
    of.x_m = pos->x, of.y_m = pos->y;
    if (fr.can_place) {
      auto [e, n] = fr.rot(pos->x, pos->y);
      of.east_m = e, of.north_m = n;
    }
  }
  if (fr.can_move && vel) {
    auto [ve, vn] = fr.rot(vel->x, vel->y);
    ve += fr.own_e, vn += fr.own_n;
    of.speed_mps = std::hypot(ve, vn);
    of.direction_deg = std::atan2(vn, ve) * 180 / std::numbers::pi;
  }
}

// The class stems, as far as rules::type_a reads a cpm::view class name ("vru/motorcyclist",
// "vehicle", ...): what it says of each is asked once, not per object.
enum Stem {
  kVehicle,
  kPerson,
  kAnimal,
  kOther,
  kVruPedestrian,
  kVruBicyclist,
  kVruMotorcyclist,
  kVruAnimal,
  kVruUnknown,
  kGroup,
  kUnknownClass,
  kStems
};

bool stem_type_a(Stem stem) {
  static const auto table = [] {
    const std::string_view names[kStems] = {rules::kVehicle,         rules::kPerson,        rules::kAnimal,
                                            rules::kOther,           rules::kVruPedestrian, rules::kVruBicyclist,
                                            rules::kVruMotorcyclist, rules::kVruAnimal,     "vru/unknown",
                                            rules::kGroup,           rules::kUnknown};
    std::array<bool, kStems> t{};
    for (int i = 0; i < kStems; ++i) t[i] = rules::type_a(names[i]);
    return t;
  }();
  return table[stem];
}

// Type-A by the most confident class (rules::most_confident_class: the first of equals, an
// unavailable confidence as 0). `stem_of(c)`: nullopt for a class view() leaves out.
template <class Classes, class StemOf>
bool type_a_of(const std::optional<Classes>& classes, StemOf&& stem_of) {
  if (!classes) return false;
  std::optional<Stem> best;
  double best_confidence = 0;
  for (const auto& c : *classes) {
    const std::optional<Stem> stem = stem_of(c);
    if (!stem) continue;
    const double confidence = de::percent(c.confidence).value_or(0);
    if (!best || confidence > best_confidence) best = stem, best_confidence = confidence;
  }
  return best && stem_type_a(*best);
}

std::optional<Stem> stem_v1(const v1::ObjectClass& c) {
  switch (c.class_.index()) {
    case 0: return kVehicle;
    case 1: return kPerson;
    case 2: return kAnimal;
    case 3: return kOther;
    default: return std::nullopt;
  }
}

std::optional<Stem> stem_v2(const v2::ObjectClassWithConfidence& c) {
  const auto& k = c.objectClass;
  switch (k.index()) {
    case 0: return kVehicle;
    case 1:
      switch (std::get<1>(k).index()) {
        case 0: return kVruPedestrian;
        case 1: return kVruBicyclist;
        case 2: return kVruMotorcyclist;
        case 3: return kVruAnimal;
        default: return kVruUnknown;
      }
    case 2: return kGroup;
    case 3: return kOther;
    default: return kUnknownClass;
  }
}

std::uint64_t mix(std::uint64_t h, std::uint64_t v) { return (h ^ v) * 0x100000001b3ull + 0x9e3779b97f4a7c15ull; }

constexpr std::uint64_t kFingerprintSeed = 1469598103934665603ull;

// One sensor into the fingerprint: what cpm::view() says of it (id, type, the area's alternative,
// the radial range, the region confidence), the alternative by its index (a station's messages
// are all of one version). `shape`: the alternative's index, -1 for none.
std::uint64_t add_sensor(std::uint64_t h, std::int64_t id, std::int64_t type, std::int64_t shape,
                         std::optional<double> range_m, std::optional<double> region_confidence) {
  h = mix(h, static_cast<std::uint64_t>(static_cast<int>(id)));
  h = mix(h, static_cast<std::uint64_t>(static_cast<int>(type)));
  h = mix(h, static_cast<std::uint64_t>(shape));
  h = mix(h, std::hash<double>{}(range_m.value_or(-1)));
  h = mix(h, std::hash<double>{}(region_confidence.value_or(-1)));
  return h;
}

// Sizes `v` to `n`; the elements it drops wait in `spare` with their storage for the next
// message that needs them (no allocation per frame however the counts alternate). The elements
// taken back hold an earlier message's facts: the caller empties each.
template <class T>
void resize_keeping(std::vector<T>& v, std::size_t n, std::vector<T>& spare) {
  while (v.size() > n) {
    spare.push_back(std::move(v.back()));
    v.pop_back();
  }
  while (v.size() < n) {
    if (spare.empty()) {
      v.emplace_back();
    } else {
      v.push_back(std::move(spare.back()));
      spare.pop_back();
    }
  }
}

// Empties `o`, keeping its sensor_ids' storage.
void empty(ObjectFacts& o) {
  auto ids = std::move(o.sensor_ids);
  ids.clear();
  o = ObjectFacts{};
  o.sensor_ids = std::move(ids);
}

}  // namespace

namespace {

// Every member of `f` to its initial value but `objects`, whose elements facts_v1 / facts_v2
// size and empty themselves (no moves of the objects a message shares with the one before).
// The vectors keep their storage. (A new member of MessageFacts is reset here.)
void clear_but_objects(MessageFacts& f) {
  f.version = 0;
  f.station = 0;
  f.protocol_version = 0, f.message_id = 0;
  f.reference = 0;
  f.segment.reset(), f.segments.reset();
  f.latitude_deg.reset(), f.longitude_deg.reset();
  f.has_sensor_information = false;
  f.sensor_ids.clear();
  f.sensor_fingerprint = 0;
  f.has_regions = false;
  resize_keeping(f.regions, 0, f.storage.regions);
  f.container_ids.clear();
  f.originating = 0;
  f.rate_min_hz.reset(), f.rate_max_hz.reset();
  f.object_counts.clear();
  f.station_type.reset();
  f.station_data = 0;
  f.has_free_space = false;
  resize_keeping(f.free_space_sensor_ids, 0, f.storage.free_space_sensor_ids);
  f.free_space.clear();
}

}  // namespace

void clear_facts(MessageFacts& f) {
  clear_but_objects(f);
  resize_keeping(f.objects, 0, f.storage.objects);
}

namespace {

template <class RP>
void reference_position(MessageFacts& f, const RP& rp) {
  f.latitude_deg = de::latitude_deg(rp.latitude);
  f.longitude_deg = de::longitude_deg(rp.longitude);
}

// What a v1 and a v2 object say alike, under different member names.
template <class Age, class Ids, class Measurement>
void add_age_sensors_measurement(ObjectFacts& of, const Age& age, const Ids& sensor_ids,
                                 const Measurement& measurement) {
  // ObjectAge: 1 ms (as view() converts it: to s and back)
  if (age) of.age_ms = static_cast<double>(*age) * 1e-3 * 1000;
  if (sensor_ids)
    for (auto id : *sensor_ids) of.sensor_ids.push_back(static_cast<int>(id));
  of.measurement_raw = measurement;
  of.age_raw = age;
  of.age_at_cap = age && *age >= rules::kObjectAgeMax_ms;
}

// ------------------------------------------------------------------ v1 --

void object_v1(const v1::PerceivedObject& o, const Frame& fr, ObjectFacts& of) {
  empty(of);
  of.id = static_cast<int>(o.objectID);
  // DistanceValue: no unavailable or out-of-range code.
  place(of, fr, Xy{de::v1::kDistance.si_of(o.xDistance.value), de::v1::kDistance.si_of(o.yDistance.value)},
        o.xSpeed.value != de::v1::kSpeedExtended.unavailable && o.ySpeed.value != de::v1::kSpeedExtended.unavailable
            ? std::optional<Xy>(
                  Xy{de::v1::kSpeedExtended.si_of(o.xSpeed.value), de::v1::kSpeedExtended.si_of(o.ySpeed.value)})
            : std::nullopt);
  of.type_a = type_a_of(o.classification, stem_v1);
  add_age_sensors_measurement(of, o.objectAge, o.sensorIDList, o.timeOfMeasurement);
}

std::uint64_t fingerprint_v1(const v1::SensorInformationContainer& sensors) {
  std::uint64_t h = kFingerprintSeed;
  for (const auto& s : sensors) {
    std::optional<double> range;  // Range: 0.1 m
    if (const auto* vs = std::get_if<v1::VehicleSensor>(&s.detectionArea)) {
      for (const auto& p : vs->vehicleSensorPropertyList)
        range = std::max(range.value_or(0.0), de::v1::kRange.si_of(p.range));
    } else if (const auto* r = std::get_if<v1::AreaRadial>(&s.detectionArea)) {
      range = de::v1::kRange.si_of(r->range);
    }
    const std::optional<double> confidence = s.freeSpaceConfidence ? de::percent(*s.freeSpaceConfidence) : std::nullopt;
    h = add_sensor(h, s.sensorID, s.type, static_cast<std::int64_t>(s.detectionArea.index()), range, confidence);
  }
  return h;
}

void facts_v1(const v1::CPM& m, MessageFacts& f) {
  clear_but_objects(f);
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
  f.sensor_fingerprint =
      p.sensorInformationContainer ? fingerprint_v1(*p.sensorInformationContainer) : kFingerprintSeed;
  if (p.perceivedObjectContainer)
    f.object_counts.emplace_back(p.numberOfPerceivedObjects, p.perceivedObjectContainer->size());
  if (p.freeSpaceAddendumContainer) {
    f.has_free_space = true;
    resize_keeping(f.free_space_sensor_ids, p.freeSpaceAddendumContainer->size(), f.storage.free_space_sensor_ids);
    std::size_t k = 0;
    for (auto& a : *p.freeSpaceAddendumContainer) {
      // a roadside unit's frame is East/North, a vehicle's its own
      f.free_space.push_back({area_of(a.freeSpaceArea, p.stationDataContainer && p.stationDataContainer->index() == 1),
                              a.freeSpaceConfidence});
      auto& ids = f.free_space_sensor_ids[k++];
      ids.clear();
      if (a.sensorIDList) ids.assign(a.sensorIDList->begin(), a.sensorIDList->end());
    }
  }
  f.originating = f.station_data == 1 ? 1 : f.station_data == 2 ? 2 : 0;
  if (f.originating == 0 && f.station_type)
    f.originating = *f.station_type == 15 ? 2 : (*f.station_type >= 1 && *f.station_type <= 10 ? 1 : 0);
  reference_position(f, p.managementContainer.referencePosition);
  std::optional<double> heading, own_speed;
  if (p.stationDataContainer)
    if (auto* veh = std::get_if<v1::OriginatingVehicleContainer>(&*p.stationDataContainer)) {
      heading = de::angle_deg(veh->heading.headingValue);
      if (de::v1::kSpeed.regular(veh->speed.speedValue)) {
        own_speed = de::v1::kSpeed.si_of(veh->speed.speedValue);
        if (veh->driveDirection == v1::DriveDirection::backward) own_speed = -*own_speed;  // backward
      }
    }
  const Frame fr = frame_of(f.station_data == 1, heading, f.station_data == 1, own_speed);
  const std::size_t n = p.perceivedObjectContainer ? p.perceivedObjectContainer->size() : 0;
  resize_keeping(f.objects, n, f.storage.objects);
  for (std::size_t i = 0; i < n; ++i) object_v1((*p.perceivedObjectContainer)[i], fr, f.objects[i]);
}

// ------------------------------------------------------------------ v2 --

void object_v2(const v2::PerceivedObject& o, const Frame& fr, ObjectFacts& of) {
  empty(of);
  if (o.objectId) of.id = static_cast<int>(*o.objectId);
  std::optional<Xy> pos, vel;
  const auto& coord = de::v2::kCoordinateLarge;  // no unavailable code
  const std::int64_t x = o.position.xCoordinate.value, y = o.position.yCoordinate.value;
  if (!coord.out_of_range(x) && !coord.out_of_range(y)) pos = Xy{coord.si_of(x), coord.si_of(y)};
  if (o.velocity) {
    if (const auto* c = std::get_if<v2::VelocityCartesian>(&*o.velocity)) {
      const auto& d = de::v2::kVelocity;
      const std::int64_t vx = c->xVelocity.value, vy = c->yVelocity.value;
      if (vx != d.unavailable && vy != d.unavailable && !d.out_of_range(vx) && !d.out_of_range(vy))
        vel = Xy{d.si_of(vx), d.si_of(vy)};
    } else if (const auto* pl = std::get_if<v2::VelocityPolarWithZ>(&*o.velocity)) {
      // as view() turns the polar form into Cartesian (the out-of-range magnitude goes to both)
      const auto& d = de::v2::kSpeed;
      const std::int64_t speed = pl->velocityMagnitude.speedValue;
      const auto direction = de::angle_deg(pl->velocityDirection.value);
      if (speed != d.unavailable && direction && !d.out_of_range(speed)) {
        const double th = *direction * std::numbers::pi / 180.0, r = d.si_of(speed);
        vel = Xy{r * std::cos(th), r * std::sin(th)};
      }
    }
  }
  place(of, fr, pos, vel);
  of.type_a = type_a_of(o.classification, stem_v2);
  add_age_sensors_measurement(of, o.objectAge, o.sensorIdList, o.measurementDeltaTime);
  of.quality_raw = o.objectPerceptionQuality;
}

std::uint64_t add_sensors_v2(std::uint64_t h, const v2::SensorInformationContainer& sensors) {
  for (const auto& s : sensors) {
    std::optional<double> range;  // StandardLength12b: 0.1 m
    std::int64_t shape = -1;
    if (s.perceptionRegionShape) {
      shape = static_cast<std::int64_t>(s.perceptionRegionShape->index());
      if (const auto* r = std::get_if<v2::RadialShape>(&*s.perceptionRegionShape)) {
        range = de::v2::kStandardLength12b.si_of(r->range);
      } else if (const auto* rs = std::get_if<v2::RadialShapes>(&*s.perceptionRegionShape)) {
        for (const auto& d : rs->radialShapesList)
          range = std::max(range.value_or(0.0), de::v2::kStandardLength12b.si_of(d.range));
      }
    }
    const std::optional<double> confidence =
        s.perceptionRegionConfidence ? de::percent(*s.perceptionRegionConfidence) : std::nullopt;
    h = add_sensor(h, s.sensorId, s.sensorType, shape, range, confidence);
  }
  return h;
}

void facts_v2(const v2::CollectivePerceptionMessage& m, MessageFacts& f) {
  clear_but_objects(f);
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
  std::size_t objects = 0, regions = 0;
  f.sensor_fingerprint = kFingerprintSeed;
  for (auto& c : m.payload.cpmContainers) {
    f.container_ids.push_back(c.containerId);
    if (auto* sic = std::get_if<v2::SensorInformationContainer>(&c.containerData)) {
      f.has_sensor_information = true;
      for (auto& s : *sic) f.sensor_ids.push_back(s.sensorId);
      f.sensor_fingerprint = add_sensors_v2(f.sensor_fingerprint, *sic);
    } else if (auto* prc = std::get_if<v2::PerceptionRegionContainer>(&c.containerData)) {
      f.has_regions = true;
      regions += prc->size();
    } else if (auto* poc = std::get_if<v2::PerceivedObjectContainer>(&c.containerData)) {
      f.object_counts.emplace_back(poc->numberOfPerceivedObjects, poc->perceivedObjects.size());
      objects += poc->perceivedObjects.size();
    }
  }
  if (f.has_regions) {
    resize_keeping(f.regions, regions, f.storage.regions);
    std::size_t k = 0;
    for (auto& c : m.payload.cpmContainers)
      if (auto* prc = std::get_if<v2::PerceptionRegionContainer>(&c.containerData))
        for (auto& r : *prc) {
          RegionFacts& rf = f.regions[k++];
          rf.measurement_raw = r.measurementDeltaTime;
          rf.sensor_ids.clear();
          if (r.sensorIdList) rf.sensor_ids.assign(r.sensorIdList->begin(), r.sensorIdList->end());
          rf.number_of_objects = r.numberOfPerceivedObjects;
          rf.object_ids.clear();
          if (r.perceivedObjectIds) rf.object_ids.assign(r.perceivedObjectIds->begin(), r.perceivedObjectIds->end());
          rf.lists_objects = r.perceivedObjectIds.has_value();
          rf.area = area_of(r.perceptionRegionShape);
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
  reference_position(f, mc.referencePosition);
  // the perceived objects of every container, in order (as cpm::view lists them); v2
  // coordinates are East / North already
  const Frame fr = frame_of(false, std::nullopt, false, std::nullopt);
  resize_keeping(f.objects, objects, f.storage.objects);
  std::size_t i = 0;
  for (auto& c : m.payload.cpmContainers)
    if (auto* poc = std::get_if<v2::PerceivedObjectContainer>(&c.containerData))
      for (auto& o : poc->perceivedObjects) object_v2(o, fr, f.objects[i++]);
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
