// printf into a std::string, for the rows of a run's CSV and gnuplot files: one short line each.
#pragma once
#include <algorithm>
#include <cstdio>
#include <string>

namespace cpm::output {

/// `fmt` formatted with `args`, cut at 255 characters (a row of numbers is far shorter).
template <class... Args>
std::string format(const char* fmt, Args... args) {
  char buf[256];
  const int n = std::snprintf(buf, sizeof buf, fmt, args...);
  return std::string(buf, static_cast<std::size_t>(std::max(0, std::min<int>(n, sizeof buf - 1))));
}

}  // namespace cpm::output
