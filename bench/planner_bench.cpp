// One replan at the paper's settings (0.2 m voxels, h 3 m, dt 1.3 s, rho 1.5, rho_c 0.05,
// rho_usr 35, tau 0.8) with a non-zero user force, over the paper's scene and seeded random
// cluttered scenes. A replan includes the distance field of its window. Counters: p50_ms,
// p99_ms, max_ms over every replan, mean expansions, mean plan cost and the success rate.
#include "planner/core/planner.hpp"
#include "scenes.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <string>
#include <vector>

namespace {

using flockxr::bench::Scene;
using flockxr::planner::PlanRequest;
using flockxr::planner::Planner;

constexpr int kRandomScenes = 24;

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const auto i = static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5);
  return v[std::min(i, v.size() - 1)];
}

/// Plans scenes[first .. last) in turn, one per iteration.
void run_replans(benchmark::State& state, std::size_t first, std::size_t last) {
  const auto& scenes = flockxr::bench::planner_scenes(kRandomScenes);
  const Planner planner;
  std::vector<double> times_ms;
  double expansions = 0.0, cost = 0.0;
  std::size_t successes = 0, plans = 0, i = first;
  for (auto _ : state) {
    const Scene& s = scenes[i];
    PlanRequest r;
    r.start.p = s.start;
    r.final_goal = s.goal;
    r.user_force_n = s.user_force_n;
    const auto t0 = std::chrono::steady_clock::now();
    const auto result = planner.plan(r, *s.map);
    times_ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    benchmark::DoNotOptimize(result.stats.total_cost);
    expansions += static_cast<double>(result.stats.expansions);
    ++plans;
    if (result.ok()) {
      ++successes;
      cost += result.stats.total_cost;
    }
    if (++i == last) i = first;
  }
  state.counters["p50_ms"] = percentile(times_ms, 0.50);
  state.counters["p99_ms"] = percentile(times_ms, 0.99);
  state.counters["max_ms"] = times_ms.empty() ? 0.0 : *std::max_element(times_ms.begin(), times_ms.end());
  state.counters["expansions"] = expansions / static_cast<double>(std::max<std::size_t>(plans, 1));
  state.counters["plan_cost"] = successes ? cost / static_cast<double>(successes) : 0.0;
  state.counters["success_rate"] = static_cast<double>(successes) / static_cast<double>(std::max<std::size_t>(plans, 1));
}

const int registered = [] {
  benchmark::RegisterBenchmark("BM_PlannerReplan/all_scenes", [](benchmark::State& s) {
    run_replans(s, 0, kRandomScenes + 1);
  })->Unit(benchmark::kMillisecond)->MinTime(3.0);
  benchmark::RegisterBenchmark("BM_PlannerReplan/paper", [](benchmark::State& s) { run_replans(s, 0, 1); })
      ->Unit(benchmark::kMillisecond);
  for (int i = 1; i <= kRandomScenes; ++i) {
    const std::string name = "BM_PlannerReplan/random_" + std::to_string(i);
    benchmark::RegisterBenchmark(name.c_str(), [i](benchmark::State& s) {
      run_replans(s, static_cast<std::size_t>(i), static_cast<std::size_t>(i) + 1);
    })->Unit(benchmark::kMillisecond);
  }
  return 0;
}();

}  // namespace
