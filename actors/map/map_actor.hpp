#pragma once

#include "map/core/map_config.hpp"
#include "map/map_interface.hpp"

#include <caf/fwd.hpp>

namespace flockxr::actors {

struct MapActorConfig {
  map::MapConfig map;
  /// How often changes are published to subscribers as one delta frame [s], > 0.
  double publish_period_s = 0.2;
};

/// Spawns the map actor: the team's fused OccupancyMap. Inserts every drone's clouds, answers
/// the planner's distance-field windows and the team's neighbourhood queries, and publishes
/// versioned deltas (never the whole map, unless a subscriber fell too far behind) to its
/// subscribers as (broadcast, WireFrame), every publish_period_s; a snapshot frame on request
/// for a member that joins.
map_actor spawn_map(caf::actor_system& system, MapActorConfig config);

}  // namespace flockxr::actors
