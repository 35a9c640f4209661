#pragma once

#include "drone/remote_drone_interface.hpp"

#include <caf/fwd.hpp>

#include <functional>
#include <string>

namespace flockxr::actors {

/// A drone that flies outside the server (over DDS): its link delivers what it sends.
struct RemoteDroneConfig {
  std::size_t index = 0;  ///< its slot in the team
  std::string id = "drone0";
  /// Sends a command set-point to the drone (the link's writer; must not block).
  std::function<void(const sim::DroneCommand&)> send_command;
};

/// Spawns the actor of a remote drone: the link hands it (odom, DroneState, stamp), (cloud,
/// Cloud, Isometry3d) and (lost); it forwards them to the team as (odom, index, ...) / (lost,
/// index) and to the map, and writes the team's (command, DroneCommand) to the drone with the
/// heading of drone::HeadingRule (the team law's yaw, else toward the commanded motion).
remote_drone_actor spawn_remote_drone(caf::actor_system& system, RemoteDroneConfig config, team_actor team, map_actor map);

}  // namespace flockxr::actors
