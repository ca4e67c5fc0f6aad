// How fast the reference IRSU runs against real time (docs/benchmarks.md): one 100 ms step is a
// lidar scan ray-cast against the scene, two camera images, the detector, the trackers and a CPM.
// Usage: cpm_irsu_bench SCENARIOS_DIR [benchmark options]
#include <benchmark/benchmark.h>

#include <fstream>
#include <sstream>
#include <string>

#include "cpm/reference/irsu/pipeline.hpp"

namespace {

std::string g_dir = ".";

cpm::reference::scene::Scenario load(const std::string& name) {
  std::ifstream f(g_dir + "/" + name + ".json");
  std::stringstream ss;
  ss << f.rdbuf();
  auto p = cpm::reference::scene::parse(ss.str());
  if (!p) throw std::runtime_error(name + ": " + (p.error ? p.error->to_string() : "cannot read"));
  return *p.scenario;
}

// Whole runs, so that every state of the scene (and the trackers' growth) is in the figure.
void BM_IrsuRun(benchmark::State& state, const std::string& name, int version) {
  const auto sc = load(name);
  std::size_t steps = 0;
  for (auto _ : state) {
    cpm::reference::irsu::IrsuOptions o;
    o.cpm_version = version;
    cpm::reference::irsu::Irsu irsu(sc, o);
    while (!irsu.done()) {
      auto s = irsu.step();
      benchmark::DoNotOptimize(s.cpms.data());
      ++steps;
    }
  }
  state.counters["steps"] = benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kAvgIterations);
  // Scene seconds per wall second: one step is 100 ms of scene.
  state.counters["x_real_time"] = benchmark::Counter(static_cast<double>(steps) * 0.1, benchmark::Counter::kIsRate);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && argv[1][0] != '-') {
    g_dir = argv[1];
    for (int i = 1; i + 1 < argc; ++i) argv[i] = argv[i + 1];
    --argc;
  }
  for (const char* n : {"carpark-figure-eight", "carpark-two-pedestrians-car", "carpark-detection-range"})
    for (int v : {1, 2})
      benchmark::RegisterBenchmark((std::string("IrsuRun/") + n + "/v" + std::to_string(v)).c_str(),
                                   [n, v](benchmark::State& s) { BM_IrsuRun(s, n, v); })
          ->Unit(benchmark::kMillisecond)
          ->MinTime(1.0);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  return 0;
}
