#include "planner/planner_actor.hpp"

#include <memory>

namespace flockxr::actors {

caf::behavior planner_actor(caf::event_based_actor* self, planner::PlannerConfig config, caf::actor map) {
  auto core = std::make_shared<const planner::Planner>(config);
  return {
      [=](plan_atom, const planner::PlanRequest& request) -> caf::result<Plan> {
        if (!request.start.p.allFinite()) {
          auto refused = std::make_shared<planner::PlanResult>();
          refused->reason = "start position is not finite";
          return Plan{refused};
        }
        auto promise = self->make_response_promise<Plan>();
        const auto [lo, hi] = core->search_window(request.start.p);
        self->request(map, caf::infinite, window_atom::value, lo, hi, core->config().unknown_is_free)
            .then(
                [=](const Field& field) mutable {
                  promise.deliver(Plan{std::make_shared<const planner::PlanResult>(core->plan(request, *field))});
                },
                [=](caf::error& err) mutable { promise.deliver(std::move(err)); });
        return promise;
      },
  };
}

}  // namespace flockxr::actors
