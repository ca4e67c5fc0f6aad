#include "cpm/reference/irsu/pipeline.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "cpm/capture/its_frame.hpp"

namespace cpm::reference::irsu {

RoadUserClass tracked_class(scene::Kind k) {
  switch (k) {
    case scene::Kind::pedestrian: return RoadUserClass::pedestrian;
    case scene::Kind::cyclist: return RoadUserClass::cyclist;
    case scene::Kind::car: return RoadUserClass::vehicle;
  }
  return RoadUserClass::other;
}

const char* cpm_class_name(scene::Kind k, int version) {
  switch (k) {
    case scene::Kind::pedestrian: return "pedestrian";
    case scene::Kind::cyclist: return version == 1 ? "person/cyclist" : "bicyclist";
    case scene::Kind::car: return "passengerCar";
  }
  return "passengerCar";
}

std::map<RoadUserClass, GmPhdParameters> default_tracking() {
  GmPhdParameters base;
  base.motion.period_s = 0.1;
  base.motion.p_survival = 0.99;
  // Each detection brings its own covariance (fusion.hpp); sigma_position is only its fallback.
  base.sensor.sigma_position = 0.3;
  base.sensor.p_detection = 0.9;
  // The camera's false positives that find a cluster: about one per 100 scans over the region.
  base.sensor.region = {-5, 80, -60, 60};
  base.sensor.clutter_density = 0.01 / base.sensor.region.area();
  base.birth.birth_rate = 0.05;
  base.birth.sigma_position = 0.3;
  base.reduction = {1e-5, 4.0, 100};
  // Labels at 10 Hz: a lost track may be found again for 2 s (the default 5 steps are 5 s at
  // the Vo & Ma scenario's 1 Hz).
  base.labels.memory = 20;

  GmPhdParameters pedestrian = base;
  pedestrian.motion.sigma_v = 0.8;  // a walker turning on a 4 m circle: 0.5 m/s^2; starts and stops
  pedestrian.birth.sigma_velocity = 2.0;
  GmPhdParameters cyclist = base;
  cyclist.motion.sigma_v = 1.5;
  cyclist.birth.sigma_velocity = 6.0;
  GmPhdParameters vehicle = base;
  vehicle.motion.sigma_v = 2.0;
  vehicle.birth.sigma_velocity = 12.0;
  return {
      {RoadUserClass::pedestrian, pedestrian}, {RoadUserClass::cyclist, cyclist}, {RoadUserClass::vehicle, vehicle}};
}

namespace {

StationConfig station(const IrsuOptions& o) {
  if (o.cpm_version != 1 && o.cpm_version != 2)
    throw std::invalid_argument("IRSU: CPM version " + std::to_string(o.cpm_version) + " (1 or 2)");
  if (!(o.step_s > 0)) throw std::invalid_argument("IRSU: step must be > 0 s");
  StationConfig c;
  c.version = o.cpm_version;
  c.kind = StationKind::rsu;
  c.station_id = o.station_id;
  c.latitude_deg = o.latitude_deg;
  c.longitude_deg = o.longitude_deg;
  c.sigma_position_m = o.sigma_position_m;
  c.sensors = {Sensor{1, "lidar", o.rig.lidar.max_range_m}};
  for (std::size_t i = 0; i < o.rig.cameras.size(); ++i)
    c.sensors.push_back(Sensor{static_cast<int>(i) + 2, "monovideo", o.rig.classifier.car.range50_m});
  c.sensor_id_of_objects = 1;
  return c;
}

}  // namespace

Irsu::Irsu(scene::Scenario scenario, IrsuOptions options)
    : scenario_(std::move(scenario)),
      options_(std::move(options)),
      rng_(scenario_.seed),
      tracker_(options_.tracking),
      generation_(station(options_)) {
  // The set-up scan: the scene without its road users, with its own noise draw (the run's stays
  // what it was).
  scene::Scenario empty = scenario_;
  empty.road_users.clear();
  sensors::Rng rng(scenario_.seed ^ 0x5eedba5eULL);
  background_ = Background(sensors::scan(empty, 0, options_.rig.lidar, rng), options_.rig.lidar);
}

bool Irsu::done() const { return static_cast<double>(k_) * options_.step_s > scenario_.duration_s + 1e-9; }

Step Irsu::step(const std::vector<Actor>& actors) {
  Step s;
  s.t_s = static_cast<double>(k_) * options_.step_s;
  // The sensors see a scene of trajectories: an actor becomes a road user that starts now where
  // it is, heading its way (its path's first segment is all the sensors look at).
  const scene::Scenario* world = &scenario_;
  scene::Scenario with_actors;
  if (!actors.empty()) {
    with_actors = scenario_;
    for (const auto& a : actors) {
      scene::RoadUser u;
      u.name = "actor";
      u.kind = a.kind;
      u.length_m = a.length_m, u.width_m = a.width_m, u.height_m = a.height_m;
      u.start_s = s.t_s;
      const double h = a.heading_deg * std::numbers::pi / 180;
      const scene::Vec2 p{a.position_m.x(), a.position_m.y()};
      const double v = std::max(a.speed_mps, 1e-3);
      u.trajectory = scene::Trajectory({{p, v}, {{p.x + std::cos(h), p.y + std::sin(h)}, v}}, false);
      with_actors.road_users.push_back(std::move(u));
    }
    world = &with_actors;
  }
  for (std::size_t i = 0; i < world->road_users.size(); ++i) {
    const auto& u = world->road_users[i];
    const auto st = u.at(s.t_s);
    if (!st.present) continue;
    Eigen::Vector2d v(st.velocity_mps.x, st.velocity_mps.y);
    if (i >= scenario_.road_users.size()) {  // the actor's own speed, not the placeholder's
      const auto& a = actors[i - scenario_.road_users.size()];
      v = a.speed_mps * Eigen::Vector2d(std::cos(a.heading_deg * std::numbers::pi / 180),
                                        std::sin(a.heading_deg * std::numbers::pi / 180));
    }
    s.truth.push_back({static_cast<int>(i), u.kind, {st.position_m.x, st.position_m.y}, v});
  }

  s.scan = sensors::scan(*world, s.t_s, options_.rig.lidar, rng_);
  for (const auto& cam : options_.rig.cameras)
    s.boxes.push_back(sensors::detect(*world, s.t_s, cam, options_.rig.classifier, rng_));
  s.detector = detect(s.scan, s.boxes, options_.rig, options_.detector, background_);

  std::vector<ClassifiedMeasurement> z;
  z.reserve(s.detector.detections.size());
  for (const auto& d : s.detector.detections)
    z.push_back({tracked_class(d.kind), d.position_m.head<2>(), d.covariance_m2});
  auto estimates = tracker_.step(z);
  const std::size_t detected = estimates.size();
  for (auto& c : tracker_.coasting(options_.coast_steps)) estimates.push_back(c);

  const std::int64_t its0 = capture::its_time_ms(capture::Timestamp{options_.start_unix_s, 0});
  const std::int64_t now_ms = its0 + std::llround(s.t_s * 1000);
  const std::int64_t id_range = options_.cpm_version == 1 ? 256 : 65536;
  std::vector<PerceivedObject> objects;
  for (std::size_t i = 0; i < estimates.size(); ++i) {
    const auto& e = estimates[i];
    const bool coasted = i >= detected;
    auto [it, fresh] = labels_.try_emplace({e.cls, e.estimate.label}, labels_.size() + 1);
    Seen& seen = seen_[it->second];
    if (fresh) seen.first_s = s.t_s;
    if (!coasted) ++seen.steps;
    Track t;
    t.label = it->second;
    t.kind = e.cls == RoadUserClass::vehicle   ? scene::Kind::car
             : e.cls == RoadUserClass::cyclist ? scene::Kind::cyclist
                                               : scene::Kind::pedestrian;
    t.state = e.estimate.state;
    t.position_covariance = e.estimate.cov.topLeftCorner<2, 2>();
    t.weight = e.estimate.weight;
    t.age_s = s.t_s - seen.first_s;
    t.broadcast = seen.steps >= options_.confirm_steps;
    t.coasted = coasted;
    s.tracks.push_back(t);
    if (!t.broadcast) continue;
    PerceivedObject o;
    o.id = static_cast<std::int64_t>(t.label % static_cast<std::uint64_t>(id_range));
    o.x_m = t.state(0), o.y_m = t.state(1), o.vx_mps = t.state(2), o.vy_mps = t.state(3);
    // The CPM carries one sigma per axis: the larger of the covariance's.
    o.sigma_position_m = std::sqrt(std::max(t.position_covariance(0, 0), t.position_covariance(1, 1)));
    o.sigma_velocity_mps = std::sqrt(std::max(e.estimate.cov(2, 2), e.estimate.cov(3, 3)));
    o.class_name = cpm_class_name(t.kind, options_.cpm_version);
    o.class_confidence = 0.9;  // the classifier's score near the IRSU (sensors README)
    o.age_s = t.age_s;
    objects.push_back(o);
  }
  for (auto& b : generation_.generate(now_ms, objects))
    s.cpms.push_back({std::move(b), now_ms, static_cast<double>(options_.start_unix_s) + s.t_s + 0.002});
  ++k_;
  return s;
}

}  // namespace cpm::reference::irsu
