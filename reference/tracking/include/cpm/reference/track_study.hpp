// The tracking study: a named scenario simulated from a seed, the GM-PHD filter
// run over its scans, OSPA (c = 100 m, p = 1, on positions) and the cardinality
// error per step, and the three CSV files behind them (docs/tracking.md).
// The command-line front is `cpm-reference track-study --scenario vo-ma-2006 --seed N --output DIR`.
#pragma once
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "cpm/reference/ospa.hpp"

namespace cpm::reference {

struct TrackStudyOptions {
  std::string scenario = "vo-ma-2006";
  std::uint64_t seed = 1;
  std::filesystem::path output;
};

struct TrackStudySummary {
  double mean_ospa;                   ///< m, over the steps
  double mean_abs_cardinality_error;  ///< over the steps
  std::size_t steps;
  std::size_t labels;             ///< distinct labels reported over the run
  double mean_cardinality_error;  ///< signed, |estimate| - |truth|: > 0 false tracks, < 0 misses
  double mean_truth_cardinality;
  std::size_t estimates;  ///< rows of estimates.csv
  double ospa_c;          ///< the OSPA parameters used
  double ospa_p;
};

/// The scenario names run_track_study knows.
std::vector<std::string> track_study_scenarios();

/// Writes truth.csv (header `t,id,x,y`), estimates.csv (header `t,label,x,y`) and ospa.csv (`t,ospa,cardinality_truth,cardinality_estimate`) into options.output (created if missing).
/// Each file is written to a temporary name in the same directory and renamed, so no partial files are left on error.
/// Throws std::invalid_argument for an unknown scenario (message lists the known ones) and std::runtime_error naming the path on I/O failure.
TrackStudySummary run_track_study(const TrackStudyOptions& options);

}  // namespace cpm::reference
