#pragma once

#include "drone/drone_interface.hpp"
#include "map/map_interface.hpp"
#include "planner/planner_interface.hpp"
#include "session/session_actor.hpp"
#include "team/team_interface.hpp"
#include "sim/scenario/scenario.hpp"

#include <caf/all.hpp>

#include <functional>
#include <vector>

namespace flockxr::server {

/// The actors of one session whose drones are simulated in-process.
struct EmbeddedSession {
  actors::live_session_actor session;
  actors::team_actor team;
  actors::map_actor map;
  actors::planner_actor planner;
  std::vector<actors::drone_actor> drones;

  /// Every actor of the session (to stop them all).
  std::vector<caf::actor_addr> all() const;
};

/// Makes the actor of a drone that does not fly in-process (`link: dds`): called with its
/// slot in the team, its spawn, the team and the map; returns the actor (or an invalid one
/// when it cannot, and the drone stays lost).
using RemoteDroneSpawner = std::function<actors::drone_actor(std::size_t index, const sim::DroneSpawn& spawn,
                                                             actors::team_actor team, actors::map_actor map)>;

/// Spawns the map, planner, team, session and one simulated drone per `link: sim` spawn of
/// `scenario` (their sensors see the scenario's world and feed the map) and wires them
/// together; `link: dds` drones come from `remote` (without it they stay lost).
EmbeddedSession spawn_embedded_session(caf::actor_system& system, const sim::Scenario& scenario,
                                       actors::SessionConfig session_config, const RemoteDroneSpawner& remote = {});

/// Sends every actor of `s` an exit (their timers re-arm forever otherwise).
void stop(const EmbeddedSession& s);

}  // namespace flockxr::server
