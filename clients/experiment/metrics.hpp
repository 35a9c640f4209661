#pragma once

#include "mission.hpp"

#include <array>
#include <string>
#include <vector>

namespace flockxr::experiment {

/// The rows of the paper's Table II (plus whether the goal was reached), in table order.
struct Metrics {
  double distance_traveled_m = 0.0;         ///< mean over drones of the path length
  double time_to_goal_s = 0.0;              ///< until the barycentre is within the tolerance
  double mean_velocity_mps = 0.0;           ///< distance_traveled_m / time_to_goal_s
  double min_obstacle_distance_m = 0.0;     ///< drone centre to the true obstacle surfaces
  double min_inter_agent_distance_m = 0.0;  ///< between drone centres
  double mean_user_force_n = 0.0;           ///< mean |F_usr| over the run
  double reached_goal = 0.0;                ///< 1 or 0
  // Route figures (not in Table II): which way the team went and what moved it there.
  /// Signed lateral offset [m] of the barycentre from the straight line start -> goal, the
  /// largest in magnitude over the run (positive to the left of the direction of travel).
  double bar_lateral_m = 0.0;
  /// The same for p_r, the reference on the plan: where the plans went.
  double plan_lateral_m = 0.0;
  /// Largest admittance offset |p_c - p_r| [m]: how far the pull moved the migration point off the plan.
  double max_pull_offset_m = 0.0;
  /// The smallest margin [m] of a drone's distance to the true surfaces over "the planner's
  /// clearance minus the team's spread" (RunLog::planner_clearance_m minus the largest
  /// drone-to-barycentre distance at that instant); negative: some drone came closer than that.
  double min_clearance_margin_m = 0.0;
  /// When the operator took control after the team settled [s] (RunLog::takeover_delay_s).
  double takeover_delay_s = 0.0;
};

/// Row names, as in table.csv.
inline constexpr std::array<const char*, 7> kMetricNames = {
    "distance_traveled_m",        "time_to_goal_s",     "mean_velocity_mps", "min_obstacle_distance_m",
    "min_inter_agent_distance_m", "mean_user_force_n", "reached_goal"};

/// The metric values in kMetricNames order.
std::array<double, 7> values(const Metrics& m);

Metrics compute_metrics(const RunLog& log);

/// Mean and (sample) standard deviation of each metric over runs.
struct MetricSummary {
  std::array<double, 7> mean{};
  std::array<double, 7> stddev{};
};
MetricSummary summarize(const std::vector<Metrics>& runs);

}  // namespace flockxr::experiment
