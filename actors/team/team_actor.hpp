#pragma once

#include "common/messages.hpp"
#include "team/core/round_config.hpp"

namespace flockxr::actors {

/// The team actor's configuration is its control round's (sim::round_config makes it from a scenario).
using TeamActorConfig = team::RoundConfig;

/// The team actor: a thin wrapper that moves messages and time in and out of a
/// team::ControlRound. Odometry goes into the round's slots; a round runs as soon as every
/// live drone has reported (at most every half period, and by a fallback timer 1.5 periods
/// after the last round when odometry is late); its commands go to the drones that sent the
/// odometry, its plan requests to the planner and its voxel queries to the map (the answers
/// come back into the round), and its TeamState and PlanPath frames (encoded once) to the
/// session that subscribed with (subscribe, session). (lost, index) from a drone's link takes
/// the drone out of the team at once; its next odometry brings it back.
caf::behavior team_actor(caf::event_based_actor* self, TeamActorConfig config, caf::actor planner, caf::actor map);

}  // namespace flockxr::actors
