#pragma once

#include "map/map_interface.hpp"
#include "planner/core/planner_config.hpp"
#include "planner/planner_interface.hpp"

#include <caf/fwd.hpp>

namespace flockxr::actors {

/// Spawns the planner actor: it answers (plan, PlanRequest) with a Plan, after asking `map`
/// for the distance field of the request's search window. Stateless between plans.
planner_actor spawn_planner(caf::actor_system& system, planner::PlannerConfig config, map_actor map);

}  // namespace flockxr::actors
