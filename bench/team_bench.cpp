// One team step (the paper's eq. 5-6 for every agent, neighbours by grid) for N agents on a
// cubic lattice at d_ref spacing, each with about a hundred neighbours within R = 5 m;
// the per-agent repulsion is given (the map queries are the map's benchmark).
#include "team/core/team_controller.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

namespace {

void BM_TeamStep(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const flockxr::team::TeamConfig config;
  flockxr::team::TeamController team(config);
  std::vector<flockxr::team::AgentState> agents(n);
  const int edge = static_cast<int>(std::ceil(std::cbrt(static_cast<double>(n))));
  for (std::size_t i = 0; i < n; ++i) {
    const int x = static_cast<int>(i) % edge, y = (static_cast<int>(i) / edge) % edge, z = static_cast<int>(i) / (edge * edge);
    agents[i].p = Eigen::Vector3d(x, y, z) * config.desired_distance_m;
  }
  const std::vector<Eigen::Vector3d> repulsion(n, Eigen::Vector3d(0.1, 0.0, 0.0));
  const Eigen::Vector3d p_c = Eigen::Vector3d::Constant(edge * config.desired_distance_m / 2.0);
  std::size_t neighbours = 0;
  for (auto _ : state) {
    const auto commands = team.step(agents, p_c, Eigen::Vector3d(0.2, 0, 0), repulsion, 0.01);
    benchmark::DoNotOptimize(commands.data());
  }
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n && n <= 1000; ++j)
      neighbours += (i != j && (agents[i].p - agents[j].p).norm() <= config.interaction_radius_m);
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * n));
  if (n <= 1000) state.counters["neighbours_per_agent"] = static_cast<double>(neighbours) / static_cast<double>(n);
  state.counters["us_per_agent"] = benchmark::Counter(static_cast<double>(n), benchmark::Counter::kIsIterationInvariantRate |
                                                                                  benchmark::Counter::kInvert);
}
BENCHMARK(BM_TeamStep)->Arg(3)->Arg(100)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);

}  // namespace
