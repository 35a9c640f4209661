#pragma once

#include "common/frame_sink_interface.hpp"
#include "common/local_payloads.hpp"
#include "drone/drone_interface.hpp"
#include "team/core/control_loop.hpp"

#include <caf/allowed_unsafe_message_type.hpp>
#include <caf/atom.hpp>
#include <caf/replies_to.hpp>
#include <caf/typed_actor.hpp>

#include <cstddef>

namespace flockxr::actors {

/// (odom, slot, DroneState, stamp [s, steady clock]): a drone's odometry; the team's commands
/// for that slot go back to the sender.
using odom_atom = caf::atom_constant<caf::atom("odom")>;
/// (lost, slot): the drone's link fell silent; its next odometry brings it back.
using lost_atom = caf::atom_constant<caf::atom("lost")>;
/// (marker, Marker): the holder's marker p_u [m] and its velocity [m/s] pull the team.
using marker_atom = caf::atom_constant<caf::atom("marker")>;
/// (hold): no marker any more (control was released or lost): the team holds where it is.
using hold_atom = caf::atom_constant<caf::atom("hold")>;
/// (goal, Vector3d): the final goal G [m] in frame I.
using goal_atom = caf::atom_constant<caf::atom("goal")>;

/// The team: one control round per odometry round of its drones; commands to the drones,
/// plan requests to the planner, voxel queries to the map, and its TeamState and PlanPath
/// frames to the frame sink that subscribed.
using team_actor = caf::typed_actor<
    caf::reacts_to<odom_atom, std::size_t, sim::DroneState, double>,
    caf::reacts_to<lost_atom, std::size_t>,
    caf::reacts_to<marker_atom, team::Marker>,
    caf::reacts_to<hold_atom>,
    caf::reacts_to<goal_atom, Eigen::Vector3d>,
    caf::reacts_to<subscribe_atom, frame_sink_actor>>;

}  // namespace flockxr::actors

/// Local to the session's node (common/local_payloads.hpp).
CAF_ALLOW_UNSAFE_MESSAGE_TYPE(flockxr::team::Marker)
