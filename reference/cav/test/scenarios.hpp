// The bundled scenarios, for the tests that run the IRSU.
#pragma once
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "cpm/reference/scene.hpp"

namespace cpm::reference::cav::test {

inline scene::Scenario bundled(const std::string& name) {
  std::ifstream f(std::string(CPM_SCENARIOS_DIR) + "/" + name + ".json");
  std::stringstream ss;
  ss << f.rdbuf();
  auto p = scene::parse(ss.str());
  EXPECT_TRUE(p) << name << ": " << (p.error ? p.error->to_string() : "");
  return *p.scenario;
}

}  // namespace cpm::reference::cav::test
