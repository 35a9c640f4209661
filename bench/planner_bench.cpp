// One replan at the paper's settings (0.2 m voxels, h 3 m, dt 1.3 s, rho 1.5, rho_c 0.05,
// rho_usr 35, tau 0.8) with a non-zero user force, over the paper's scene and seeded random
// cluttered scenes. A replan includes the distance field of its window. Counters: p50_ms,
// p99_ms, max_ms over every replan, mean expansions, mean plan cost and the success rate;
// outside the timing, each scene's plan sampled exactly every 0.05 s: exact_clearance_m, its
// smallest distance to an occupied voxel's surface (the map's cubes, not the planner's field),
// violations, how many of the scenes' plans come closer than the robot radius, and
// untimed_success, how many reach the goal when only the expansions bound the search.
#include "planner/core/planner.hpp"
#include "scenes.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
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

/// The smallest distance [m] of `plan`, sampled every 0.05 s from its start to its end, to the
/// surface of an occupied voxel of `map` (searched within `reach_m`; reach_m when none is nearer).
double exact_clearance(const flockxr::planner::Trajectory& plan, const flockxr::map::OccupancyMap& map, double reach_m) {
  double closest = reach_m;
  const int samples = static_cast<int>(std::floor(plan.duration_s() / 0.05 + 1e-9));
  for (int k = 0; k <= samples + 1; ++k) {
    const double t = std::min(0.05 * k, plan.duration_s());
    if (const auto v = map.nearest_occupied(plan.at(t).p, reach_m)) closest = std::min(closest, v->distance_m);
  }
  return closest;
}

/// Plans scenes[first .. last) in turn, one per iteration.
void run_replans(benchmark::State& state, std::size_t first, std::size_t last) {
  const auto& scenes = flockxr::bench::planner_scenes(kRandomScenes);
  const Planner planner;
  // Outside the timing and bounded by expansions only (so these figures do not depend on the
  // machine's load): each scene's plan, its exact clearance and whether it reached the goal.
  flockxr::planner::PlannerConfig untimed;
  untimed.wall_clock_budget = false;
  const Planner bounded(untimed);
  double clearance = std::numeric_limits<double>::infinity();
  int violations = 0, reached = 0;
  for (std::size_t k = first; k < last; ++k) {
    PlanRequest r;
    r.start.p = scenes[k].start;
    r.final_goal = scenes[k].goal;
    r.user_force_n = scenes[k].user_force_n;
    const auto result = bounded.plan(r, *scenes[k].map);
    reached += result.ok();
    const double radius = planner.config().robot_radius_m;
    const double c = exact_clearance(result.trajectory, *scenes[k].map, radius + 1.0);
    clearance = std::min(clearance, c);
    violations += c < radius - 1e-9;
  }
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
  state.counters["exact_clearance_m"] = clearance;
  state.counters["violations"] = violations;
  state.counters["untimed_success"] = reached;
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
