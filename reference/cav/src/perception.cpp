#include "cpm/reference/cav/perception.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "cpm/capture/its_frame.hpp"
#include "cpm/reference/irsu/pipeline.hpp"
#include "cpm/reference/object_transform.hpp"

namespace cpm::reference::cav {

std::map<RoadUserClass, GmPhdParameters> default_cav_tracking(const SurveillanceRegion& region) {
  auto classes = irsu::default_tracking();
  GmPhdParameters other = classes.at(RoadUserClass::cyclist);
  classes[RoadUserClass::animal] = other;
  classes[RoadUserClass::other] = other;
  for (auto& [cls, p] : classes) {
    p.sensor.region = region;
    // A CPM's false objects are the sender's confirmed false tracks: rare.
    p.sensor.clutter_density = 0.01 / region.area();
  }
  return classes;
}

PerceptionOptions::PerceptionOptions()
    : its_time_at_zero_s(static_cast<double>(capture::its_time_ms({irsu::IrsuOptions{}.start_unix_s, 0})) / 1000) {}

namespace {

const PerceptionOptions& checked(const PerceptionOptions& o) {
  if (!(o.step_s > 0)) throw std::invalid_argument("Perception: step must be > 0 s");
  for (const auto& [cls, p] : o.tracking)
    if (std::abs(p.motion.period_s - o.step_s) > 1e-9)
      throw std::invalid_argument("Perception: the " + std::string(to_string(cls)) + " filter's period " +
                                  std::to_string(p.motion.period_s) + " s is not the step " + std::to_string(o.step_s) +
                                  " s");
  return o;
}

Eigen::Matrix2d rotation(double a) {
  Eigen::Matrix2d r;
  r << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
  return r;
}

/// d/d(CAV pose) of the track's state as the CAV sees it, expressed in the believed global frame
/// (R(theta_hat) R(theta)^T (p - t) + t_hat, R(theta_hat) R(theta)^T v) at the estimate:
/// position -I and -S (p - t_hat), velocity -S v, S the 90 degree rotation.
Eigen::Matrix<double, 4, 3> pose_jacobian(const Eigen::Vector4d& x, const Pose& cav) {
  const Eigen::Vector2d d = x.head<2>() - cav.mean.head<2>(), v = x.tail<2>();
  Eigen::Matrix<double, 4, 3> j = Eigen::Matrix<double, 4, 3>::Zero();
  j.topLeftCorner<2, 2>() = -Eigen::Matrix2d::Identity();
  j.block<2, 1>(0, 2) << d.y(), -d.x();
  j.block<2, 1>(2, 2) << v.y(), -v.x();
  return j;
}

}  // namespace

Perception::Perception(PerceptionOptions options) : options_(checked(options)), tracker_(options_.tracking) {}

PerceptionStep Perception::step(double t_s, std::span<const Reception> receptions, const Pose& cav,
                                const Footprint& footprint) {
  PerceptionStep out;
  out.t_s = t_s;
  const double now_its = options_.its_time_at_zero_s + t_s;

  // The latest report of each (station, object id) replaces the one held; an object without an
  // id is used in this step only.
  std::vector<Held> anonymous;
  for (const auto& r : receptions) {
    const double gen = generation_time_its_s(r, now_its);
    if (now_its - gen > options_.max_age_s || gen - now_its > options_.step_s) {
      ++out.receptions_stale;
      continue;
    }
    ++out.receptions_used;
    for (const auto& o : r.objects) {
      Held h{o, r.sensing, r.station_id, gen + o.measurement_time_offset_s, 0};
      if (!o.id) {
        anonymous.push_back(std::move(h));
        continue;
      }
      auto [it, fresh] = held_.try_emplace({r.station_id, *o.id}, h);
      if (!fresh && h.measured_its >= it->second.measured_its) it->second = std::move(h);
    }
  }
  std::vector<Held*> used;
  for (auto it = held_.begin(); it != held_.end();) {
    if (now_its - it->second.measured_its > options_.hold_s) {
      it = held_.erase(it);
    } else {
      used.push_back(&it->second);
      ++it;
    }
  }
  for (auto& h : anonymous) used.push_back(&h);

  const Eigen::Matrix2d to_global = rotation(cav.mean(2));
  const double half_l = footprint.length_m / 2 + options_.footprint_margin_m;
  const double half_w = footprint.width_m / 2 + options_.footprint_margin_m;
  std::vector<ClassifiedMeasurement> z;
  const Pose exact_origin;  // zero mean and covariance
  for (Held* c : used) {
    // To the step's time along the CPM's velocity; its uncertainty grows the position's.
    Pose object = c->object.pose;
    const double dt = now_its - c->measured_its;
    if (c->object.velocity_known) {
      object.mean.head<2>() += c->object.velocity_mps * dt;
      object.cov.topLeftCorner<2, 2>() += c->object.velocity_cov * dt * dt;
    }
    // The k-th use of one report (k >= 2) counts k (k - 1) times its covariance: all uses
    // together then carry less than twice the report's information (1 + sum 1/(k (k - 1)) < 2).
    ++c->uses;
    if (c->uses > 1) object.cov.topLeftCorner<2, 2>() *= c->uses * (c->uses - 1.0);
    const Pose in_cav = transform_unscented(cav, c->sensing, object, options_.ut);
    PerceivedMeasurement m;
    m.station_id = c->station_id;
    m.object_id = c->object.id;
    m.cls = c->object.cls;
    m.report_age_s = dt;
    m.uses = c->uses;
    m.in_cav_frame = in_cav.mean.head<2>();
    m.position = to_global * m.in_cav_frame + cav.mean.head<2>();
    m.cov = to_global * in_cav.cov.topLeftCorner<2, 2>() * to_global.transpose();
    m.cov = 0.5 * (m.cov + m.cov.transpose());
    const double ahead = m.in_cav_frame.x() - footprint.centre_ahead_m;
    m.own = std::abs(ahead) <= half_l && std::abs(m.in_cav_frame.y()) <= half_w;
    if (!m.own && options_.tracking.contains(m.cls)) {
      if (options_.pose_in_measurements) {
        z.push_back({m.cls, m.position, m.cov});
        m.tracker_cov = m.cov;
      } else {
        // The same object from an exactly known receiver at the local frame's origin: the
        // sensing station's and the CPM's uncertainty only.
        const Pose g = transform_unscented(exact_origin, c->sensing, object, options_.ut);
        Eigen::Matrix2d r = g.cov.topLeftCorner<2, 2>();
        m.tracker_cov = 0.5 * (r + r.transpose());
        z.push_back({m.cls, g.mean.head<2>(), m.tracker_cov});
      }
    }
    out.measurements.push_back(m);
  }

  auto report = [&](const ClassifiedEstimate& e, bool coasted) {
    auto [it, fresh] = labels_.try_emplace({e.cls, e.estimate.label}, labels_.size() + 1);
    Track t;
    t.label = it->second;
    t.cls = e.cls;
    t.state = e.estimate.state;
    t.cov = e.estimate.cov;
    if (!options_.pose_in_measurements)
      t.cov += pose_jacobian(t.state, cav) * cav.cov * pose_jacobian(t.state, cav).transpose();
    t.weight = coasted ? 0 : e.estimate.weight;
    t.coasted = coasted;
    out.tracks.push_back(t);
  };
  for (const auto& e : tracker_.step(z)) report(e, false);
  for (const auto& e : tracker_.coasting(options_.coast_steps)) report(e, true);
  return out;
}

}  // namespace cpm::reference::cav
