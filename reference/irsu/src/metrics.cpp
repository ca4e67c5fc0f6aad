#include "cpm/reference/irsu/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>

namespace cpm::reference::irsu {

std::vector<int> associate(const std::vector<TruthState>& truth, const std::vector<Track>& tracks, double gate_m,
                           const std::vector<std::uint64_t>& previous) {
  std::vector<int> out(truth.size(), -1);
  std::vector<bool> used(tracks.size(), false);
  for (std::size_t i = 0; i < truth.size(); ++i) {
    const auto u = static_cast<std::size_t>(truth[i].road_user);
    if (u >= previous.size() || previous[u] == 0) continue;
    for (std::size_t j = 0; j < tracks.size(); ++j)
      if (!used[j] && tracks[j].label == previous[u] && tracks[j].kind == truth[i].kind &&
          (tracks[j].state.head<2>() - truth[i].position_m).norm() <= gate_m) {
        out[i] = static_cast<int>(j);
        used[j] = true;
      }
  }
  std::vector<std::tuple<double, int, int>> pairs;
  for (std::size_t i = 0; i < truth.size(); ++i)
    for (std::size_t j = 0; j < tracks.size(); ++j) {
      if (tracks[j].kind != truth[i].kind) continue;
      const double d = (tracks[j].state.head<2>() - truth[i].position_m).norm();
      if (d <= gate_m) pairs.emplace_back(d, static_cast<int>(i), static_cast<int>(j));
    }
  std::sort(pairs.begin(), pairs.end());
  for (const auto& [d, i, j] : pairs) {
    if (out[i] >= 0 || used[j]) continue;
    out[i] = j;
    used[j] = true;
  }
  return out;
}

MetricsRecorder::MetricsRecorder(const scene::Scenario& scenario, MetricsOptions options)
    : scenario_(&scenario), options_(std::move(options)), rng_(options_.seed) {
  for (const auto& u : scenario.road_users) {
    RoadUserMetrics m;
    m.name = u.name;
    m.kind = u.kind;
    users_.push_back(m);
  }
  farthest_untracked_m_.assign(users_.size(), 0.0);
  last_label_.assign(users_.size(), 0);
}

void MetricsRecorder::add(const Step& step) {
  const auto match = associate(step.truth, step.tracks, options_.gate_m, last_label_);
  // Every step: labels, first tracking, false tracks.
  std::vector<bool> track_used(step.tracks.size(), false);
  for (std::size_t i = 0; i < step.truth.size(); ++i) {
    const auto& t = step.truth[i];
    auto& u = users_[static_cast<std::size_t>(t.road_user)];
    ++u.present_steps;
    const double distance = t.position_m.norm();
    if (match[i] < 0) {
      if (!u.first_tracked_s)
        farthest_untracked_m_[t.road_user] = std::max(farthest_untracked_m_[t.road_user], distance);
      continue;
    }
    track_used[static_cast<std::size_t>(match[i])] = true;
    ++u.tracked_steps;
    const auto label = step.tracks[static_cast<std::size_t>(match[i])].label;
    if (!u.first_tracked_s) {
      u.first_tracked_s = step.t_s;
      u.detection_range_m = distance;
      u.approached = farthest_untracked_m_[t.road_user] > distance + 0.5;
    }
    if (std::find(u.labels.begin(), u.labels.end(), label) == u.labels.end()) u.labels.push_back(label);
    auto& last = last_label_[t.road_user];
    if (last != 0 && last != label) ++u.label_switches;
    last = label;
  }
  track_steps_ += static_cast<int>(step.tracks.size());
  for (bool used : track_used)
    if (!used) ++false_track_steps_;
  for (const auto& c : step.cpms) {
    ++cpms_;
    cpm_bytes_ += c.uper.size();
  }

  // The 1 Hz samples: noisy ground truth against the track that tracks the road user.
  const double phase = std::remainder(step.t_s, options_.sample_period_s);
  if (std::abs(phase) > 1e-6) return;
  std::normal_distribution<double> rtk(0.0, options_.rtk_sigma_m);
  for (std::size_t i = 0; i < step.truth.size(); ++i) {
    const auto& t = step.truth[i];
    const Eigen::Vector2d measured = t.position_m + Eigen::Vector2d(rtk(rng_), rtk(rng_));
    Sample s{step.t_s, t.road_user, measured.norm(), false, 0, 0};
    if (match[i] >= 0) {
      const auto& tr = step.tracks[static_cast<std::size_t>(match[i])];
      const Eigen::Vector2d e = tr.state.head<2>() - measured;
      s.tracked = true;
      s.error_m = e.norm();
      s.nees = e.dot(tr.position_covariance.ldlt().solve(e));
    }
    samples_.push_back(s);
  }
}

namespace {

struct Sums {
  int samples = 0, missed = 0;
  double se = 0, nees = 0;
  void add(bool tracked, double e, double nees_value) {
    ++samples;
    if (!tracked) {
      ++missed;
      return;
    }
    se += e * e;
    nees += nees_value;
  }
  int tracked() const { return samples - missed; }
  double rmse() const { return tracked() ? std::sqrt(se / tracked()) : 0.0; }
  double mean_nees() const { return tracked() ? nees / tracked() : 0.0; }
};

}  // namespace

Metrics MetricsRecorder::finish() const {
  Metrics m;
  Sums all;
  std::vector<Sums> per_user(users_.size());
  const auto& edges = options_.band_edges_m;
  std::vector<Sums> per_band(edges.size() > 1 ? edges.size() - 1 : 0);
  for (const auto& s : samples_) {
    all.add(s.tracked, s.error_m, s.nees);
    per_user[static_cast<std::size_t>(s.road_user)].add(s.tracked, s.error_m, s.nees);
    for (std::size_t b = 0; b + 1 < edges.size(); ++b)
      if (s.distance_m >= edges[b] && s.distance_m < edges[b + 1]) per_band[b].add(s.tracked, s.error_m, s.nees);
  }
  for (std::size_t b = 0; b < per_band.size(); ++b)
    m.bands.push_back(
        {edges[b], edges[b + 1], per_band[b].samples, per_band[b].missed, per_band[b].rmse(), per_band[b].mean_nees()});
  m.samples = all.samples, m.missed = all.missed, m.rmse_m = all.rmse(), m.mean_nees = all.mean_nees();
  m.road_users = users_;
  for (std::size_t i = 0; i < users_.size(); ++i) {
    auto& u = m.road_users[i];
    u.samples = per_user[i].samples, u.missed = per_user[i].missed;
    u.rmse_m = per_user[i].rmse(), u.mean_nees = per_user[i].mean_nees();
  }
  m.false_track_steps = false_track_steps_;
  m.track_steps = track_steps_;
  m.cpms = cpms_;
  m.cpm_bytes = cpm_bytes_;
  return m;
}

}  // namespace cpm::reference::irsu
