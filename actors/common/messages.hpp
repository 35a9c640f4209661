#pragma once

// The messages between the session actor and its members' connections (tags and payloads),
// until the session has its typed interface. Every payload is local to one process
// (CAF_ALLOW_UNSAFE_MESSAGE_TYPE: never serialised).

#include "common/wire_frame.hpp"
#include "protocol/messages.hpp"

#include <caf/all.hpp>

namespace flockxr::actors {

using join_atom = caf::atom_constant<caf::atom("join")>;        ///< (join, member, Hello) -> member id (0: refused)
using leave_atom = caf::atom_constant<caf::atom("leave")>;      ///< (leave, member id)
using control_atom = caf::atom_constant<caf::atom("control")>;  ///< (control, member id, TakeControl)
using target_atom = caf::atom_constant<caf::atom("target")>;    ///< (target, member id, UserTarget)
using goal_atom = caf::atom_constant<caf::atom("goal")>;        ///< (goal, member id, FinalGoal)
using frame_atom = caf::atom_constant<caf::atom("frame")>;      ///< (frame, Frame): bytes for a member's socket
using pose_atom = caf::atom_constant<caf::atom("pose")>;        ///< (pose, member id, MemberPose)
using drone_action_atom = caf::atom_constant<caf::atom("droneact")>;  ///< (drone_action, member id, DroneAction)
using members_atom = caf::atom_constant<caf::atom("members")>;  ///< (members): the session relays poses
using notice_atom = caf::atom_constant<caf::atom("notice")>;    ///< (notice, text): a fault the admins must hear of
using replay_atom = caf::atom_constant<caf::atom("replay")>;    ///< (replay, member id, ReplayControl): a replay's viewer
using tick_atom = caf::atom_constant<caf::atom("tick")>;        ///< the session's periodic status

}  // namespace flockxr::actors

CAF_ALLOW_UNSAFE_MESSAGE_TYPE(flockxr::protocol::Hello)
CAF_ALLOW_UNSAFE_MESSAGE_TYPE(flockxr::protocol::TakeControl)
CAF_ALLOW_UNSAFE_MESSAGE_TYPE(flockxr::protocol::UserTarget)
CAF_ALLOW_UNSAFE_MESSAGE_TYPE(flockxr::protocol::FinalGoal)
CAF_ALLOW_UNSAFE_MESSAGE_TYPE(flockxr::protocol::MemberPose)
CAF_ALLOW_UNSAFE_MESSAGE_TYPE(flockxr::protocol::DroneAction)
CAF_ALLOW_UNSAFE_MESSAGE_TYPE(flockxr::protocol::ReplayControl)
CAF_ALLOW_UNSAFE_MESSAGE_TYPE(flockxr::protocol::Frame)
