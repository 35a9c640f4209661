#pragma once

#include "protocol/messages.hpp"
#include "session/core/control_lease.hpp"
#include "team/core/control_loop.hpp"

#include <caf/all.hpp>

#include <map>
#include <optional>
#include <string>

namespace flockxr::actors {

// Message tags between the session, its members (one operator actor per browser) and the team.
using join_atom = caf::atom_constant<caf::atom("join")>;        ///< (join, member, Hello) -> member id (0: refused)
using leave_atom = caf::atom_constant<caf::atom("leave")>;      ///< (leave, member id)
using control_atom = caf::atom_constant<caf::atom("control")>;  ///< (control, member id, TakeControl)
using target_atom = caf::atom_constant<caf::atom("target")>;    ///< (target, member id, UserTarget)
using goal_atom = caf::atom_constant<caf::atom("goal")>;        ///< (goal, member id, FinalGoal)
using tick_atom = caf::atom_constant<caf::atom("tick")>;        ///< periodic work of an actor
using frame_atom = caf::atom_constant<caf::atom("frame")>;      ///< (frame, Frame): bytes for a browser
using marker_atom = caf::atom_constant<caf::atom("marker")>;    ///< (marker, optional<Marker>): to the team
using final_atom = caf::atom_constant<caf::atom("final")>;      ///< (final, Vector3d): the goal, to the team

/// A session's settings.
struct SessionConfig {
  std::string name = "default";
  /// The token each role must present (an empty token admits anyone in that role).
  std::map<session::Role, std::string> tokens;
  double lease_stale_after_s = 2.0;
  /// Period of the control status broadcast and lease expiry [s]; 0: only on (tick).
  double status_period_s = 1.0;
};

/// The session actor: members with roles, the control lease, and the gate between the
/// browsers' commands and the team. Every refusal reaches the member as an Error frame with
/// its reason; every change of control reaches every member as a ControlStatus frame.
/// `team` receives (marker, optional<Marker>) and (final, goal): no marker means hold.
caf::behavior session_actor(caf::event_based_actor* self, SessionConfig config, caf::actor team);

}  // namespace flockxr::actors

CAF_ALLOW_UNSAFE_MESSAGE_TYPE(flockxr::protocol::Hello)
CAF_ALLOW_UNSAFE_MESSAGE_TYPE(flockxr::protocol::TakeControl)
CAF_ALLOW_UNSAFE_MESSAGE_TYPE(flockxr::protocol::UserTarget)
CAF_ALLOW_UNSAFE_MESSAGE_TYPE(flockxr::protocol::FinalGoal)
CAF_ALLOW_UNSAFE_MESSAGE_TYPE(flockxr::protocol::Frame)
CAF_ALLOW_UNSAFE_MESSAGE_TYPE(std::optional<flockxr::team::Marker>)
CAF_ALLOW_UNSAFE_MESSAGE_TYPE(Eigen::Vector3d)
