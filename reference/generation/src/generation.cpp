#include "cpm/reference/generation.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <unordered_set>

#include "cpm/physical.hpp"
#include "cpm/rules.hpp"
#include "cpm/view.hpp"

namespace cpm::reference {
namespace {

double direction_deg(double vx, double vy) { return std::atan2(vy, vx) * 180 / std::numbers::pi; }

double wrap_deg(double d) {
  while (d > 180) d -= 360;
  while (d <= -180) d += 360;
  return d;
}

// The same flat Earth as the judge places reference positions on (conformance/src/judge_inclusion.cpp).
constexpr double kMetresPerDeg = 6378137.0 * std::numbers::pi / 180;

// An object's position and velocity in the message's frame (the header's "Frames").
struct InFrame {
  double x, y, vx, vy;
};
InFrame in_frame(const PerceivedObject& o, const EgoState* ego, int version) {
  if (!ego) return {o.x_m, o.y_m, o.vx_mps, o.vy_mps};
  const double dx = o.x_m - ego->east_m, dy = o.y_m - ego->north_m;
  if (version != 1) return {dx, dy, o.vx_mps, o.vy_mps};
  const double h = ego->heading_deg * std::numbers::pi / 180;
  const double fe = std::sin(h), fn = std::cos(h);  // forward; left is (-fn, fe)
  const double dvx = o.vx_mps - ego->speed_mps * fe, dvy = o.vy_mps - ego->speed_mps * fn;
  return {dx * fe + dy * fn, -dx * fn + dy * fe, dvx * fe + dvy * fn, -dvx * fn + dvy * fe};
}

}  // namespace

GenerationService::GenerationService(StationConfig config) : cfg_(std::move(config)) {}

// The rule goes by the class the message carries, and class_name may be any name the physical
// input takes ("pedestrian" for "vru/pedestrian"): each name is read back once from a message
// holding only that class.
bool GenerationService::type_a(const PerceivedObject& o) {
  auto it = type_a_.find(o.class_name);
  if (it == type_a_.end()) {
    PerceivedObject probe;
    probe.class_name = o.class_name;
    const PerceivedObject* one[] = {&probe};
    const EgoState still;
    const EgoState* ego = cfg_.kind == StationKind::vehicle ? &still : nullptr;
    it = type_a_.emplace(o.class_name, rules::type_a(view(build(0, false, one, ego)).objects.at(0))).first;
  }
  return it->second;
}

// `o` and `last` are in the input's fixed frame: a moving sender does not make objects move.
bool GenerationService::due(const PerceivedObject& o, const Last* last, std::int64_t now_ms) const {
  if (!last) return true;  // first detected since the last generation event
  if (now_ms - last->t_ms >= rules::kGenCpmMax_ms) return true;
  double speed = std::hypot(o.vx_mps, o.vy_mps);
  if (std::hypot(o.x_m - last->x, o.y_m - last->y) > rules::kPositionChange_m) return true;
  if (std::abs(speed - last->speed) > rules::kSpeedChange_mps) return true;
  return speed >= rules::kMinSpeedForDirection_mps && last->speed >= rules::kMinSpeedForDirection_mps &&
         std::abs(wrap_deg(direction_deg(o.vx_mps, o.vy_mps) - last->direction_deg)) > rules::kDirectionChange_deg;
}

Message GenerationService::build(std::int64_t now_ms, bool with_sensors,
                                 std::span<const PerceivedObject* const> objects, const EgoState* ego) const {
  // The same content in either version's model: an RSU at the configured position, or a
  // vehicle at its own.
  auto fill = [&](auto& c) {
    using Sensor = typename decltype(c.sensors)::value_type;
    using Object = typename decltype(c.objects)::value_type;
    c.station_id = cfg_.station_id;
    c.timestamp_ms = now_ms;
    c.reference_position.latitude_deg = cfg_.latitude_deg;
    c.reference_position.longitude_deg = cfg_.longitude_deg;
    if (ego) {
      c.reference_position.latitude_deg += ego->north_m / kMetresPerDeg;
      c.reference_position.longitude_deg +=
          ego->east_m / (kMetresPerDeg * std::cos(cfg_.latitude_deg * std::numbers::pi / 180));
      c.originating_vehicle.emplace();
      c.originating_vehicle->heading_deg = ego->heading_deg;
      c.originating_vehicle->heading_sigma_deg = ego->sigma_heading_deg;
    } else {
      c.originating_rsu = physical::OriginatingRsu{.intersection_id = 1};
    }
    const double var = cfg_.sigma_position_m * cfg_.sigma_position_m;
    c.reference_position.covariance_m2 = {{var, 0.0, 0.0, var}};
    if (with_sensors)
      for (std::size_t i = 0; i < cfg_.sensors.size(); ++i) {
        const auto& s = cfg_.sensors[i];
        auto type = physical::sensor_type(s.type, cfg_.version);
        if (!type)
          throw std::runtime_error("generation: physical input: sensors[" + std::to_string(i) +
                                   "].type: unknown SensorType \"" + s.type + "\"");
        Sensor out;
        out.id = s.id;
        out.type = *type;
        out.range_m = s.range_m;
        out.horizontal_opening_angle_deg = {{0, 360}};
        c.sensors.push_back(out);
      }
    for (auto* o : objects) {
      Object out;
      out.id = o->id;
      out.age_s = std::clamp(o->age_s, 0.0, rules::kObjectAgeMax_ms / 1000.0);
      const InFrame f = in_frame(*o, ego, cfg_.version);
      out.position = {.x_m = f.x, .y_m = f.y, .sigma_m = {o->sigma_position_m, o->sigma_position_m}};
      out.velocity =
          physical::Velocity{.x_mps = f.vx, .y_mps = f.vy, .sigma_mps = {o->sigma_velocity_mps, o->sigma_velocity_mps}};
      out.classes = {{.name = o->class_name, .confidence = o->class_confidence}};
      out.sensor_ids = {cfg_.sensor_id_of_objects};
      c.objects.push_back(std::move(out));
    }
  };
  physical::Result r;
  if (cfg_.version == 1) {
    physical::v1::Cpm c;
    c.station_type = ego ? 5 : 15;  // passengerCar, roadSideUnit
    fill(c);
    if (ego) {
      c.originating_vehicle->speed_mps = ego->speed_mps;
      c.originating_vehicle->speed_sigma_mps = ego->sigma_speed_mps;
    }
    r = physical::to_message(c);
  } else if (cfg_.version == 2) {
    physical::v2::Cpm c;
    fill(c);
    r = physical::to_message(c);
  } else {
    throw std::runtime_error("generation: physical input: version: " + std::to_string(cfg_.version) +
                             " is outside the CPM versions (1: TR 103 562, 2: TS 103 324) (1..2)");
  }
  if (!r) throw std::runtime_error("generation: " + r.error->to_string());
  return std::move(*r.message);
}

std::vector<Bytes> GenerationService::generate(std::int64_t now_ms, std::span<const PerceivedObject> objects,
                                               const EgoState* ego) {
  const bool vehicle = cfg_.kind == StationKind::vehicle;
  if (vehicle && !ego) throw std::runtime_error("generation: a vehicle needs its own state (ego) at each event");
  if (!vehicle && ego) throw std::runtime_error("generation: an RSU does not move: pass no ego state");
  if (ego && !(ego->speed_mps >= 0))
    throw std::runtime_error("generation: ego.speed_mps: a speed over ground is >= 0, got " +
                             std::to_string(ego->speed_mps));
  // Type-A objects go together: when one has waited T_GenCpmMax / 2, all are included.
  bool type_a_due = false;
  for (auto& o : objects) {
    auto it = last_.find(o.id);
    if (type_a(o) && it != last_.end() && now_ms - it->second.t_ms >= rules::kTypeAPeriod_ms) type_a_due = true;
  }
  std::vector<const PerceivedObject*> selected;
  for (auto& o : objects) {
    auto it = last_.find(o.id);
    const Last* last = it == last_.end() ? nullptr : &it->second;
    if (type_a(o) ? (!last || type_a_due) : due(o, last, now_ms)) selected.push_back(&o);
  }
  const bool sensors =
      !cfg_.sensors.empty() && (!last_sensor_ms_ || now_ms - *last_sensor_ms_ >= rules::kAddSensorInformation_ms);
  std::vector<Bytes> out;
  if (selected.empty() && !sensors) {
    std::erase_if(last_, [&](auto& kv) {
      return std::none_of(objects.begin(), objects.end(), [&](auto& o) { return o.id == kv.first; });
    });
    return out;
  }

  auto encode = [](const Message& m) {
    auto e = cpm::encode(m);
    if (!e) throw std::runtime_error("generation: " + e.error->to_string());
    return std::move(*e.bytes);
  };
  // Segments: the sensor information in the first, then as many objects as fit in each.
  std::vector<std::vector<const PerceivedObject*>> segments{{}};
  Bytes whole = encode(build(now_ms, sensors, selected, ego));
  if (whole.size() <= cfg_.max_size) {
    out.push_back(std::move(whole));
  } else {
    for (auto* o : selected) {
      auto trial = segments.back();
      trial.push_back(o);
      bool first = segments.size() == 1;
      if (encode(build(now_ms, sensors && first, trial, ego)).size() > cfg_.max_size && !segments.back().empty())
        segments.push_back({o});
      else
        segments.back() = std::move(trial);
    }
    const std::int64_t total = static_cast<std::int64_t>(segments.size());
    if (total > (cfg_.version == 2 ? 8 : 127))
      throw std::runtime_error("generation: the content needs " + std::to_string(total) + " segments");
    for (std::int64_t i = 0; i < total; ++i) {
      Message m = build(now_ms, sensors && i == 0, segments[static_cast<std::size_t>(i)], ego);
      if (auto* v2m = std::get_if<v2::CollectivePerceptionMessage>(&m))
        v2m->payload.managementContainer.segmentationInfo = v2::MessageSegmentationInfo{total, i + 1};
      else
        std::get<v1::CPM>(m).cpm.cpmParameters.managementContainer.perceivedObjectContainerSegmentInfo =
            v1::PerceivedObjectContainerSegmentInfo{total, i + 1};
      out.push_back(encode(m));
    }
  }

  for (auto* o : selected)
    last_[o->id] = Last{now_ms, o->x_m, o->y_m, std::hypot(o->vx_mps, o->vy_mps), direction_deg(o->vx_mps, o->vy_mps)};
  if (sensors) last_sensor_ms_ = now_ms;
  // A track the perception lost is new when it comes back.
  std::erase_if(last_, [&](auto& kv) {
    return std::none_of(objects.begin(), objects.end(), [&](auto& o) { return o.id == kv.first; });
  });
  return out;
}

}  // namespace cpm::reference
