#include "drone/remote_drone_actor.hpp"

#include "drone/core/heading.hpp"

#include <memory>

namespace flockxr::actors {

caf::behavior remote_drone_actor(caf::event_based_actor* self, RemoteDroneConfig config, caf::actor team, caf::actor map) {
  auto heading = std::make_shared<drone::HeadingRule>();
  return {
      [=](odom_atom, const sim::DroneState& state, double stamp_s) {
        heading->on_odometry(state.yaw_rad);
        self->send(team, odom_atom::value, config.index, state, stamp_s);
      },
      [=](cloud_atom, const Cloud& cloud, const Eigen::Isometry3d& pose) { self->send(map, cloud_atom::value, cloud, pose); },
      [=](lost_atom) { self->send(team, lost_atom::value, config.index); },
      [=](command_atom, sim::DroneCommand command) {
        command.yaw_rad = heading->heading(command);
        if (config.send_command) config.send_command(command);
      },
  };
}

}  // namespace flockxr::actors
