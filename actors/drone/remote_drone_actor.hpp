#pragma once

#include "common/messages.hpp"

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

/// The actor of a remote drone: the link hands it (odom, DroneState, stamp), (cloud, Cloud,
/// Isometry3d) and (lost); it forwards them to the team as (odom, index, ...) / (lost, index)
/// and to the map, and writes the team's (command, DroneCommand) to the drone with the
/// heading of drone::HeadingRule (the team law's yaw, else toward the commanded motion).
caf::behavior remote_drone_actor(caf::event_based_actor* self, RemoteDroneConfig config, caf::actor team, caf::actor map);

}  // namespace flockxr::actors
