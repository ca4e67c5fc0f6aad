// cpm-reference irsu: one scenario through the reference IRSU, written into an output directory
// whole or not at all (reference/irsu/README.md lists the files and their columns).
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "cpm/reference/irsu/metrics.hpp"
#include "cpm/reference/irsu/pipeline.hpp"
#include "cpm/reference/scene.hpp"

namespace cpm::reference::irsu {

struct RunOptions {
  int cpm_version = 2;
  std::filesystem::path output;
  bool figures = true;
  std::string gnuplot = "gnuplot";
};

struct RunSummary {
  Metrics metrics;
  std::size_t steps = 0;
  std::vector<std::filesystem::path> files;
};

/// Runs the scenario and writes cpm.pcap, truth.csv, detections.csv, tracks.csv, metrics.json
/// and (with figures) fig-camera.png, fig-birdseye.png, fig-error-vs-distance.png with their
/// gnuplot scripts and data. Throws std::runtime_error (nothing written) when it cannot.
RunSummary run(const scene::Scenario& scenario, const RunOptions& options);

}  // namespace cpm::reference::irsu
