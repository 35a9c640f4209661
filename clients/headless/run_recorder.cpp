#include "run_recorder.hpp"

#include <fstream>

namespace flockxr::client {

RunRecorder::RunRecorder(const sim::Scenario& scenario) : scenario_(scenario) {
  log_.condition = scenario.planner.rho_usr > 0.0 ? experiment::Condition::kShared : experiment::Condition::kBaseline;
  log_.goal = scenario.goal;
  log_.planner_clearance_m = scenario.planner.robot_radius_m;
}

void RunRecorder::add(double time_s, const std::vector<Eigen::Vector3d>& drones, const Eigen::Vector3d& p_bar,
                      const Eigen::Vector3d& p_c, const Eigen::Vector3d& marker, double user_force_n) {
  if (log_.reached_goal || drones.empty()) return;
  if (start_s_ < 0.0) start_s_ = time_s;
  experiment::Sample s;
  s.t_s = time_s - start_s_;
  s.drones = drones;
  for (std::size_t i = 0; i < drones.size(); ++i) {
    s.obstacle_distance_m.push_back(scenario_.world.distance_to_obstacles(drones[i]));
    for (std::size_t j = i + 1; j < drones.size(); ++j) s.pair_distance_m.push_back((drones[i] - drones[j]).norm());
  }
  s.p_bar = p_bar;
  s.p_r = p_bar;  // the reference on the plan is not on the wire
  s.p_c = p_c;
  s.marker = marker;
  s.user_force_n = user_force_n;
  log_.samples.push_back(std::move(s));
  log_.time_to_goal_s = log_.samples.back().t_s;
  if ((p_bar - scenario_.goal).norm() <= scenario_.loop.goal_tolerance_m) log_.reached_goal = true;
}

experiment::Metrics RunRecorder::metrics() const { return experiment::compute_metrics(log_); }

Result<void> RunRecorder::write_csv(const std::string& path) const {
  std::ofstream out(path);
  if (!out) return io_error("cannot write " + path);
  const auto v = experiment::values(metrics());
  out << "metric,value\n";
  for (std::size_t i = 0; i < v.size(); ++i) out << experiment::kMetricNames[i] << "," << v[i] << "\n";
  if (!out) return io_error("cannot write " + path);
  return {};
}

}  // namespace flockxr::client
