#pragma once

#include "drone/drone_interface.hpp"
#include "map/map_interface.hpp"
#include "sim/core/depth_sensor.hpp"
#include "sim/core/drone_dynamics.hpp"
#include "sim/core/world.hpp"
#include "team/team_interface.hpp"

#include <caf/fwd.hpp>

#include <memory>
#include <string>

namespace flockxr::actors {

/// A drone simulated inside the server.
struct SimDroneConfig {
  std::size_t index = 0;
  std::string id = "drone0";
  sim::DroneState start;
  sim::DroneDynamicsConfig dynamics;
  sim::DepthSensorConfig sensor;
  double rate_hz = 50.0;  ///< dynamics and odometry rate
  std::shared_ptr<const sim::World> world;
  unsigned seed = 1;
};

/// Spawns one simulated drone: it integrates its dynamics toward the last command in fixed
/// steps of 1 / `rate_hz`, due on a fixed grid of the actor's clock (it keeps real time; it
/// catches up when a timer fires late and restarts the grid when more than two steps behind),
/// sends (odom, index, state, stamp) to the team at that rate and its depth cloud to the map at
/// the sensor's rate. A drone without commands hovers where it is.
drone_actor spawn_sim_drone(caf::actor_system& system, SimDroneConfig config, team_actor team, map_actor map);

}  // namespace flockxr::actors
