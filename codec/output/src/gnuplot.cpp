#include "cpm/output/gnuplot.hpp"

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace cpm::output {

void run_gnuplot(const StagedDirectory& dir, const std::string& program, const std::string& script) {
  const std::string cmd = "cd '" + dir.staging().string() + "' && '" + program + "' '" + script + "' 2>gnuplot.log";
  const int rc = std::system(cmd.c_str());
  if (rc != 0) {
    std::ifstream log(dir.staging() / "gnuplot.log");
    std::stringstream ss;
    ss << log.rdbuf();
    std::string msg = ss.str();
    while (!msg.empty() && (msg.back() == '\n' || msg.back() == ' ')) msg.pop_back();
    throw std::runtime_error("gnuplot failed on " + script + " (exit " + std::to_string(rc) +
                             "; install gnuplot-nox or pass --no-figures): " + msg);
  }
}

}  // namespace cpm::output
