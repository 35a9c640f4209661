#pragma once

#include "common/messages.hpp"
#include "planner/core/planner_config.hpp"

namespace flockxr::actors {

/// The planner actor: answers (plan, PlanRequest) with a Plan, after asking the map actor for
/// the distance field of the request's search window. Stateless between plans.
caf::behavior planner_actor(caf::event_based_actor* self, planner::PlannerConfig config, caf::actor map);

}  // namespace flockxr::actors
