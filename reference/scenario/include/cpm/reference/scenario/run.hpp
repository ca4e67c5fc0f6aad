// cpm-reference scenario: one CAV scenario through the closed loop, written into an output
// directory whole or not at all (reference/scenario/README.md lists the files and columns).
#pragma once
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cpm/reference/scenario/runner.hpp"

namespace cpm::reference::scenario {

struct RunOptions {
  std::uint64_t seed = 0;  ///< RunnerOptions::seed
  std::filesystem::path output;
  bool figures = true;
  std::string gnuplot = "gnuplot";
  /// Each step the planner failed or the CAV had a stop point: why, on stderr.
  bool trace = false;
};

struct RunSummary {
  nlohmann::json metrics;
  std::size_t steps = 0;
  std::vector<std::filesystem::path> files;
};

/// Runs the scenario and writes trajectories.csv, cav_tracks.csv, scene.json, metrics.json,
/// cpm.pcap and (with figures) fig-birdseye.png, fig-costmap.png, fig-speed.png with their
/// gnuplot scripts and data. Throws std::runtime_error (nothing written) when it cannot.
RunSummary run(const Definition& definition, const RunOptions& options);

/// The distance from the CAV's footprint (a rectangle about its centre) to a point.
double footprint_distance(double cx, double cy, double heading_deg, double length_m, double width_m, double px,
                          double py);
/// Whether the segment from a to b passes through a building (a simple polygon).
bool blocked(const std::vector<scene::Building>& buildings, scene::Vec2 a, scene::Vec2 b);

}  // namespace cpm::reference::scenario
