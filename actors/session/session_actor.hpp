#pragma once

#include "common/messages.hpp"
#include "session/core/control_lease.hpp"

#include <functional>
#include <map>
#include <optional>
#include <string>

namespace flockxr::actors {

/// A session's settings.
struct SessionConfig {
  std::string name = "default";
  /// The token each role must present (an empty token admits anyone in that role).
  std::map<session::Role, std::string> tokens;
  double lease_stale_after_s = 2.0;
  /// Period of the control status broadcast and lease expiry [s]; 0: only on (tick).
  double status_period_s = 1.0;
  /// Markers and goals outside this box [m] are refused (OutOfGeofence); none: no fence.
  std::optional<std::pair<Eigen::Vector3d, Eigen::Vector3d>> geofence;
  /// The final goal G members see on joining until an operator sets another [m].
  std::optional<Eigen::Vector3d> goal;
  /// Members frames (who is here, their head poses and markers) at most this often [s].
  double members_period_s = 0.1;
  /// Carries out an admin's drone_action (arm, offboard, ... on a px4 drone's autopilot);
  /// returns "" or why it cannot. None: every drone_action is refused.
  std::function<std::string(const protocol::DroneAction&)> drone_action;
};

/// The session actor: members with roles, the control lease, and the gate between the
/// browsers' commands and the team. Every refusal reaches the member as an Error frame with
/// its reason; every change of control reaches every member as a ControlStatus frame.
/// `team` receives (marker, optional<Marker>) and (final, goal): no marker means hold.
/// `map` (may be invalid) gives each new member a snapshot of the map; the session forwards
/// every (frame, Frame) it receives (team state, plans, map deltas, drone reports) to all
/// members. A drone_action is carried out for admins only (config.drone_action); operators
/// and spectators are refused with Unauthorized.
caf::behavior session_actor(caf::event_based_actor* self, SessionConfig config, caf::actor team,
                            caf::actor map);

}  // namespace flockxr::actors

