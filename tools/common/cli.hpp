// Command-line parsing shared by the tools (CLI11).
#pragma once
#include <CLI/CLI.hpp>
#include <string>

namespace cpm::tools {

/// A usage error is one line on stderr, "cpm-dump: --format: x not in {...} (--help for usage)",
/// as every other error of the tools (CLI11's default adds a second line).
inline void one_line_usage_errors(CLI::App& app) {
  app.failure_message(
      [](const CLI::App* a, const CLI::Error& e) { return a->get_name() + ": " + e.what() + " (--help for usage)\n"; });
}

}  // namespace cpm::tools
