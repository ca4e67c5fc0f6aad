// The CAV's chain for the tests: the IRSU's CPMs over the V2X link, received, and perceived
// by a CAV at a given (parked) pose with the localisation error model.
#pragma once
#include <functional>
#include <vector>

#include "cpm/reference/cav/link.hpp"
#include "cpm/reference/cav/localisation.hpp"
#include "cpm/reference/cav/perception.hpp"
#include "cpm/reference/cav/reception.hpp"
#include "cpm/reference/irsu/pipeline.hpp"

namespace cpm::reference::cav::test {

struct ChainOptions {
  int cpm_version = 2;
  Eigen::Vector3d cav_truth{25, -10, 1.5707963267948966};  ///< parked east of the carpark, facing north
  /// When set, the CAV's true pose over time (e.g. a road user of the scene), else `cav_truth`.
  std::function<Eigen::Vector3d(double)> cav_truth_at;
  PerceptionOptions perception;
  LocalisationOptions localisation;
  LinkOptions link;
  Footprint footprint;
};

struct ChainStep {
  double t_s = 0;
  std::vector<irsu::TruthState> truth;
  Eigen::Vector3d cav_truth = Eigen::Vector3d::Zero();
  Pose cav;  ///< the estimate
  PerceptionStep perception;
};

inline std::vector<ChainStep> run_chain(const scene::Scenario& sc, const ChainOptions& o) {
  irsu::IrsuOptions io;
  io.cpm_version = o.cpm_version;
  irsu::Irsu irsu(sc, io);
  V2xLink link(o.link);
  Localisation loc(o.localisation);
  // The CAV's map frame: here the IRSU's surveyed position, so that it is the scene frame.
  const LocalFrame local(io.latitude_deg, io.longitude_deg);
  Perception perception(o.perception);
  std::vector<ChainStep> out;
  while (!irsu.done()) {
    irsu::Step s = irsu.step();
    for (const auto& c : s.cpms) link.send(c, io, s.t_s + 0.002);
    std::vector<Reception> rx;
    for (const auto& f : link.deliver(s.t_s)) {
      auto r = receive(f.frame, local);
      EXPECT_TRUE(r) << r.error->to_string();
      if (r) rx.push_back(std::move(*r.value));
    }
    ChainStep c;
    c.t_s = s.t_s;
    c.truth = std::move(s.truth);
    c.cav_truth = o.cav_truth_at ? o.cav_truth_at(s.t_s) : o.cav_truth;
    c.cav = loc.estimate(s.t_s, c.cav_truth);
    c.perception = perception.step(s.t_s, rx, c.cav, o.footprint);
    out.push_back(std::move(c));
  }
  return out;
}

/// The track of class `cls` nearest `p` within `gate_m`, or null.
inline const Track* nearest(const PerceptionStep& s, RoadUserClass cls, const Eigen::Vector2d& p, double gate_m) {
  const Track* best = nullptr;
  for (const auto& t : s.tracks)
    if (t.cls == cls && (t.state.head<2>() - p).norm() < gate_m &&
        (!best || (t.state.head<2>() - p).norm() < (best->state.head<2>() - p).norm()))
      best = &t;
  return best;
}

}  // namespace cpm::reference::cav::test
