// Map insertion: D455-like clouds (about 19k points, 3 m range) at 0.2 m, with ray casting,
// along a flight through a cluttered scene; one core. Compares our integrator with OctoMap's
// own insertPointCloud, plain and discretised, on the same frames.
#include "map/core/occupancy_map.hpp"
#include "scenes.hpp"

#include <benchmark/benchmark.h>
#include <octomap/OcTree.h>

#include <memory>

namespace {

using flockxr::bench::Frame;

const std::vector<Frame>& frames() {
  static const std::vector<Frame> f = flockxr::bench::flight_frames(200);
  return f;
}

std::size_t points_in(const std::vector<Frame>& fs) {
  std::size_t n = 0;
  for (const auto& f : fs) n += f.points_body.size();
  return n;
}

void BM_MapInsertCloud(benchmark::State& state) {
  const auto& fs = frames();
  auto map = std::make_unique<flockxr::map::OccupancyMap>();
  std::size_t i = 0, points = 0, updated = 0, rays = 0, truncated = 0;
  for (auto _ : state) {
    if (i == fs.size()) {  // a new flight into a fresh map
      state.PauseTiming();
      map = std::make_unique<flockxr::map::OccupancyMap>();
      i = 0;
      state.ResumeTiming();
    }
    const auto report = map->insert_cloud(fs[i].points_body, fs[i].T_I_B);
    benchmark::DoNotOptimize(report.version);
    points += fs[i].points_body.size();
    updated += report.voxels_updated;
    rays += report.scan.rays_cast;
    truncated += report.scan.points_truncated;
    ++i;
  }
  state.SetItemsProcessed(static_cast<int64_t>(points));
  state.counters["points_per_frame"] = static_cast<double>(points_in(fs)) / static_cast<double>(fs.size());
  state.counters["voxels_updated_per_frame"] =
      benchmark::Counter(static_cast<double>(updated), benchmark::Counter::kAvgIterations);
  state.counters["rays_per_frame"] = benchmark::Counter(static_cast<double>(rays), benchmark::Counter::kAvgIterations);
  state.counters["beyond_range_share"] = static_cast<double>(truncated) / static_cast<double>(std::max<std::size_t>(points, 1));
}
BENCHMARK(BM_MapInsertCloud)->Unit(benchmark::kMillisecond)->MinTime(2.0);

void octomap_insert(benchmark::State& state, bool discretize) {
  const auto& fs = frames();
  std::vector<octomap::Pointcloud> clouds(fs.size());
  std::vector<octomap::pose6d> poses;
  for (std::size_t k = 0; k < fs.size(); ++k) {
    for (const auto& p : fs[k].points_body) clouds[k].push_back(p.x(), p.y(), p.z());
    const auto t = fs[k].T_I_B.translation();
    const Eigen::Quaterniond q(fs[k].T_I_B.linear());
    poses.emplace_back(octomath::Vector3(t.x(), t.y(), t.z()), octomath::Quaternion(q.w(), q.x(), q.y(), q.z()));
  }
  auto tree = std::make_unique<octomap::OcTree>(0.2);
  std::size_t i = 0, points = 0;
  for (auto _ : state) {
    if (i == fs.size()) {
      state.PauseTiming();
      tree = std::make_unique<octomap::OcTree>(0.2);
      i = 0;
      state.ResumeTiming();
    }
    tree->insertPointCloud(clouds[i], octomap::point3d(0, 0, 0), poses[i], 3.0, false, discretize);
    points += clouds[i].size();
    ++i;
  }
  state.SetItemsProcessed(static_cast<int64_t>(points));
}

void BM_OctoMapInsertPointCloud_Plain(benchmark::State& state) { octomap_insert(state, false); }
void BM_OctoMapInsertPointCloud_Discretized(benchmark::State& state) { octomap_insert(state, true); }
BENCHMARK(BM_OctoMapInsertPointCloud_Plain)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_OctoMapInsertPointCloud_Discretized)->Unit(benchmark::kMillisecond)->MinTime(2.0);

}  // namespace
