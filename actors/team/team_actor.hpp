#pragma once

#include "map/map_interface.hpp"
#include "planner/planner_interface.hpp"
#include "team/core/round_config.hpp"
#include "team/team_interface.hpp"

#include <caf/fwd.hpp>

namespace flockxr::actors {

/// The team actor's configuration is its control round's (sim::round_config makes it from a scenario).
using TeamActorConfig = team::RoundConfig;

/// Spawns the team actor: a thin wrapper that moves messages and time in and out of a
/// team::ControlRound. Odometry goes into the round's slots; a round runs as soon as every
/// live drone has reported (at most every half period, and by a fallback timer 1.5 periods
/// after the last round when odometry is late); its commands go to the drones that sent the
/// odometry, its plan requests to `planner` and its voxel queries to `map` (the answers come
/// back into the round), and its TeamState and PlanPath frames (encoded once) to the frame sink
/// that subscribed (the session). (lost, index) from a drone's link takes the drone out of the
/// team at once; its next odometry brings it back.
team_actor spawn_team(caf::actor_system& system, TeamActorConfig config, planner_actor planner, map_actor map);

}  // namespace flockxr::actors
