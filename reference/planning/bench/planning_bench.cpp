// Replanning against the 10 Hz budget (docs/benchmarks.md): a 60 m x 20 m grid at 0.2 m, 72
// headings, a straight two-lane road with a pedestrian in the own lane that takes a lane change
// into the (costly) opposite lane. First 200 replans from starts along the lane, timed one by one
// (median, p95, expansions), forward only and with reversing, then Google Benchmark's per-call
// figures.
// Usage: cpm_planning_bench [--replans N] [benchmark options]
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <vector>

#include "cpm/reference/planning/hybrid_astar.hpp"

namespace {

using cpm::reference::planning::Grid;
using cpm::reference::planning::HybridAStar;
using cpm::reference::planning::Plan;
using cpm::reference::planning::Pose2;

constexpr double kRes = 0.2, kLane = 3.5, kBloat = 1.17;
constexpr double kRoadLow = 6.5;  // the own lane [6.5, 10), the opposite one [10, 13.5)
constexpr double kOwnLane = kRoadLow + kLane / 2;
const Pose2 kGoal{55, kOwnLane, 0};

// As the cost map gives it: outside the road and the pedestrian (0.4 m) bloated by the footprint
// circles' radius, lethal; the opposite lane costly.
Grid road() {
  Grid g(300, 100, kRes);
  for (int j = 0; j < g.height(); ++j)
    for (int i = 0; i < g.width(); ++i) {
      const double x = (i + 0.5) * kRes, y = (j + 0.5) * kRes;
      std::uint8_t c = y >= kRoadLow + kLane ? 100 : 0;
      if (y < kRoadLow + kBloat || y > kRoadLow + 2 * kLane - kBloat) c = Grid::kLethal;
      if (std::hypot(x - 30, y - kOwnLane) <= 0.4 + kBloat) c = Grid::kLethal;
      g.set(i, j, c);
    }
  return g;
}

Pose2 start_of(int k) { return {5 + 0.05 * k, kOwnLane + 0.1 * std::sin(0.3 * k), 0.02 * std::cos(0.7 * k)}; }

// The wall clock counts the other jobs of a shared machine too; this thread's CPU time does not.
double thread_cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}

double percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(std::min<double>(v.size() - 1, std::ceil(q * v.size()) - 1))];
}

void replans(int n, bool reverse) {
  const Grid g = road();
  cpm::reference::planning::HybridAStarOptions o;
  o.reverse = reverse;
  HybridAStar planner(o);
  planner.plan(g, start_of(0), kGoal);  // warm: the buffers
  std::vector<double> ms, cpu_ms, expansions;
  int failed = 0;
  double length = 0;
  for (int k = 0; k < n; ++k) {
    const double c0 = thread_cpu_ms();
    const auto t0 = std::chrono::steady_clock::now();
    const Plan p = planner.plan(g, start_of(k), kGoal);
    const auto t1 = std::chrono::steady_clock::now();
    cpu_ms.push_back(thread_cpu_ms() - c0);
    ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
    expansions.push_back(p.expansions);
    failed += !p.found;
    length += p.length_m;
  }
  std::printf("replans %d, %s (failed %d), mean length %.1f m\n", n, reverse ? "Reeds-Shepp" : "forward", failed,
              length / n);
  std::printf("  wall ms:    median %.2f, p95 %.2f, max %.2f\n", percentile(ms, 0.5), percentile(ms, 0.95),
              *std::max_element(ms.begin(), ms.end()));
  std::printf("  cpu ms:     median %.2f, p95 %.2f, max %.2f\n", percentile(cpu_ms, 0.5), percentile(cpu_ms, 0.95),
              *std::max_element(cpu_ms.begin(), cpu_ms.end()));
  std::printf("  expansions: median %.0f, p95 %.0f, max %.0f\n", percentile(expansions, 0.5),
              percentile(expansions, 0.95), *std::max_element(expansions.begin(), expansions.end()));
}

void BM_Replan(benchmark::State& state) {
  const Grid g = road();
  HybridAStar planner;
  int k = 0;
  long expansions = 0;
  for (auto _ : state) {
    const Plan p = planner.plan(g, start_of(k++ % 200), kGoal);
    if (!p.found) state.SkipWithError(p.failure.c_str());
    expansions += p.expansions;
    benchmark::DoNotOptimize(p.path.data());
  }
  state.counters["expansions"] =
      benchmark::Counter(static_cast<double>(expansions), benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_Replan)->Unit(benchmark::kMillisecond);

void BM_Smooth(benchmark::State& state) {
  const Grid g = road();
  HybridAStar planner;
  const Plan p = planner.plan(g, start_of(0), kGoal);
  for (auto _ : state) {
    auto out = cpm::reference::planning::smooth(p.path, g, planner.options().footprint);
    benchmark::DoNotOptimize(out.data());
  }
  state.counters["poses"] = static_cast<double>(p.path.size());
}
BENCHMARK(BM_Smooth)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  int n = 200;
  if (argc > 2 && std::strcmp(argv[1], "--replans") == 0) {
    n = std::atoi(argv[2]);
    for (int i = 1; i + 2 < argc; ++i) argv[i] = argv[i + 2];
    argc -= 2;
  }
  if (n > 0)
    for (bool reverse : {false, true}) replans(n, reverse);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  return 0;
}
