#include "cpm/reference/gm_phd.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <set>
#include <stdexcept>
#include <string>

namespace cpm::reference {

namespace {

[[noreturn]] void bad(const std::string& what) { throw std::invalid_argument("GM-PHD: " + what); }

// The negated comparisons also reject NaN.
void check_positive(double v, const char* name) {
  if (!(v > 0) || !std::isfinite(v)) bad(std::string(name) + " must be > 0 (got " + std::to_string(v) + ")");
}
void check_non_negative(double v, const char* name) {
  if (!(v >= 0) || !std::isfinite(v)) bad(std::string(name) + " must be >= 0 (got " + std::to_string(v) + ")");
}
void check_probability(double v, const char* name) {
  if (!(v > 0 && v <= 1)) bad(std::string(name) + " must be in (0, 1] (got " + std::to_string(v) + ")");
}

void validate_motion(const MotionModel& m) {
  check_positive(m.period_s, "motion.period_s");
  check_non_negative(m.sigma_v, "motion.sigma_v");
  check_probability(m.p_survival, "motion.p_survival");
}

void validate_sensor(const SensorModel& s) {
  check_positive(s.sigma_position, "sensor.sigma_position");
  check_probability(s.p_detection, "sensor.p_detection");
  check_non_negative(s.clutter_density, "sensor.clutter_density");
  const auto& r = s.region;
  if (!(r.x_min < r.x_max) || !(r.y_min < r.y_max) || !std::isfinite(r.area()))
    bad("sensor.region must have x_min < x_max and y_min < y_max, finite");
}

void validate_birth(const BirthModel& b) {
  check_non_negative(b.birth_rate, "birth.birth_rate");
  check_positive(b.sigma_position, "birth.sigma_position");
  check_positive(b.sigma_velocity, "birth.sigma_velocity");
}

void validate_reduction(const ReductionParameters& r) {
  check_non_negative(r.prune_threshold, "reduction.prune_threshold");
  check_non_negative(r.merge_threshold, "reduction.merge_threshold");
  if (r.max_components < 1) bad("reduction.max_components must be >= 1");
}

constexpr double kTwoPi = 2 * std::numbers::pi;

}  // namespace

void validate(const GmPhdParameters& p) {
  validate_motion(p.motion);
  validate_sensor(p.sensor);
  validate_birth(p.birth);
  validate_reduction(p.reduction);
  check_non_negative(p.extraction_threshold, "extraction_threshold");
  if (p.labels.persistence < 1) bad("labels.persistence must be >= 1");
  if (p.labels.memory < 0) bad("labels.memory must be >= 0");
  check_positive(p.labels.gate, "labels.gate");
  check_positive(p.labels.position_gate, "labels.position_gate");
}

double expected_count(const GmMixture& m) {
  return std::accumulate(m.begin(), m.end(), 0.0, [](double s, const GmComponent& c) { return s + c.weight; });
}

// ---------------------------------------------------------------- predictor

CvPredictor::CvPredictor(const MotionModel& model) : p_s_(model.p_survival) {
  validate_motion(model);
  const double t = model.period_s;
  const Eigen::Matrix2d i2 = Eigen::Matrix2d::Identity();
  f_.setIdentity();
  f_.topRightCorner<2, 2>() = t * i2;
  // Piecewise-constant white acceleration: q = sigma_v^2 G G^T with G = [T^2/2 I; T I].
  Eigen::Matrix<double, 4, 2> g;
  g << t * t / 2 * i2, t * i2;
  q_ = model.sigma_v * model.sigma_v * g * g.transpose();
}

GmComponent CvPredictor::predict(const GmComponent& c, bool survival) const {
  GmComponent out;
  out.weight = survival ? p_s_ * c.weight : c.weight;
  out.mean = f_ * c.mean;
  out.cov = f_ * c.cov * f_.transpose() + q_;
  out.cov = (0.5 * (out.cov + out.cov.transpose())).eval();
  out.label = c.label;
  out.duplicate_steps = c.duplicate_steps;
  return out;
}

GmMixture CvPredictor::predict(const GmMixture& m) const {
  GmMixture out;
  out.reserve(m.size());
  for (const auto& c : m) out.push_back(predict(c));
  return out;
}

// ---------------------------------------------------------------- updater

PhdUpdater::PhdUpdater(const SensorModel& model)
    : p_d_(model.p_detection), clutter_density_(model.clutter_density), region_(model.region) {
  validate_sensor(model);
  h_.setZero();
  h_(0, 0) = h_(1, 1) = 1;
  r_ = model.sigma_position * model.sigma_position * Eigen::Matrix2d::Identity();
}

double PhdUpdater::clutter_intensity(const Measurement& z) const {
  return region_.contains(z) ? clutter_density_ : 0.0;
}

UpdateResult PhdUpdater::update(const GmMixture& predicted, std::span<const Measurement> z) const {
  return update(predicted, z, {});
}

UpdateResult PhdUpdater::update(const GmMixture& predicted, std::span<const Measurement> z,
                                std::span<const MeasurementCovariance> r) const {
  if (!r.empty() && r.size() != z.size())
    throw std::invalid_argument("GM-PHD update: " + std::to_string(r.size()) + " covariances for " +
                                std::to_string(z.size()) + " measurements");
  // Per component, the terms shared by all measurements of one covariance: predicted
  // measurement, innovation covariance, gain, updated covariance (Joseph form, which stays
  // symmetric positive definite). With one R for all they are computed once.
  struct Terms {
    Measurement eta;
    Eigen::Matrix2d s_inv;
    double norm;  // 1 / (2 pi sqrt(det S))
    Eigen::Matrix<double, 4, 2> k;
    TrackCovariance p;
  };
  const TrackCovariance i4 = TrackCovariance::Identity();
  std::vector<Terms> terms(predicted.size());
  auto compute = [&](const Eigen::Matrix2d& rr) {
    for (std::size_t j = 0; j < predicted.size(); ++j) {
      const auto& c = predicted[j];
      Terms& t = terms[j];
      t.eta = h_ * c.mean;
      const Eigen::Matrix2d s = h_ * c.cov * h_.transpose() + rr;
      t.s_inv = s.inverse();
      t.norm = 1.0 / (kTwoPi * std::sqrt(s.determinant()));
      t.k = c.cov * h_.transpose() * t.s_inv;
      const TrackCovariance a = i4 - t.k * h_;
      t.p = a * c.cov * a.transpose() + t.k * rr * t.k.transpose();
      t.p = (0.5 * (t.p + t.p.transpose())).eval();
    }
  };
  if (r.empty()) compute(r_);

  UpdateResult out;
  out.mixture.reserve(predicted.size() * (1 + z.size()));
  for (const auto& c : predicted) {
    GmComponent m = c;
    m.weight = (1 - p_d_) * c.weight;
    if (m.weight > 0) out.mixture.push_back(m);
  }
  out.explained.reserve(z.size());
  std::vector<double> num(predicted.size());
  for (std::size_t i = 0; i < z.size(); ++i) {
    const Measurement& zi = z[i];
    if (!r.empty()) compute(r[i]);
    double sum = 0;
    for (std::size_t j = 0; j < predicted.size(); ++j) {
      const Measurement d = zi - terms[j].eta;
      const double q = terms[j].norm * std::exp(-0.5 * d.dot(terms[j].s_inv * d));
      num[j] = p_d_ * predicted[j].weight * q;
      sum += num[j];
    }
    const double kappa = clutter_intensity(zi);
    const double denom = kappa + sum;
    // A measurement outside the region that no component explains: no term, and it is
    // wholly unexplained (it seeds a birth).
    out.explained.push_back(denom > 0 ? sum / denom : 0.0);
    if (!(denom > 0)) continue;
    for (std::size_t j = 0; j < predicted.size(); ++j) {
      if (!(num[j] > 0)) continue;  // underflow: the term would only be pruned
      GmComponent m;
      m.weight = num[j] / denom;
      m.mean = predicted[j].mean + terms[j].k * (zi - terms[j].eta);
      m.cov = terms[j].p;
      m.label = predicted[j].label;
      m.duplicate_steps = predicted[j].duplicate_steps;
      out.mixture.push_back(m);
    }
  }
  return out;
}

// ---------------------------------------------------------------- birth

MeasurementDrivenBirth::MeasurementDrivenBirth(const BirthModel& model) : model_(model) { validate_birth(model); }

GmMixture MeasurementDrivenBirth::births(std::span<const Measurement> z, std::span<const double> explained,
                                         LabelBook& labels) const {
  return births(z, explained, {}, labels);
}

GmMixture MeasurementDrivenBirth::births(std::span<const Measurement> z, std::span<const double> explained,
                                         std::span<const MeasurementCovariance> r, LabelBook& labels) const {
  if (!r.empty() && r.size() != z.size())
    throw std::invalid_argument("GM-PHD birth: " + std::to_string(r.size()) + " covariances for " +
                                std::to_string(z.size()) + " measurements");
  if (!explained.empty() && explained.size() != z.size())
    throw std::invalid_argument("GM-PHD birth: explained has " + std::to_string(explained.size()) + " values for " +
                                std::to_string(z.size()) + " measurements");
  auto unexplained = [&](std::size_t i) { return explained.empty() ? 1.0 : std::clamp(1 - explained[i], 0.0, 1.0); };
  double total = 0;
  for (std::size_t i = 0; i < z.size(); ++i) total += unexplained(i);
  // Ristic et al. share the expected births among the measurements in proportion to what the
  // filter left unexplained; the floor of 1 keeps one explained measurement from taking all
  // of it when nothing else is unexplained.
  const double scale = model_.birth_rate / std::max(1.0, total);
  TrackCovariance p = TrackCovariance::Zero();
  p.diagonal() << model_.sigma_position * model_.sigma_position, model_.sigma_position * model_.sigma_position,
      model_.sigma_velocity * model_.sigma_velocity, model_.sigma_velocity * model_.sigma_velocity;
  GmMixture out;
  for (std::size_t i = 0; i < z.size(); ++i) {
    const double w = scale * unexplained(i);
    if (!(w > 0)) continue;
    GmComponent c;
    c.weight = w;
    c.mean << z[i](0), z[i](1), 0, 0;
    c.cov = p;
    if (!r.empty()) c.cov.topLeftCorner<2, 2>() = r[i];
    c.label = labels.fresh();
    out.push_back(c);
  }
  return out;
}

// ---------------------------------------------------------------- reduction

GmMixture prune(const GmMixture& m, double threshold) {
  GmMixture out;
  for (const auto& c : m)
    if (c.weight > threshold) out.push_back(c);
  return out;
}

GmMixture merge(const GmMixture& m, double threshold) {
  std::vector<Eigen::LDLT<TrackCovariance>> inv;
  inv.reserve(m.size());
  for (const auto& c : m) inv.emplace_back(c.cov);
  std::vector<bool> done(m.size(), false);
  // Visiting in order of decreasing weight is Table II's "j = argmax w" at every round.
  std::vector<std::size_t> order(m.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return m[a].weight > m[b].weight; });
  GmMixture out;
  for (std::size_t j : order) {
    if (done[j]) continue;
    std::vector<std::size_t> group;
    for (std::size_t i : order) {
      if (done[i]) continue;
      const TrackState d = m[i].mean - m[j].mean;
      if (i == j || d.dot(inv[i].solve(d)) <= threshold) group.push_back(i);
    }
    GmComponent c;
    c.label = m[j].label;
    c.duplicate_steps = m[j].duplicate_steps;
    for (std::size_t i : group) c.weight += m[i].weight, done[i] = true;
    for (std::size_t i : group) c.mean += m[i].weight * m[i].mean;
    c.mean /= c.weight;
    for (std::size_t i : group) {
      const TrackState d = c.mean - m[i].mean;
      c.cov += m[i].weight * (m[i].cov + d * d.transpose());
    }
    c.cov /= c.weight;
    c.cov = (0.5 * (c.cov + c.cov.transpose())).eval();
    out.push_back(c);
  }
  return out;
}

GmMixture cap(const GmMixture& m, std::size_t max_components) {
  GmMixture out = m;
  std::stable_sort(out.begin(), out.end(),
                   [](const GmComponent& a, const GmComponent& b) { return a.weight > b.weight; });
  if (out.size() > max_components) out.resize(max_components);
  return out;
}

GmMixture reduce(const GmMixture& m, const ReductionParameters& p) {
  validate_reduction(p);
  return cap(merge(prune(m, p.prune_threshold), p.merge_threshold), p.max_components);
}

// ---------------------------------------------------------------- extraction and labels

std::vector<ExtractedState> extract_states(const GmMixture& m, double threshold) {
  std::vector<const GmComponent*> above;
  for (const auto& c : m)
    if (c.weight > threshold) above.push_back(&c);
  std::stable_sort(above.begin(), above.end(), [](auto a, auto b) { return a->weight > b->weight; });
  std::vector<ExtractedState> out;
  for (const auto* c : above) {
    // At least one copy: with a threshold below 0.5, round(w) could be 0.
    const long n = std::max(1L, std::lround(c->weight));
    for (long i = 0; i < n; ++i) out.push_back({c->label, c->mean, c->weight, static_cast<int>(i), c->cov});
  }
  return out;
}

LabelBook::LabelBook(const LabelPolicy& policy) : policy_(policy) {
  if (policy.persistence < 1) bad("labels.persistence must be >= 1");
  if (policy.memory < 0) bad("labels.memory must be >= 0");
  check_positive(policy.gate, "labels.gate");
  check_positive(policy.position_gate, "labels.position_gate");
}

void LabelBook::predict_lost(const CvPredictor& predictor) {
  for (auto it = last_.begin(); it != last_.end();) {
    auto& l = it->second;
    if (++l.age > policy_.memory) {
      it = last_.erase(it);
      continue;
    }
    l.mean = predictor.transition() * l.mean;
    l.cov = predictor.transition() * l.cov * predictor.transition().transpose() + predictor.process_noise();
    ++it;
  }
}

TrackLabel LabelBook::nearest_lost(const TrackState& mean, const TrackCovariance& cov,
                                   const std::set<TrackLabel>& used) const {
  // The whole state first: where two targets cross, their velocities tell them apart. Then
  // the position alone: a duplicate carries the velocity of the track it split from, not
  // yet its own.
  auto nearest = [&](int n, double gate) {
    TrackLabel best = 0;
    double best_d = gate;
    for (const auto& [label, l] : last_) {
      if (l.age < 1 || used.count(label)) continue;
      const Eigen::VectorXd d = (mean - l.mean).head(n);
      const Eigen::MatrixXd s = (cov + l.cov).topLeftCorner(n, n);
      const double d2 = d.dot(s.ldlt().solve(d));
      if (d2 <= best_d) best_d = d2, best = label;
    }
    return best;
  };
  const TrackLabel by_state = nearest(4, policy_.gate);
  return by_state != 0 ? by_state : nearest(2, policy_.position_gate);
}

namespace {
std::set<TrackLabel> labels_above(const GmMixture& m, double threshold) {
  std::set<TrackLabel> out;
  for (const auto& c : m)
    if (c.weight > threshold) out.insert(c.label);
  return out;
}
}  // namespace

void LabelBook::resolve_duplicates(GmMixture& m, double threshold) {
  std::map<TrackLabel, std::vector<std::size_t>> by_label;
  for (std::size_t i = 0; i < m.size(); ++i) {
    if (m[i].weight > threshold)
      by_label[m[i].label].push_back(i);
    else
      m[i].duplicate_steps = 0;
  }
  std::set<TrackLabel> used = labels_above(m, threshold);
  auto take = [&](GmComponent& c, TrackLabel l) {
    c.label = l;
    c.duplicate_steps = 0;
    used.insert(l);
  };
  for (auto& [label, idx] : by_label) {
    std::stable_sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) { return m[a].weight > m[b].weight; });
    m[idx[0]].duplicate_steps = 0;
    auto it = copies_.find(label);
    for (std::size_t k = 1; k < idx.size(); ++k) {
      auto& c = m[idx[k]];
      ++c.duplicate_steps;
      // At once: the label that this track's copy had the step before (two targets parting).
      while (it != copies_.end() && !it->second.empty() && used.count(it->second.front()))
        it->second.erase(it->second.begin());
      if (it != copies_.end() && !it->second.empty()) {
        take(c, it->second.front());
        it->second.erase(it->second.begin());
        continue;
      }
      if (c.duplicate_steps < policy_.persistence) continue;
      const TrackLabel lost = nearest_lost(c.mean, c.cov, used);
      take(c, lost != 0 ? lost : fresh());
    }
  }
}

void LabelBook::reidentify(GmMixture& m, double threshold) {
  std::set<TrackLabel> used = labels_above(m, threshold);
  std::map<TrackLabel, TrackLabel> renamed;
  // Heaviest first, so that of two new tracks near one lost label the surer one takes it.
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < m.size(); ++i)
    if (m[i].weight > threshold && !reported_.count(m[i].label)) order.push_back(i);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return m[a].weight > m[b].weight; });
  for (std::size_t i : order) {
    if (renamed.count(m[i].label)) continue;
    const TrackLabel lost = nearest_lost(m[i].mean, m[i].cov, used);
    if (lost == 0) continue;
    renamed[m[i].label] = lost;
    used.insert(lost);
  }
  for (auto& c : m) {
    auto it = renamed.find(c.label);
    if (it != renamed.end()) c.label = it->second;
  }
}

std::vector<ExtractedState> LabelBook::drop_duplicate_labels(std::vector<ExtractedState> states) {
  std::vector<ExtractedState> out;
  std::map<TrackLabel, bool> seen;
  bool skipping = false;
  // extract_states lists components heaviest first, each as copies 0, 1, ...
  for (auto& s : states) {
    if (s.copy == 0) {
      skipping = seen[s.label];
      seen[s.label] = true;
    }
    if (!skipping) out.push_back(s);
  }
  return out;
}

std::vector<ExtractedState> LabelBook::name_copies(std::vector<ExtractedState> states) {
  std::set<TrackLabel> used;
  for (const auto& s : states)
    if (s.copy == 0) used.insert(s.label);
  std::map<TrackLabel, std::vector<TrackLabel>> kept;
  for (auto& s : states) {
    if (s.copy == 0) continue;
    const TrackLabel parent = s.label;
    TrackLabel chosen = 0;
    auto before = copies_.find(parent);
    const std::size_t i = static_cast<std::size_t>(s.copy) - 1;
    if (before != copies_.end() && i < before->second.size() && !used.count(before->second[i]))
      chosen = before->second[i];
    if (chosen == 0) chosen = nearest_lost(s.state, s.cov, used);
    if (chosen == 0) chosen = fresh();
    used.insert(chosen);
    kept[parent].push_back(chosen);
    s.label = chosen;
  }
  copies_ = std::move(kept);  // secondary labels unused this step are forgotten
  return states;
}

void LabelBook::record(const std::vector<ExtractedState>& reported) {
  for (const auto& s : reported) {
    last_[s.label] = Last{s.state, s.cov, 0};
    reported_.insert(s.label);
  }
}

std::vector<ExtractedState> LabelBook::lost(int max_age) const {
  std::vector<ExtractedState> out;
  for (const auto& [label, l] : last_)
    if (l.age >= 1 && l.age <= max_age) out.push_back({label, l.mean, 0.0, 0, l.cov});
  return out;
}

// ---------------------------------------------------------------- filter

GmPhdFilter::GmPhdFilter(const GmPhdParameters& p)
    : p_((validate(p), p)), predictor_(p.motion), updater_(p.sensor), birth_(p.birth), labels_(p.labels) {}

std::vector<TrackEstimate> GmPhdFilter::step(std::span<const Measurement> z) { return step(z, {}); }

std::vector<TrackEstimate> GmPhdFilter::step(std::span<const Measurement> z, std::span<const MeasurementCovariance> r) {
  if (!r.empty() && r.size() != z.size())
    throw std::invalid_argument("GM-PHD step: " + std::to_string(r.size()) + " covariances for " +
                                std::to_string(z.size()) + " measurements");
  GmMixture predicted = predictor_.predict(posterior_);
  // Births come from the previous scan, at its time: the prediction moves them to this scan
  // (without p_S), and this scan's measurement then gives them a velocity.
  for (const auto& b : birth_.births(previous_z_, previous_explained_, previous_r_, labels_))
    predicted.push_back(predictor_.predict(b, false));
  UpdateResult updated = updater_.update(predicted, z, r);
  posterior_ = reduce(updated.mixture, p_.reduction);
  labels_.predict_lost(predictor_);
  labels_.resolve_duplicates(posterior_, p_.extraction_threshold);
  labels_.reidentify(posterior_, p_.extraction_threshold);
  const auto states =
      labels_.name_copies(LabelBook::drop_duplicate_labels(extract_states(posterior_, p_.extraction_threshold)));
  labels_.record(states);
  previous_z_.assign(z.begin(), z.end());
  previous_r_.assign(r.begin(), r.end());
  previous_explained_ = std::move(updated.explained);

  std::vector<TrackEstimate> out;
  out.reserve(states.size());
  for (const auto& s : states) out.push_back({s.label, s.state, s.weight, s.cov});
  std::sort(out.begin(), out.end(), [](const TrackEstimate& a, const TrackEstimate& b) { return a.label < b.label; });
  return out;
}

std::vector<TrackEstimate> GmPhdFilter::coasting(int max_steps) const {
  std::vector<TrackEstimate> out;
  for (const auto& s : labels_.lost(max_steps)) out.push_back({s.label, s.state, 0.0, s.cov});
  return out;
}

}  // namespace cpm::reference
