#pragma once

#include "map/map_interface.hpp"
#include "session/core/control_lease.hpp"
#include "session/session_interface.hpp"
#include "session/session_observer.hpp"
#include "team/team_interface.hpp"

#include <Eigen/Core>
#include <caf/fwd.hpp>

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>

namespace flockxr::actors {

/// A session's settings.
struct SessionConfig {
  std::string name = "default";
  /// The token each role must present (empty: none). When any role has one, a role without
  /// a token is refused unless it is in open_roles (session/core/admission.hpp).
  std::map<session::Role, std::string> tokens;
  /// Roles anyone may join without a token although other roles have tokens.
  std::set<session::Role> open_roles;
  /// The holder's lease is free (or goes to a pending requester) this long after its last
  /// keep-alive [s], to the timer's precision (no later than the next message or timer).
  double lease_stale_after_s = 2.0;
  /// A takeover request the holder neither grants nor denies lapses after this [s]; the
  /// requester gets a TakeoverTimedOut error (MAVLink's operator control uses 10 s).
  double takeover_timeout_s = 10.0;
  /// Period of the control status broadcast [s]; 0: only on (tick). Lease deadlines have
  /// their own timer.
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
  /// Sees every broadcast and every member's command (a recorder); none: nobody.
  std::shared_ptr<SessionObserver> observer;
  /// With an observer: a map snapshot for it at the start and this often [s] (a replay rebuilds
  /// the map at a seek from the last snapshot before it and the deltas after it).
  double observer_snapshot_period_s = 10.0;
};

/// Spawns the session actor: members with roles, the control lease, and the gate between the
/// browsers' commands and the team. A join is answered with the member id, or refused with a
/// join_refusal error and its reason (the member's edge shows it as an Error frame). Display
/// names are cleaned and made unique within the session (the member id stays the identity).
/// Every refusal of a command reaches the member as an Error frame with its reason; every change
/// of control reaches every member as a ControlStatus frame. `team` receives (marker, Marker),
/// (hold) when the holder is gone, and (goal, G). `map` (may be invalid) gives each new member a
/// snapshot of the map; the session forwards every (broadcast, WireFrame) it receives (team
/// state, plans, map deltas, drone reports) to all members. A drone_action is carried out for
/// admins only (config.drone_action); operators and spectators are refused with Unauthorized.
/// (notice, text) tells the admins (an Error frame, kInternal) of a fault that leaves the
/// session running, such as a recording that stopped.
live_session_actor spawn_session(caf::actor_system& system, SessionConfig config, team_actor team, map_actor map);

}  // namespace flockxr::actors

