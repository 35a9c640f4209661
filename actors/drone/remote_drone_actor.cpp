#include "drone/remote_drone_actor.hpp"

#include "drone/core/heading.hpp"

#include <caf/actor_system.hpp>
#include <caf/stateful_actor.hpp>
#include <caf/typed_event_based_actor.hpp>

namespace flockxr::actors {
namespace {

struct RemoteDroneState {
  RemoteDroneConfig config;
  team_actor team;
  map_actor map;
  drone::HeadingRule heading;
};

remote_drone_actor::behavior_type remote_drone_fn(remote_drone_actor::stateful_pointer<RemoteDroneState> self,
                                                  RemoteDroneConfig config, team_actor team, map_actor map) {
  self->state.config = std::move(config);
  self->state.team = std::move(team);
  self->state.map = std::move(map);
  return {
      [self](odom_atom, const sim::DroneState& state, double stamp_s) {
        self->state.heading.on_odometry(state.yaw_rad);
        self->send(self->state.team, odom_atom::value, self->state.config.index, state, stamp_s);
      },
      [self](cloud_atom, const Cloud& cloud, const Eigen::Isometry3d& pose) {
        self->send(self->state.map, cloud_atom::value, cloud, pose);
      },
      [self](lost_atom) { self->send(self->state.team, lost_atom::value, self->state.config.index); },
      [self](command_atom, sim::DroneCommand command) {
        command.yaw_rad = self->state.heading.heading(command);
        if (self->state.config.send_command) self->state.config.send_command(command);
      },
  };
}

}  // namespace

remote_drone_actor spawn_remote_drone(caf::actor_system& system, RemoteDroneConfig config, team_actor team, map_actor map) {
  return system.spawn(remote_drone_fn, std::move(config), std::move(team), std::move(map));
}

}  // namespace flockxr::actors
