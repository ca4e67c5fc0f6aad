#include "cpm/reference/cpm_gaussians.hpp"

#include <cmath>
#include <numbers>

#include "cpm/confidence.hpp"
#include "cpm/rules.hpp"

namespace cpm::reference {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

Diagnostic problem(Severity s, std::string path, std::string message) {
  Diagnostic d;
  d.severity = s;
  d.code = Code::SemanticRule;
  d.path = std::move(path);
  d.message = std::move(message);
  return d;
}

bool usable(const std::optional<double>& conf) { return conf && std::isfinite(*conf); }
const char* why(const std::optional<double>& conf) { return conf ? "out of range" : "unavailable"; }

/// Index of the v2 container with this containerId, for the field paths.
std::string v2_container_path(const Message& m, int container_id) {
  const auto& c = std::get<v2::CollectivePerceptionMessage>(m).payload.cpmContainers;
  for (std::size_t k = 0; k < c.size(); ++k)
    if (c[k].containerId == container_id) return "payload.cpmContainers[" + std::to_string(k) + "].containerData";
  return "payload.cpmContainers";
}

}  // namespace

CpmGaussiansResult cpm_gaussians(const Message& m, const LocalFrame& local, const GaussianOptions& options) {
  const PerceptionView v = view(m);
  const bool v1 = v.version == 1;
  const std::string rp_path =
      std::string(v1 ? "cpm.cpmParameters.managementContainer" : "payload.managementContainer") + ".referencePosition";
  CpmGaussiansResult r;
  const auto& rp = v.reference_position;
  if (!rp.latitude_deg || !rp.longitude_deg) {
    r.error = problem(Severity::Error, rp_path + (rp.latitude_deg ? ".longitude" : ".latitude"),
                      "unavailable: the station's position, hence every object's, is unknown");
    return r;
  }
  if (!usable(rp.semi_major_m) || !usable(rp.semi_minor_m)) {
    const bool major = !usable(rp.semi_major_m);
    r.error = problem(Severity::Error,
                      rp_path + ".positionConfidenceEllipse." + (major ? "semiMajorConfidence" : "semiMinorConfidence"),
                      std::string(why(major ? rp.semi_major_m : rp.semi_minor_m)) +
                          ": the station's position has no usable uncertainty");
    return r;
  }

  CpmGaussians g;
  g.version = v.version;
  g.station_id = v.station_id;
  g.reference_time_s = v.reference_time_s;
  g.station = v.originating_station;
  // v1 has no station data container for some RSUs; its stationType then says what it is.
  constexpr int kRoadSideUnit = 15;
  if (v1 && g.station == OriginatingStation::unknown && v.station_type == kRoadSideUnit)
    g.station = OriginatingStation::rsu;

  const LocalFrame::Local at = local.to_local(*rp.latitude_deg, *rp.longitude_deg);
  // Confidence ellipse (semi-axes at 95 %, major axis from North clockwise) -> East/North covariance,
  // then into the local frame. Without an orientation the circle of the major axis is the honest bound.
  const double a = *rp.semi_major_m / confidence::k2_95;
  double b = *rp.semi_minor_m / confidence::k2_95;
  double phi_enu = 0;  // major axis from East, counter-clockwise
  if (rp.semi_major_orientation_deg)
    phi_enu = (90 - *rp.semi_major_orientation_deg) * kDeg;
  else
    b = a;
  const double phi = phi_enu + at.convergence;
  const Vec<2> u(std::cos(phi), std::sin(phi)), w(-std::sin(phi), std::cos(phi));
  const Mat<2> pos_cov = a * a * u * u.transpose() + b * b * w * w.transpose();

  double yaw = 0, yaw_sigma = options.rsu_heading_sigma_deg * kDeg;
  if (g.station == OriginatingStation::vehicle) {
    const std::string heading_path = v1 ? "cpm.cpmParameters.stationDataContainer.originatingVehicleContainer.heading"
                                        : v2_container_path(m, 1) + ".orientationAngle";
    if (v1 && !v.heading_deg) {
      r.error = problem(Severity::Error, heading_path + ".headingValue",
                        "unavailable: the objects are in the vehicle's frame, whose orientation is then unknown");
      return r;
    }
    if (!v.heading_deg || !usable(v.heading_deg->conf95)) {
      r.error = problem(Severity::Error, heading_path + (v1 ? ".headingConfidence" : ".confidence"),
                        std::string(v.heading_deg ? why(v.heading_deg->conf95) : "unavailable") +
                            ": the heading's uncertainty, which rotates every object, is unknown");
      return r;
    }
    // v1: the objects' frame is the vehicle's (yaw from East = 90 deg - heading). v2: the vehicle already
    // rotated them East/North with this estimate, so only its error remains.
    if (v1) yaw = (90 - v.heading_deg->value) * kDeg;
    yaw_sigma = *v.heading_deg->conf95 / confidence::k1_95 * kDeg;
  } else if (v1 && g.station != OriginatingStation::rsu) {
    r.error = problem(Severity::Error, "cpm.cpmParameters.stationDataContainer",
                      "absent and stationType is not roadSideUnit: the frame of the objects is unknown");
    return r;
  }
  g.frame.mean << at.xy, wrap_angle(yaw + at.convergence);
  g.frame.cov.setZero();
  g.frame.cov.topLeftCorner<2, 2>() = pos_cov;
  g.frame.cov(2, 2) = yaw_sigma * yaw_sigma;

  for (const auto& o : v.objects) {
    auto skip = [&](const char* field, std::string message) {
      g.skipped.push_back(problem(Severity::Warning, path_member(o.path, field), std::move(message)));
    };
    const char* xf = v1 ? "xDistance" : "position.xCoordinate";
    const char* yf = v1 ? "yDistance" : "position.yCoordinate";
    if (!o.x_m || !o.y_m) {
      skip(!o.x_m ? xf : yf, "unavailable: no position, no Gaussian");
      continue;
    }
    if (o.x_m->value_out_of_range || o.y_m->value_out_of_range) {
      skip(o.x_m->value_out_of_range ? xf : yf, "out of range: the position is only a bound");
      continue;
    }
    if (!usable(o.x_m->conf95) || !usable(o.y_m->conf95)) {
      const bool x = !usable(o.x_m->conf95);
      skip(x ? xf : yf, std::string("confidence ") + why(x ? o.x_m->conf95 : o.y_m->conf95) +
                            ": the position's uncertainty is unknown");
      continue;
    }
    CpmGaussians::Object out;
    out.path = o.path;
    out.id = o.id;
    out.measurement_time_offset_s = o.measurement_time_offset_s;
    if (const auto* c = rules::most_confident_class(o)) out.class_name = c->name;
    const double sx = *o.x_m->conf95 / confidence::k1_95, sy = *o.y_m->conf95 / confidence::k1_95;
    double th = 0, sth = options.unknown_yaw_sigma_deg * kDeg;
    out.yaw_known = o.yaw_deg && usable(o.yaw_deg->conf95) && !o.yaw_deg->value_out_of_range;
    if (out.yaw_known) {
      th = o.yaw_deg->value * kDeg;
      sth = *o.yaw_deg->conf95 / confidence::k1_95 * kDeg;
    }
    out.pose.mean << o.x_m->value, o.y_m->value, wrap_angle(th);
    out.pose.cov.setZero();
    out.pose.cov.diagonal() << sx * sx, sy * sy, sth * sth;
    g.objects.push_back(std::move(out));
  }
  r.value = std::move(g);
  return r;
}

}  // namespace cpm::reference
