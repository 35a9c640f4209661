#include "support/scans.hpp"

#include "sim/core/depth_sensor.hpp"
#include "support/clouds.hpp"

#include <cmath>
#include <random>

namespace flockxr::test {

void scan_around(map::OccupancyMap& map, const sim::World& world, const Eigen::Vector3d& at, int yaw_steps) {
  const sim::DepthSensor sensor;
  std::mt19937 rng(1);
  for (int i = 0; i < yaw_steps; ++i) {
    const auto T = pose(at, 2.0 * M_PI * i / yaw_steps);
    map.insert_cloud(sensor.scan(world, T, rng), T);
  }
}

}  // namespace flockxr::test
