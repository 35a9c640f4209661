#pragma once

#include "common/messages.hpp"
#include "map/core/map_config.hpp"

namespace flockxr::actors {

struct MapActorConfig {
  map::MapConfig map;
  /// How often changes are published to subscribers as one delta frame [s], > 0.
  double publish_period_s = 0.2;
};

/// The map actor: the team's fused OccupancyMap. Inserts every drone's clouds, answers the
/// planner's distance-field windows and the team's neighbourhood queries, and publishes
/// versioned deltas (never the whole map, unless a subscriber fell too far behind) to its
/// subscribers; a snapshot frame on request for a member that joins.
caf::behavior map_actor(caf::event_based_actor* self, MapActorConfig config);

}  // namespace flockxr::actors
