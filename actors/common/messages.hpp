#pragma once

// The messages between FlockXR's actors: tags (atoms) and the payload types they carry.
// Every payload is local to one process (CAF_ALLOW_UNSAFE_MESSAGE_TYPE: never serialised);
// bulky ones travel as shared_ptr<const T> so that a message never copies a cloud or a map.

#include "map/core/change_journal.hpp"
#include "map/core/distance_field.hpp"
#include "planner/core/planner.hpp"
#include "protocol/messages.hpp"
#include "sim/core/drone_dynamics.hpp"
#include "team/core/control_loop.hpp"

#include <Eigen/Geometry>
#include <caf/all.hpp>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace flockxr::actors {

// Session and members.
using join_atom = caf::atom_constant<caf::atom("join")>;        ///< (join, member, Hello) -> member id (0: refused)
using leave_atom = caf::atom_constant<caf::atom("leave")>;      ///< (leave, member id)
using control_atom = caf::atom_constant<caf::atom("control")>;  ///< (control, member id, TakeControl)
using target_atom = caf::atom_constant<caf::atom("target")>;    ///< (target, member id, UserTarget)
using goal_atom = caf::atom_constant<caf::atom("goal")>;        ///< (goal, member id, FinalGoal)
using frame_atom = caf::atom_constant<caf::atom("frame")>;      ///< (frame, Frame): bytes for browsers
using snapshot_atom = caf::atom_constant<caf::atom("snapshot")>;  ///< (snapshot) -> Frame: the map for a new member
using pose_atom = caf::atom_constant<caf::atom("pose")>;        ///< (pose, member id, MemberPose)
using drone_action_atom = caf::atom_constant<caf::atom("droneact")>;  ///< (drone_action, member id, DroneAction)
using members_atom = caf::atom_constant<caf::atom("members")>;  ///< (members): the session relays poses
using notice_atom = caf::atom_constant<caf::atom("notice")>;    ///< (notice, text): a fault the admins must hear of
using replay_atom = caf::atom_constant<caf::atom("replay")>;    ///< (replay, member id, ReplayControl): a replay's viewer

// Team, drones, map, planner.
using tick_atom = caf::atom_constant<caf::atom("tick")>;        ///< an actor's periodic work
using marker_atom = caf::atom_constant<caf::atom("marker")>;    ///< (marker, optional<Marker>): none holds the team
using final_atom = caf::atom_constant<caf::atom("final")>;      ///< (final, Vector3d): the final goal G
using odom_atom = caf::atom_constant<caf::atom("odom")>;        ///< (odom, index, DroneState, stamp [s, steady clock])
using lost_atom = caf::atom_constant<caf::atom("lost")>;        ///< (lost, index): the drone's link fell silent
using command_atom = caf::atom_constant<caf::atom("command")>;  ///< (command, DroneCommand)
using cloud_atom = caf::atom_constant<caf::atom("cloud")>;      ///< (cloud, Cloud, Isometry3d)
using window_atom = caf::atom_constant<caf::atom("window")>;    ///< (window, lo, hi, unknown_free) -> Field
using voxels_atom = caf::atom_constant<caf::atom("voxels")>;    ///< (voxels, center, radius) -> Voxels
using plan_atom = caf::atom_constant<caf::atom("plan")>;        ///< (plan, PlanRequest) -> Plan
using subscribe_atom = caf::atom_constant<caf::atom("subscribe")>;  ///< (subscribe, actor): deltas to it

/// A drone's point cloud in its body frame [m].
using Cloud = std::shared_ptr<const std::vector<Eigen::Vector3f>>;
/// A distance field window of the map.
using Field = std::shared_ptr<const map::DistanceField>;
/// Occupied voxel centres near a point [m].
using Voxels = std::shared_ptr<const std::vector<Eigen::Vector3d>>;
/// A planner result.
using Plan = std::shared_ptr<const planner::PlanResult>;

}  // namespace flockxr::actors

CAF_ALLOW_UNSAFE_MESSAGE_TYPE(flockxr::protocol::Hello)
CAF_ALLOW_UNSAFE_MESSAGE_TYPE(flockxr::protocol::TakeControl)
CAF_ALLOW_UNSAFE_MESSAGE_TYPE(flockxr::protocol::UserTarget)
CAF_ALLOW_UNSAFE_MESSAGE_TYPE(flockxr::protocol::FinalGoal)
CAF_ALLOW_UNSAFE_MESSAGE_TYPE(flockxr::protocol::MemberPose)
CAF_ALLOW_UNSAFE_MESSAGE_TYPE(flockxr::protocol::DroneAction)
CAF_ALLOW_UNSAFE_MESSAGE_TYPE(flockxr::protocol::ReplayControl)
CAF_ALLOW_UNSAFE_MESSAGE_TYPE(flockxr::protocol::Frame)
CAF_ALLOW_UNSAFE_MESSAGE_TYPE(std::optional<flockxr::team::Marker>)
CAF_ALLOW_UNSAFE_MESSAGE_TYPE(Eigen::Vector3d)
CAF_ALLOW_UNSAFE_MESSAGE_TYPE(Eigen::Isometry3d)
CAF_ALLOW_UNSAFE_MESSAGE_TYPE(flockxr::sim::DroneState)
CAF_ALLOW_UNSAFE_MESSAGE_TYPE(flockxr::sim::DroneCommand)
CAF_ALLOW_UNSAFE_MESSAGE_TYPE(flockxr::planner::PlanRequest)
CAF_ALLOW_UNSAFE_MESSAGE_TYPE(flockxr::actors::Cloud)
CAF_ALLOW_UNSAFE_MESSAGE_TYPE(flockxr::actors::Field)
CAF_ALLOW_UNSAFE_MESSAGE_TYPE(flockxr::actors::Voxels)
CAF_ALLOW_UNSAFE_MESSAGE_TYPE(flockxr::actors::Plan)
