// The paper's numerical study of the object transformation (its Table I),
// through real CPMs: the sensing station (an IRSU in V2I, a CAV in V2V)
// encodes every 100 ms a CPM with 20 static objects; the receiving CAV decodes
// it, turns it into Gaussians (cpm_gaussians) and transforms each object into
// its own frame with the unscented transform. docs/estimation.md describes the
// scenario, the outputs and the figures.
#pragma once
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "cpm/reference/object_transform.hpp"

namespace cpm::reference::study {

enum class Case { v2i, v2v };
const char* to_string(Case c);

/// One sigma setting of Table I: the receiving CAV's pose uncertainty (the sensing CAV's too in V2V).
struct Setting {
  double sigma_pos_m;
  double sigma_heading_deg;
};
/// Test 1: sigma_pos 0.25 m, sigma_heading 0.05 .. 2 deg; test 2: sigma_pos 0.005 .. 1 m, sigma_heading 0.5 deg.
std::vector<Setting> settings(int test);

/// One row of ellipses.csv: inputs as decoded from the CPM, result in the receiver's frame.
struct Row {
  int test = 1;
  Case study_case = Case::v2i;
  double t_s = 0;
  int object = 0;  ///< objectId, 1..20
  std::size_t setting = 0;
  Pose receiver, sensing, object_pose;  ///< the three Gaussians the transformation used
  double sigma_p_pos = 0, sigma_p_heading_deg = 0, sigma_s_pos = 0, sigma_s_heading_deg = 0, sigma_r_pos = 0,
         sigma_r_heading_deg = 0;
  Pose result;  ///< unscented transform
};

struct Options {
  int test = 1;
  Case study_case = Case::v2i;
  int cpm_version = 2;
  double duration_s = 50;  ///< the CAV drives from (0, 75) to (2 * duration, 75)
  std::size_t monte_carlo_samples = 20000;
  std::uint64_t seed = 1;
  bool figures = true;
  std::string gnuplot = "gnuplot";
};

/// Encodes, decodes and transforms every CPM of one (test, case): the rows in time, setting, object order.
/// `cpm_bytes` receives the size of every CPM sent. Throws std::runtime_error if a CPM fails to encode or
/// decode (which would be a codec bug).
std::vector<Row> simulate(int test, Case c, int cpm_version, double duration_s,
                          std::vector<std::size_t>* cpm_bytes = nullptr);

/// The files written into `dir`.
struct Outputs {
  std::vector<std::filesystem::path> files;
  std::size_t rows = 0;
};
/// Writes ellipses.csv, summary.json and (options.figures) the figures with their gnuplot sources into
/// `dir`, which is created if missing. Every file is first written under a temporary name and renamed
/// at the end, so a failure leaves no partial output. Throws std::runtime_error naming the file or the
/// program that failed.
Outputs run(const Options& options, const std::filesystem::path& dir);

}  // namespace cpm::reference::study
