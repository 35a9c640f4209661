#pragma once

#include "map/core/occupancy_map.hpp"
#include "sim/core/world.hpp"

#include <Eigen/Core>

namespace flockxr::test {

/// Fills `map` the way a hovering drone would: depth frames from `at` [m] at `yaw_steps`
/// headings over a full turn, with a noiseless D455-like sensor.
void scan_around(map::OccupancyMap& map, const sim::World& world, const Eigen::Vector3d& at, int yaw_steps = 8);

}  // namespace flockxr::test
