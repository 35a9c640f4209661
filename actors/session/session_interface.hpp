#pragma once

// The session as its members' edges see it, and what it sends them. These messages cross a
// process boundary once members join from other nodes (issue 18): every element is
// serializable and registered in common/message_types.hpp.

#include "common/frame_sink_interface.hpp"
#include "common/protocol_inspect.hpp"
#include "common/wire_frame.hpp"
#include "protocol/messages.hpp"
#include "session/core/control_lease.hpp"
#include "session/join_refusal.hpp"

#include <caf/atom.hpp>
#include <caf/replies_to.hpp>
#include <caf/typed_actor.hpp>

#include <string>

namespace flockxr::actors {

/// (deliver, WireFrame): a frame for this member's socket.
using deliver_atom = caf::atom_constant<caf::atom("deliver")>;
/// (join, member_actor, Hello) -> member id, or a join_refusal error with its reason.
using join_atom = caf::atom_constant<caf::atom("join")>;
/// (leave, member id): the member's connection closed.
using leave_atom = caf::atom_constant<caf::atom("leave")>;
/// (notice, text): a fault that leaves the session running (a recording that stopped), for its admins.
using notice_atom = caf::atom_constant<caf::atom("notice")>;

/// A member's edge (the gateway of one browser's connection): what the session sends to that
/// member, written to its socket in order.
using member_actor = caf::typed_actor<caf::reacts_to<deliver_atom, WireFrame>>;

/// A session as its members see it, live or a replay. A member joins with its Hello and is
/// then known by its member id; each command is (member id, the member's message). Every
/// refusal of a command reaches the member as an Error frame with its reason.
using session_actor = caf::typed_actor<
    /// Answers the member's id (> 0), or a join_refusal error (join_refusal.hpp) with the reason.
    caf::replies_to<join_atom, member_actor, protocol::Hello>::with<session::MemberId>,
    caf::reacts_to<leave_atom, session::MemberId>,
    /// take_control: the lease operations (acquire, keep-alive, release, takeover, ...).
    caf::reacts_to<session::MemberId, protocol::TakeControl>,
    /// user_target: the holder's marker [m, m/s], to the team.
    caf::reacts_to<session::MemberId, protocol::UserTarget>,
    /// final_goal: the holder's final goal G [m], to the team and every member.
    caf::reacts_to<session::MemberId, protocol::FinalGoal>,
    /// member_pose: the member's head and marker [m], shown to the others; never moves the team.
    caf::reacts_to<session::MemberId, protocol::MemberPose>,
    /// drone_action: an admin's arm, disarm, offboard or hold for one drone's autopilot.
    caf::reacts_to<session::MemberId, protocol::DroneAction>,
    /// replay_control: play, pause, seek, speed of the member's own playback (replays only).
    caf::reacts_to<session::MemberId, protocol::ReplayControl>>;

/// A live session: what its members send, plus what the session's own actors and the server
/// send it: (broadcast, WireFrame) from the team, the map and the drone links goes to every
/// member (frame_sink_actor); (notice, text) tells its admins.
using live_session_actor =
    session_actor::extend<caf::reacts_to<broadcast_atom, WireFrame>, caf::reacts_to<notice_atom, std::string>>;

}  // namespace flockxr::actors
