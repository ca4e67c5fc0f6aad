#include "transform_study.hpp"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "cpm/codec.hpp"
#include "cpm/confidence.hpp"
#include "cpm/output/gnuplot.hpp"
#include "cpm/output/staged_directory.hpp"
#include "cpm/physical.hpp"
#include "cpm/reference/cpm_gaussians.hpp"

namespace cpm::reference::study {
namespace {

constexpr double kDeg = std::numbers::pi / 180;
// The scenario (docs/estimation.md "The transformation study").
constexpr double kOriginLat = -33.8888, kOriginLon = 151.1873;  // any origin: the study is planar
constexpr double kSensingX = 100, kSensingY = 100;              // facing East
constexpr double kReceiverX0 = 0, kReceiverY = 75, kReceiverSpeed = 2;
constexpr int kObjects = 20;
constexpr double kObjectSpacing = 5;  // objects at 5, 10, .., 100 m along the sensing x axis
constexpr double kObjectSigmaPos = 0.5, kObjectSigmaYawDeg = 6;
constexpr double kIrsuSigmaPos = 0.005;
constexpr double kPeriod = 0.1;                     // 10 Hz
constexpr std::int64_t kStartMs = 720'000'000'000;  // a TimestampIts in 2026
constexpr double kChi2_95_2d = 5.991464547107979;   // -2 ln 0.05

double sq(double x) { return x * x; }

struct Axes {
  double major, minor;  // 1-sigma semi-axes (m)
};
Axes axes(const Pose& p) {
  const double a = p.cov(0, 0), b = p.cov(0, 1), c = p.cov(1, 1);
  const double m = (a + c) / 2, d = std::sqrt(sq((a - c) / 2) + sq(b));
  return {std::sqrt(std::max(0.0, m + d)), std::sqrt(std::max(0.0, m - d))};
}
double semi_major95(const Pose& p) { return confidence::k2_95 * axes(p).major; }
double area95(const Pose& p) {
  const auto ax = axes(p);
  return std::numbers::pi * kChi2_95_2d * ax.major * ax.minor;
}

/// KL(p || q) of the planar (x, y) marginals.
double kl2(const Pose& p, const Pose& q) {
  const Mat<2> sp = p.cov.topLeftCorner<2, 2>(), sq_ = q.cov.topLeftCorner<2, 2>();
  const Mat<2> qi = sq_.inverse();
  const Vec<2> d = q.mean.head<2>() - p.mean.head<2>();
  return 0.5 * ((qi * sp).trace() + d.dot(qi * d) - 2 + std::log(sq_.determinant() / sp.determinant()));
}

// ------------------------------------------------------------------ the sensing side --

/// The CPM the sensing station sends, in the SI model of cpm::physical: its own pose estimate and the
/// objects as its sensors see them (in its body frame, rotated East/North for v2).
template <class C>
C sensing_cpm(Case c, const Setting& s, std::int64_t now_ms, const LocalFrame& local) {
  constexpr int version = std::is_same_v<C, physical::v1::Cpm> ? 1 : 2;
  C m;
  const bool rsu = c == Case::v2i;
  m.station_id = rsu ? 1001 : 2002;
  if constexpr (version == 1) m.station_type = *physical::station_type(rsu ? "roadSideUnit" : "passengerCar");
  m.timestamp_ms = now_ms;
  const auto g = local.to_wgs84(kSensingX, kSensingY);
  const double sp = rsu ? kIrsuSigmaPos : s.sigma_pos_m;
  m.reference_position.latitude_deg = g.latitude_deg;
  m.reference_position.longitude_deg = g.longitude_deg;
  m.reference_position.covariance_m2 = {{sp * sp, 0.0, 0.0, sp * sp}};
  const double heading_deg = 90;  // East
  if (rsu) {
    m.originating_rsu = physical::OriginatingRsu{.intersection_id = 1};
  } else {
    m.originating_vehicle.emplace();
    m.originating_vehicle->heading_deg = heading_deg;
    m.originating_vehicle->heading_sigma_deg = s.sigma_heading_deg;
  }
  // v2 objects are East/North; v1 vehicle objects stay in the body frame (and a v1 RSU's are East/North).
  const double rot = (version == 2 && !rsu) ? (90 - heading_deg) * kDeg : 0;
  for (int k = 1; k <= kObjects; ++k) {
    const double bx = kObjectSpacing * k, by = 0;
    const double x = std::cos(rot) * bx - std::sin(rot) * by, y = std::sin(rot) * bx + std::cos(rot) * by;
    typename decltype(m.objects)::value_type o;
    o.id = k;
    o.position = {.x_m = x, .y_m = y, .sigma_m = {kObjectSigmaPos, kObjectSigmaPos}};
    o.yaw_deg = rot / kDeg;
    o.yaw_sigma_deg = kObjectSigmaYawDeg;
    o.classes = {{.name = "vehicle/passengerCar", .confidence = 0.9}};  // the same name in both versions
    m.objects.push_back(std::move(o));
  }
  return m;
}

Bytes encode_cpm(Case c, int version, const Setting& s, std::int64_t now_ms, const LocalFrame& local) {
  auto m = version == 1 ? physical::to_message(sensing_cpm<physical::v1::Cpm>(c, s, now_ms, local))
                        : physical::to_message(sensing_cpm<physical::v2::Cpm>(c, s, now_ms, local));
  if (!m) throw std::runtime_error("transform study: the sensing CPM cannot be built: " + m.error->to_string());
  auto e = encode(*m.message);
  if (!e.bytes) throw std::runtime_error("transform study: the sensing CPM does not encode: " + e.error->to_string());
  return *e.bytes;
}

}  // namespace

const char* to_string(Case c) { return c == Case::v2i ? "v2i" : "v2v"; }

std::vector<Setting> settings(int test) {
  if (test == 1) return {{0.25, 0.05}, {0.25, 0.5}, {0.25, 1.0}, {0.25, 1.5}, {0.25, 2.0}};
  if (test == 2) return {{0.005, 0.5}, {0.25, 0.5}, {0.5, 0.5}, {0.75, 0.5}, {1.0, 0.5}};
  throw std::invalid_argument("--test: " + std::to_string(test) + " is not a test of the study (1 or 2)");
}

std::vector<Row> simulate(int test, Case c, int cpm_version, double duration_s, std::vector<std::size_t>* cpm_bytes) {
  const auto sets = settings(test);
  const LocalFrame local(kOriginLat, kOriginLon);
  const auto steps = static_cast<std::int64_t>(std::floor(duration_s / kPeriod + 1e-9));
  std::vector<Row> rows;
  rows.reserve(static_cast<std::size_t>(steps + 1) * sets.size() * kObjects);
  for (std::int64_t step = 0; step <= steps; ++step) {
    const double t = static_cast<double>(step) * kPeriod;
    for (std::size_t si = 0; si < sets.size(); ++si) {
      const auto& s = sets[si];
      const Bytes bytes = encode_cpm(c, cpm_version, s, kStartMs + step * 100, local);
      if (cpm_bytes) cpm_bytes->push_back(bytes.size());
      // The receiving side: only the bytes cross.
      const auto d = decode(bytes);
      if (!d.message)
        throw std::runtime_error("transform study: the receiver cannot decode the CPM at t = " + std::to_string(t));
      const auto g = cpm_gaussians(*d.message, local);
      if (!g) throw std::runtime_error("transform study: " + g.error->to_string());
      const Pose receiver =
          make_pose(kReceiverX0 + kReceiverSpeed * t, kReceiverY, 0, s.sigma_pos_m, s.sigma_heading_deg);
      for (const auto& o : g.value->objects) {
        Row r;
        r.test = test;
        r.study_case = c;
        r.t_s = t;
        r.object = o.id.value_or(0);
        r.setting = si;
        r.receiver = receiver;
        r.sensing = g.value->frame;
        r.object_pose = o.pose;
        r.sigma_p_pos = std::sqrt(o.pose.cov(0, 0));
        r.sigma_p_heading_deg = std::sqrt(o.pose.cov(2, 2)) / kDeg;
        r.sigma_s_pos = std::sqrt(r.sensing.cov(0, 0));
        r.sigma_s_heading_deg = std::sqrt(r.sensing.cov(2, 2)) / kDeg;
        r.sigma_r_pos = s.sigma_pos_m;
        r.sigma_r_heading_deg = s.sigma_heading_deg;
        r.result = transform_unscented(r.receiver, r.sensing, r.object_pose);
        rows.push_back(std::move(r));
      }
    }
  }
  return rows;
}

namespace {

// ------------------------------------------------------------------ output files --

using Staging = output::StagedDirectory;

std::string csv(const std::vector<Row>& rows) {
  std::string out =
      "test,case,t_s,object,px,py,sx,sy,stheta_deg,rx,ry,rtheta_deg,sigma_p_pos,sigma_p_heading_deg,sigma_s_pos,"
      "sigma_s_heading_deg,sigma_r_pos,sigma_r_heading_deg,mean_x,mean_y,cov_xx,cov_xy,cov_yy\n";
  char buf[512];
  for (const auto& r : rows) {
    std::snprintf(buf, sizeof buf,
                  "%d,%s,%.1f,%d,%.6f,%.6f,%.6f,%.6f,%.9g,%.6f,%.6f,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.6f,%.6f,%.9g,%"
                  ".9g,%.9g\n",
                  r.test, to_string(r.study_case), r.t_s, r.object, r.object_pose.mean(0), r.object_pose.mean(1),
                  r.sensing.mean(0), r.sensing.mean(1), r.sensing.mean(2) / kDeg, r.receiver.mean(0),
                  r.receiver.mean(1), r.receiver.mean(2) / kDeg, r.sigma_p_pos, r.sigma_p_heading_deg, r.sigma_s_pos,
                  r.sigma_s_heading_deg, r.sigma_r_pos, r.sigma_r_heading_deg, r.result.mean(0), r.result.mean(1),
                  r.result.cov(0, 0), r.result.cov(0, 1), r.result.cov(1, 1));
    out += buf;
  }
  return out;
}

double mean_of(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? 0 : s / static_cast<double>(v.size());
}

/// Spearman rank correlation (no ties in our use: distinct distances).
double spearman(const std::vector<double>& a, const std::vector<double>& b) {
  auto ranks = [](const std::vector<double>& v) {
    std::vector<std::size_t> idx(v.size());
    for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = i;
    std::sort(idx.begin(), idx.end(), [&](auto x, auto y) { return v[x] < v[y]; });
    std::vector<double> r(v.size());
    for (std::size_t i = 0; i < idx.size(); ++i) r[idx[i]] = static_cast<double>(i);
    return r;
  };
  const auto ra = ranks(a), rb = ranks(b);
  const double n = static_cast<double>(a.size());
  double d2 = 0;
  for (std::size_t i = 0; i < a.size(); ++i) d2 += sq(ra[i] - rb[i]);
  return 1 - 6 * d2 / (n * (n * n - 1));
}

/// Rows at the three receiver positions of the figures: start, middle, end.
std::vector<double> figure_times(double duration_s) {
  const double mid = std::round(duration_s / 2 / kPeriod) * kPeriod;
  return {0, mid, std::floor(duration_s / kPeriod + 1e-9) * kPeriod};
}
bool at(double t, double u) { return std::abs(t - u) < 1e-6; }

struct Comparison {
  double max_mean_error_m = 0, max_mean_error_in_se = 0, max_axis_rel_error = 0, max_kl = 0, mean_kl = 0;
  nlohmann::json json() const {
    return {{"max_mean_error_m", max_mean_error_m},
            {"max_mean_error_in_monte_carlo_standard_errors", max_mean_error_in_se},
            {"max_axis_relative_error", max_axis_rel_error},
            {"max_kl_monte_carlo_to_method", max_kl},
            {"mean_kl_monte_carlo_to_method", mean_kl}};
  }
};

void compare(Comparison& c, const Pose& method, const Pose& mc, std::size_t n, std::size_t count) {
  const Vec<2> d = method.mean.head<2>() - mc.mean.head<2>();
  // Standard error of the MC mean along the error's direction.
  const double se = std::sqrt(
      std::max(1e-30, d.norm() > 0 ? d.normalized().dot(mc.cov.topLeftCorner<2, 2>() * d.normalized()) : mc.cov(0, 0)) /
      static_cast<double>(n));
  c.max_mean_error_m = std::max(c.max_mean_error_m, d.norm());
  c.max_mean_error_in_se = std::max(c.max_mean_error_in_se, d.norm() / se);
  const auto am = axes(method), ac = axes(mc);
  c.max_axis_rel_error =
      std::max({c.max_axis_rel_error, std::abs(am.major / ac.major - 1), std::abs(am.minor / ac.minor - 1)});
  const double kl = kl2(mc, method);
  c.max_kl = std::max(c.max_kl, kl);
  c.mean_kl += kl / static_cast<double>(count);
}

/// Fraction of samples inside the Gaussian's 95 % ellipse, and their mean NEES (2 for a true fit).
std::pair<double, double> coverage_nees(const std::vector<Vec<3>>& samples, const Pose& g) {
  const Mat<2> inv = g.cov.topLeftCorner<2, 2>().inverse();
  std::size_t inside = 0;
  double nees = 0;
  for (const auto& s : samples) {
    const Vec<2> d = s.head<2>() - g.mean.head<2>();
    const double e = d.dot(inv * d);
    inside += e <= kChi2_95_2d;
    nees += e;
  }
  const double n = static_cast<double>(samples.size());
  return {static_cast<double>(inside) / n, nees / n};
}

std::string ellipse_points(const Pose& p, int points = 60) {
  // 95 % ellipse: mean + k2 * L * (cos, sin), L L^T = cov.
  const Mat<2> l = psd_sqrt<2>(p.cov.topLeftCorner<2, 2>());
  std::string out;
  char buf[64];
  for (int i = 0; i <= points; ++i) {
    const double a = 2 * std::numbers::pi * i / points;
    const Vec<2> v = p.mean.head<2>() + confidence::k2_95 * l * Vec<2>(std::cos(a), std::sin(a));
    std::snprintf(buf, sizeof buf, "%.4f %.4f\n", v(0), v(1));
    out += buf;
  }
  return out + "\n";
}

std::string setting_label(int test, const Setting& s) {
  char buf[96];
  if (test == 1)
    std::snprintf(buf, sizeof buf, "sigma_{heading} %.2f deg (sigma_{pos} %.3g m)", s.sigma_heading_deg, s.sigma_pos_m);
  else
    std::snprintf(buf, sizeof buf, "sigma_{pos} %.3g m (sigma_{heading} %.2g deg)", s.sigma_pos_m, s.sigma_heading_deg);
  return buf;
}

void run_gnuplot(const Options& o, Staging& st, const std::string& script) {
  output::run_gnuplot(st, o.gnuplot, script);
}

}  // namespace

Outputs run(const Options& o, const std::filesystem::path& dir) {
  if (o.cpm_version != 1 && o.cpm_version != 2)
    throw std::invalid_argument("--cpm-version: " + std::to_string(o.cpm_version) + " (1 or 2)");
  if (!(o.duration_s >= 0) || o.duration_s > 600) throw std::invalid_argument("--duration: 0 .. 600 s");
  if (o.monte_carlo_samples < 100) throw std::invalid_argument("--samples: at least 100");
  const auto sets = settings(o.test);
  Staging st(dir, "transform study");

  // The requested study, its other case (for "V2I less than V2V" and the figures) and the other test
  // (for "heading bloats more than position"), all through CPMs.
  std::vector<std::size_t> bytes;
  const Case other = o.study_case == Case::v2i ? Case::v2v : Case::v2i;
  const int other_test = o.test == 1 ? 2 : 1;
  const auto rows = simulate(o.test, o.study_case, o.cpm_version, o.duration_s, &bytes);
  const auto rows_other = simulate(o.test, other, o.cpm_version, o.duration_s);
  const auto rows_other_test = simulate(other_test, o.study_case, o.cpm_version, o.duration_s);
  st.write("ellipses.csv", csv(rows));

  nlohmann::json sum;
  sum["study"] = {{"test", o.test},
                  {"case", to_string(o.study_case)},
                  {"cpm_version", o.cpm_version},
                  {"duration_s", o.duration_s},
                  {"cpm_rate_hz", 1 / kPeriod},
                  {"rows", rows.size()},
                  {"cpms_encoded_and_decoded", bytes.size()},
                  {"cpm_bytes_mean", mean_of(std::vector<double>(bytes.begin(), bytes.end()))},
                  {"objects", kObjects},
                  {"sensing_pose_global", {kSensingX, kSensingY, 0}},
                  {"receiver_start_global", {kReceiverX0, kReceiverY, 0}},
                  {"receiver_speed_mps", kReceiverSpeed}};

  // Per setting: the ellipse sizes (95 %), over every row.
  auto per_setting = [&](const std::vector<Row>& rs, std::size_t si, auto metric) {
    std::vector<double> v;
    for (const auto& r : rs)
      if (r.setting == si) v.push_back(metric(r.result));
    return v;
  };
  nlohmann::json js = nlohmann::json::array();
  for (std::size_t si = 0; si < sets.size(); ++si) {
    const auto a = per_setting(rows, si, semi_major95);
    js.push_back({{"receiver_sigma_pos_m", sets[si].sigma_pos_m},
                  {"receiver_sigma_heading_deg", sets[si].sigma_heading_deg},
                  {"mean_semi_major_95_m", mean_of(a)},
                  {"max_semi_major_95_m", *std::max_element(a.begin(), a.end())},
                  {"mean_area_95_m2", mean_of(per_setting(rows, si, area95))}});
  }
  sum["settings"] = js;

  // Claim 1: heading uncertainty bloats the ellipses more than position uncertainty does, over the
  // ranges of Table I: growth of the mean semi-major axis from the smallest to the largest setting.
  {
    const auto& t1 = o.test == 1 ? rows : rows_other_test;
    const auto& t2 = o.test == 1 ? rows_other_test : rows;
    const double h0 = mean_of(per_setting(t1, 0, semi_major95)), h4 = mean_of(per_setting(t1, 4, semi_major95));
    const double p0 = mean_of(per_setting(t2, 0, semi_major95)), p4 = mean_of(per_setting(t2, 4, semi_major95));
    sum["claims"]["heading_bloats_more_than_position"] = {{"holds", h4 / h0 > p4 / p0 && h4 > p4},
                                                          {"case", to_string(o.study_case)},
                                                          {"test1_mean_semi_major_95_m_at_0.05_and_2_deg", {h0, h4}},
                                                          {"test2_mean_semi_major_95_m_at_0.005_and_1_m", {p0, p4}},
                                                          {"test1_growth", h4 / h0},
                                                          {"test2_growth", p4 / p0}};
  }
  // Claim 2: V2I ellipses are smaller than V2V ones, row by row (same time, object, setting).
  {
    const auto& v2i = o.study_case == Case::v2i ? rows : rows_other;
    const auto& v2v = o.study_case == Case::v2i ? rows_other : rows;
    std::size_t smaller = 0;
    std::vector<double> ratio;
    for (std::size_t i = 0; i < v2i.size() && i < v2v.size(); ++i) {
      const double a = area95(v2i[i].result), b = area95(v2v[i].result);
      smaller += a < b;
      ratio.push_back(b / a);
    }
    const double frac = static_cast<double>(smaller) / static_cast<double>(ratio.size());
    sum["claims"]["v2i_smaller_than_v2v"] = {{"holds", frac == 1.0},
                                             {"fraction_of_rows_v2i_area_smaller", frac},
                                             {"mean_area_ratio_v2v_to_v2i", mean_of(ratio)},
                                             {"rows_compared", ratio.size()}};
  }
  // Claim 3: ellipses grow with the object's distance (from the sensing station; here also from the
  // receiver, which stays behind the objects).
  {
    std::size_t groups = 0, monotone = 0;
    std::vector<double> rho;
    for (std::size_t i = 0; i + kObjects <= rows.size(); i += kObjects) {
      std::vector<double> dist, size;
      for (int k = 0; k < kObjects; ++k) {
        const auto& r = rows[i + k];
        dist.push_back(std::hypot(r.object_pose.mean(0), r.object_pose.mean(1)));
        size.push_back(semi_major95(r.result));
      }
      ++groups;
      bool up = true;
      for (int k = 1; k < kObjects; ++k) up &= size[k] > size[k - 1];
      monotone += up;
      rho.push_back(spearman(dist, size));
    }
    const double frac = static_cast<double>(monotone) / static_cast<double>(groups);
    sum["claims"]["growth_with_distance"] = {{"holds", mean_of(rho) > 0.9},
                                             {"fraction_of_cpms_strictly_increasing", frac},
                                             {"mean_spearman_distance_vs_semi_major", mean_of(rho)}};
  }

  // Beyond the paper 1: the unscented transform and the linearisation against Monte Carlo, at the
  // figures' three receiver positions.
  {
    Comparison ut, lin;
    const auto times = figure_times(o.duration_s);
    std::vector<const Row*> sel;
    for (const auto& r : rows)
      for (double t : times)
        if (at(r.t_s, t)) sel.push_back(&r);
    std::uint64_t seed = o.seed;
    for (const Row* r : sel) {
      const Pose mc = transform_monte_carlo(r->receiver, r->sensing, r->object_pose, o.monte_carlo_samples, seed++);
      compare(ut, r->result, mc, o.monte_carlo_samples, sel.size());
      compare(lin, transform_linearised(r->receiver, r->sensing, r->object_pose), mc, o.monte_carlo_samples,
              sel.size());
    }
    sum["beyond_the_paper"]["methods_vs_monte_carlo"] = {{"rows", sel.size()},
                                                         {"monte_carlo_samples", o.monte_carlo_samples},
                                                         {"unscented", ut.json()},
                                                         {"linearised", lin.json()}};
  }

  // Beyond the paper 2: where the Gaussian stops describing the true distribution. V2V, the receiver
  // farthest back (t = 0), the farthest object; both CAVs' heading sigma swept past what a CPM can carry
  // (AngleConfidence ends at 12.5 deg at 95 %, sigma 6.4 deg), so these go through the transformation
  // directly. Coverage: the fraction of Monte Carlo samples inside the UT's 95 % ellipse.
  const std::vector<double> sweep = {0.5, 1, 2, 4, 6, 8, 10, 15, 20, 30};
  const double banana_sigma = 15;
  std::vector<Vec<3>> banana_small, banana_large;
  Pose banana_small_ut, banana_large_ut, banana_small_lin, banana_large_lin;
  {
    nlohmann::json jv = nlohmann::json::array();
    std::optional<double> shape_breaks, ut_breaks, lin_breaks;
    for (double sh : sweep) {
      const Pose receiver = make_pose(kReceiverX0, kReceiverY, 0, 0.25, sh);
      const Pose sensing = make_pose(kSensingX, kSensingY, 0, 0.25, sh);
      const Pose object = make_pose(kObjectSpacing * kObjects, 0, 0, kObjectSigmaPos, kObjectSigmaYawDeg);
      const auto samples =
          monte_carlo_samples(receiver, sensing, object, std::max<std::size_t>(o.monte_carlo_samples, 50000),
                              o.seed + 1000 + static_cast<std::uint64_t>(sh * 10));
      const Pose mc = sample_moments(samples);
      const Pose u = transform_unscented(receiver, sensing, object),
                 l = transform_linearised(receiver, sensing, object);
      const auto [cm, nm] = coverage_nees(samples, mc);
      const auto [cu, nu] = coverage_nees(samples, u);
      const auto [cl, nl] = coverage_nees(samples, l);
      // The shape: even the Gaussian with the true mean and covariance misplaces the mass (the banana).
      if (!shape_breaks && std::abs(cm - 0.95) > 0.01) shape_breaks = sh;
      // The moments: a consistent Gaussian has mean NEES 2 over the true distribution.
      if (!ut_breaks && std::abs(nu / 2 - 1) > 0.05) ut_breaks = sh;
      if (!lin_breaks && std::abs(nl / 2 - 1) > 0.05) lin_breaks = sh;
      jv.push_back({{"sigma_heading_deg", sh},
                    {"moment_matched_coverage_95", cm},
                    {"unscented_coverage_95", cu},
                    {"unscented_mean_nees", nu},
                    {"unscented_kl_monte_carlo_to_method", kl2(mc, u)},
                    {"linearised_coverage_95", cl},
                    {"linearised_mean_nees", nl},
                    {"linearised_kl_monte_carlo_to_method", kl2(mc, l)}});
      if (sh == 2) banana_small = samples, banana_small_ut = u, banana_small_lin = l;
      if (sh == banana_sigma) banana_large = samples, banana_large_ut = u, banana_large_lin = l;
    }
    auto opt = [](const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(nullptr); };
    sum["beyond_the_paper"]["gaussian_validity"] = {
        {"what",
         "V2V, receiver at (0, 75), object 100 m ahead of the sensing CAV, both CAVs sigma_pos 0.25 m, "
         "both CAVs' sigma_heading swept; Monte Carlo samples of the true distribution"},
        {"criteria",
         {{"shape",
           "the Gaussian with the samples' own mean and covariance holds 0.95 of them in its 95 % ellipse, "
           "within 0.01"},
          {"moments", "mean NEES of the samples against the method's Gaussian within 5 % of 2"}}},
        {"sweep", jv},
        {"gaussian_shape_breaks_down_at_sigma_heading_deg", opt(shape_breaks)},
        {"unscented_moments_off_at_sigma_heading_deg", opt(ut_breaks)},
        {"linearised_moments_off_at_sigma_heading_deg", opt(lin_breaks)}};
  }

  std::vector<std::string> figures;
  if (o.figures) {
    // Figs 9 / 10: one row per setting; V2I beside V2V, each at the three receiver positions.
    const auto times = figure_times(o.duration_s);
    const auto& v2i = o.study_case == Case::v2i ? rows : rows_other;
    const auto& v2v = o.study_case == Case::v2i ? rows_other : rows;
    std::string dat;
    std::vector<std::pair<double, double>> yrange(sets.size(), {1e300, -1e300});  // per row, for comparable panels
    for (const auto* rs : {&v2i, &v2v})
      for (std::size_t si = 0; si < sets.size(); ++si)
        for (double t : times) {
          for (const auto& r : *rs)
            if (r.setting == si && at(r.t_s, t)) {
              dat += ellipse_points(r.result);
              const double h = confidence::k2_95 * std::sqrt(r.result.cov(1, 1));
              yrange[si].first = std::min(yrange[si].first, r.result.mean(1) - h);
              yrange[si].second = std::max(yrange[si].second, r.result.mean(1) + h);
            }
          dat += "\n";  // two blank lines: next gnuplot index
        }
    const std::string stem = "fig-test" + std::to_string(o.test) + "-ellipses";
    st.write(stem + ".dat", dat);
    auto begin_figure = [&](std::ostringstream& g, const std::string& name, const char* size, std::size_t columns) {
      g << "# " << name
        << ".png: 95 % ellipses of the 20 objects in the receiving CAV's frame (cpm-reference transform-study)\n"
        << "set terminal pngcairo size " << size << "\nset output '" << name << ".png'\n"
        << "set multiplot layout " << sets.size() << "," << columns << " title 'Test " << o.test << " (CPM v"
        << o.cpm_version
        << "): 95 % ellipses of the 20 objects in the receiving CAV frame (x forward, y left; m)' font ',12'\nset "
           "grid\n";
    };
    // Writes the script, runs gnuplot on it, and records the picture.
    auto draw = [&](const std::string& name, const std::string& script) {
      st.write(name + ".gp", script + "unset multiplot\n");
      st.path(name + ".png");
      run_gnuplot(o, st, name + ".gp");
      figures.push_back(name + ".png");
    };
    auto row_yrange = [&](std::size_t si) {
      const double pad = 0.05 * (yrange[si].second - yrange[si].first);
      return "set yrange [" + std::to_string(yrange[si].first - pad) + ":" + std::to_string(yrange[si].second + pad) +
             "]\n";
    };
    // The paper's layout: one panel per setting, V2I beside V2V, the three receiver positions in colour.
    std::ostringstream gp;
    begin_figure(gp, stem, "1500,2100 font 'sans,10'", 2);
    gp << "set xlabel 'x_r (m, forward)'\nset ylabel 'y_r (m, left)'\nset key outside right top font ',8'\n";
    for (std::size_t si = 0; si < sets.size(); ++si) {
      gp << row_yrange(si);
      for (int c = 0; c < 2; ++c) {
        gp << "set title '" << (c == 0 ? "V2I" : "V2V") << ": " << setting_label(o.test, sets[si]) << "'\nplot ";
        for (std::size_t p = 0; p < times.size(); ++p) {
          char buf[200];
          std::snprintf(buf, sizeof buf, "'%s.dat' index %zu with lines lw 1 lc %zu title 'CAV at %.0f m'%s",
                        stem.c_str(), (c * sets.size() + si) * times.size() + p, p + 1,
                        kReceiverX0 + kReceiverSpeed * times[p], p + 1 < times.size() ? ", " : "\n");
          gp << buf;
        }
      }
    }
    draw(stem, gp.str());

    // The same ellipses one receiver position per panel, where the overlaid sets are hard to tell apart.
    const std::string grid = stem + "-by-position";
    std::ostringstream gg;
    begin_figure(gg, grid, "2400,2000 font 'sans,9'", 2 * times.size());
    gg << "unset key\nset xtics 50\n";
    for (std::size_t si = 0; si < sets.size(); ++si) {
      gg << row_yrange(si);
      for (int c = 0; c < 2; ++c)
        for (std::size_t p = 0; p < times.size(); ++p) {
          const std::size_t idx = (c * sets.size() + si) * times.size() + p;
          char buf[256];
          std::snprintf(buf, sizeof buf,
                        "set title \"%s, CAV at x = %.0f m\\n%s\"\nplot '%s.dat' index %zu with lines lw 1 lc %d\n",
                        c == 0 ? "V2I" : "V2V", kReceiverX0 + kReceiverSpeed * times[p],
                        setting_label(o.test, sets[si]).c_str(), stem.c_str(), idx, c == 0 ? 7 : 6);
          gg << buf;
        }
    }
    draw(grid, gg.str());

    // The banana: Monte Carlo samples of the farthest object with the UT and linearised 95 % ellipses.
    std::string bd;
    auto block = [&](const std::vector<Vec<3>>& s, const Pose& u, const Pose& l) {
      char buf[64];
      for (std::size_t i = 0; i < s.size() && i < 4000; ++i) {
        std::snprintf(buf, sizeof buf, "%.4f %.4f\n", s[i](0), s[i](1));
        bd += buf;
      }
      bd += "\n\n" + ellipse_points(u) + "\n" + ellipse_points(l) + "\n";
    };
    block(banana_small, banana_small_ut, banana_small_lin);
    block(banana_large, banana_large_ut, banana_large_lin);
    st.write("fig-banana.dat", bd);
    std::ostringstream bg;
    bg << "# fig-banana.png: where the Gaussian stops describing the transformed object (cpm-reference "
          "transform-study)\n"
       << "set terminal pngcairo size 1500,650 font 'sans,10'\nset output 'fig-banana.png'\n"
       << "set multiplot layout 1,2 title 'V2V, object 100 m ahead of the sensing CAV, receiver 100 m behind it: Monte "
          "Carlo "
          "samples vs 95 % ellipses'\n"
       << "set xlabel 'x_r (m)'\nset ylabel 'y_r (m)'\nset grid\nset key bottom right\n";
    for (int b = 0; b < 2; ++b) {
      // Equal axes show the banana; the narrow 2 deg ellipse needs its x axis stretched.
      bg << (b == 0 ? "set size noratio\n" : "set size ratio -1\n") << "set title 'both CAVs sigma_{heading} "
         << (b == 0 ? 2.0 : banana_sigma) << " deg" << (b == 0 ? " (x stretched)" : "") << "'\n"
         << "plot 'fig-banana.dat' index " << 3 * b
         << " with points pt 7 ps 0.15 lc rgb '#909090' title 'Monte Carlo', "
         << "'' index " << 3 * b + 1 << " with lines lw 2 lc rgb '#0060c0' title 'unscented', "
         << "'' index " << 3 * b + 2 << " with lines lw 2 dt 2 lc rgb '#c03000' title 'linearised'\n";
    }
    draw("fig-banana", bg.str());
  }
  sum["figures"] = figures;
  st.write("summary.json", sum.dump(2) + "\n");
  Outputs out;
  out.files = st.commit();
  out.rows = rows.size();
  return out;
}

}  // namespace cpm::reference::study
