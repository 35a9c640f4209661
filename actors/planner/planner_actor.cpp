#include "planner/planner_actor.hpp"

#include <caf/actor_system.hpp>
#include <caf/typed_event_based_actor.hpp>
#include <caf/stateful_actor.hpp>

#include <memory>

namespace flockxr::actors {
namespace {

struct PlannerState {
  std::shared_ptr<const planner::Planner> core;
  map_actor map;
};

planner_actor::behavior_type planner_impl(planner_actor::stateful_pointer<PlannerState> self, planner::PlannerConfig config,
                                          map_actor map) {
  self->state.core = std::make_shared<const planner::Planner>(config);
  self->state.map = std::move(map);
  return {
      [self](plan_atom, const planner::PlanRequest& request) -> caf::result<Plan> {
        if (!request.start.p.allFinite()) {
          auto refused = std::make_shared<planner::PlanResult>();
          refused->reason = "start position is not finite";
          return Plan{refused};
        }
        auto promise = self->make_response_promise<Plan>();
        auto core = self->state.core;  // the plan is computed on the answer, by this core
        const auto [lo, hi] = core->search_window(request.start.p);
        self->request(self->state.map, caf::infinite, window_atom::value, lo, hi, core->config().unknown_is_free)
            .then(
                [=](const Field& field) mutable {
                  promise.deliver(Plan{std::make_shared<const planner::PlanResult>(core->plan(request, *field))});
                },
                [=](caf::error& err) mutable { promise.deliver(std::move(err)); });
        return promise;
      },
  };
}

}  // namespace

planner_actor spawn_planner(caf::actor_system& system, planner::PlannerConfig config, map_actor map) {
  return system.spawn(planner_impl, std::move(config), std::move(map));
}

}  // namespace flockxr::actors
