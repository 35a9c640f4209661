#pragma once

#include "drone/drone_interface.hpp"
#include "map/map_interface.hpp"
#include "team/team_interface.hpp"

namespace flockxr::actors {

/// A drone that flies outside the server: a drone_actor that its link (DDS) also feeds with
/// what the drone sends: (odom, DroneState, stamp [s, steady clock]) and (cloud, Cloud,
/// Isometry3d) as the team's and the map's messages without the slot, and (lost) when the link
/// fell silent.
using remote_drone_actor = drone_actor::extend<caf::reacts_to<odom_atom, sim::DroneState, double>,
                                               caf::reacts_to<cloud_atom, Cloud, Eigen::Isometry3d>,
                                               caf::reacts_to<lost_atom>>;

}  // namespace flockxr::actors
