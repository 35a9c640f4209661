#pragma once

#include "planner/core/planner.hpp"

#include <caf/allowed_unsafe_message_type.hpp>
#include <caf/atom.hpp>
#include <caf/replies_to.hpp>
#include <caf/typed_actor.hpp>

#include <memory>

namespace flockxr::actors {

/// A planner result, shared (local to the session's node: common/local_payloads.hpp).
using Plan = std::shared_ptr<const planner::PlanResult>;

/// (plan, PlanRequest) -> Plan: a motion-primitive plan from the request's start.
using plan_atom = caf::atom_constant<caf::atom("plan")>;

/// The planner: answers (plan, PlanRequest) with a Plan (a refused request: a plan without a
/// trajectory and with its reason; a map that does not answer: that error).
using planner_actor = caf::typed_actor<caf::replies_to<plan_atom, planner::PlanRequest>::with<Plan>>;

}  // namespace flockxr::actors

CAF_ALLOW_UNSAFE_MESSAGE_TYPE(flockxr::planner::PlanRequest)
CAF_ALLOW_UNSAFE_MESSAGE_TYPE(flockxr::actors::Plan)
