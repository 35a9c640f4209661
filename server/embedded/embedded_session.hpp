#pragma once

#include "session/session_actor.hpp"
#include "sim/scenario/scenario.hpp"

#include <caf/all.hpp>

#include <vector>

namespace flockxr::server {

/// The actors of one session whose drones are simulated in-process.
struct EmbeddedSession {
  caf::actor session;
  caf::actor team;
  caf::actor map;
  caf::actor planner;
  std::vector<caf::actor> drones;

  /// Every actor of the session (to stop them all).
  std::vector<caf::actor> all() const;
};

/// Spawns the map, planner, team, session and one simulated drone per spawn of `scenario`
/// (their sensors see the scenario's world and feed the map) and wires them together.
EmbeddedSession spawn_embedded_session(caf::actor_system& system, const sim::Scenario& scenario,
                                       actors::SessionConfig session_config);

/// Sends every actor of `s` an exit (their timers re-arm forever otherwise).
void stop(const EmbeddedSession& s);

}  // namespace flockxr::server
