// Drawing a run's figures: gnuplot runs a script written into the staging directory, in that
// directory, so that the PNG files it makes are staged with the rest.
#pragma once
#include <string>

#include "cpm/output/staged_directory.hpp"

namespace cpm::output {

/// Runs `program` (a gnuplot) on `script`, a file already written into `dir`. Throws
/// std::runtime_error with gnuplot's own message when it fails or is missing.
void run_gnuplot(const StagedDirectory& dir, const std::string& program, const std::string& script);

}  // namespace cpm::output
