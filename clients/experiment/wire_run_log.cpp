#include "wire_run_log.hpp"

namespace flockxr::experiment {

RunLog wire_run_log(const sim::Scenario& scenario, const std::vector<WireSample>& samples) {
  RunLog log;
  log.condition = scenario.planner.rho_usr > 0.0 ? Condition::kShared : Condition::kBaseline;
  log.goal = scenario.goal;
  log.planner_clearance_m = scenario.planner.robot_radius_m;
  double start_s = -1.0;
  for (const WireSample& w : samples) {
    if (log.reached_goal || w.drones.empty()) continue;
    if (start_s < 0.0) start_s = w.time_s;
    Sample s;
    s.t_s = w.time_s - start_s;
    s.drones = w.drones;
    for (std::size_t i = 0; i < w.drones.size(); ++i) {
      s.obstacle_distance_m.push_back(scenario.world.distance_to_obstacles(w.drones[i]));
      for (std::size_t j = i + 1; j < w.drones.size(); ++j) s.pair_distance_m.push_back((w.drones[i] - w.drones[j]).norm());
    }
    s.p_bar = w.p_bar;
    s.p_r = w.p_bar;
    s.p_c = w.p_c;
    s.marker = w.marker;
    s.user_force_n = w.user_force_n;
    log.samples.push_back(std::move(s));
    log.time_to_goal_s = log.samples.back().t_s;
    if ((w.p_bar - scenario.goal).norm() <= scenario.loop.goal_tolerance_m) log.reached_goal = true;
  }
  return log;
}

}  // namespace flockxr::experiment
