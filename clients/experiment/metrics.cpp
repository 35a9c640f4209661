#include "metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace flockxr::experiment {

std::array<double, 7> values(const Metrics& m) {
  return {m.distance_traveled_m,        m.time_to_goal_s,    m.mean_velocity_mps, m.min_obstacle_distance_m,
          m.min_inter_agent_distance_m, m.mean_user_force_n, m.reached_goal};
}

Metrics compute_metrics(const RunLog& log) {
  Metrics m;
  if (log.samples.empty()) return m;
  const std::size_t n = log.samples.front().drones.size();
  double length = 0.0;
  for (std::size_t k = 1; k < log.samples.size(); ++k)
    for (std::size_t i = 0; i < n; ++i) length += (log.samples[k].drones[i] - log.samples[k - 1].drones[i]).norm();
  m.distance_traveled_m = length / static_cast<double>(n);
  m.time_to_goal_s = log.time_to_goal_s;
  m.mean_velocity_mps = m.time_to_goal_s > 0 ? m.distance_traveled_m / m.time_to_goal_s : 0.0;
  double min_obstacle = std::numeric_limits<double>::infinity(), min_pair = min_obstacle, force = 0.0;
  m.min_clearance_margin_m = std::numeric_limits<double>::infinity();
  for (const Sample& s : log.samples) {
    double spread = 0.0;  // the team's: its farthest drone from the barycentre
    for (const auto& p : s.drones) spread = std::max(spread, (p - s.p_bar).norm());
    for (double d : s.obstacle_distance_m) {
      min_obstacle = std::min(min_obstacle, d);
      m.min_clearance_margin_m = std::min(m.min_clearance_margin_m, d - (log.planner_clearance_m - spread));
    }
    for (double d : s.pair_distance_m) min_pair = std::min(min_pair, d);
    force += s.user_force_n;
  }
  m.min_obstacle_distance_m = min_obstacle;
  m.min_inter_agent_distance_m = min_pair;
  m.mean_user_force_n = force / static_cast<double>(log.samples.size());
  m.reached_goal = log.reached_goal ? 1.0 : 0.0;

  const Eigen::Vector3d start = log.samples.front().p_bar;
  Eigen::Vector2d along = (log.goal - start).head<2>();
  if (along.norm() > 1e-9) along.normalize();
  const Eigen::Vector2d left(-along.y(), along.x());
  auto widest = [&](double& keep, const Eigen::Vector3d& p) {
    const double lateral = left.dot((p - start).head<2>());
    if (std::abs(lateral) > std::abs(keep)) keep = lateral;
  };
  m.takeover_delay_s = log.takeover_delay_s;
  for (const Sample& s : log.samples) {
    widest(m.bar_lateral_m, s.p_bar);
    widest(m.plan_lateral_m, s.p_r);
    m.max_pull_offset_m = std::max(m.max_pull_offset_m, (s.p_c - s.p_r).norm());
  }
  return m;
}

MetricSummary summarize(const std::vector<Metrics>& runs) {
  MetricSummary s;
  if (runs.empty()) return s;
  for (const Metrics& m : runs) {
    const auto v = values(m);
    for (std::size_t i = 0; i < v.size(); ++i) s.mean[i] += v[i] / static_cast<double>(runs.size());
  }
  if (runs.size() > 1) {
    for (const Metrics& m : runs) {
      const auto v = values(m);
      for (std::size_t i = 0; i < v.size(); ++i) s.stddev[i] += (v[i] - s.mean[i]) * (v[i] - s.mean[i]);
    }
    for (double& x : s.stddev) x = std::sqrt(x / static_cast<double>(runs.size() - 1));
  }
  return s;
}

}  // namespace flockxr::experiment
