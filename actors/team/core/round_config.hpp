#pragma once

#include "team/core/control_loop.hpp"

#include <Eigen/Core>

#include <cstddef>
#include <string>
#include <vector>

namespace flockxr::team {

/// Rates and limits of the closed loop (the scenario's `loop:` block).
struct LoopConfig {
  double control_rate_hz = 50.0;   ///< team loop (paper: 50 Hz)
  double replan_period_s = 2.0;    ///< planner period (paper: every 2 s)
  /// Replan early when the user force's direction turns by more than this [deg] or its
  /// magnitude changes by more than replan_force_change_n since the last plan; 0 switches a
  /// trigger off.
  double replan_force_angle_deg = 30.0;
  double replan_force_change_n = 0.5;
  /// A replan starts on the current plan at p_r (continuous plans) unless the barycentre is
  /// farther than this from it; then it starts from the barycentre [m].
  double replan_from_team_m = 1.0;
  double max_duration_s = 180.0;   ///< a run gives up after this [s]
  double goal_tolerance_m = 0.5;   ///< the barycentre within this of the goal ends a run [m]
};

/// Everything a control round needs to know: the loop's laws and rates, the planner's
/// altitude band, the goal and the team's drones.
struct RoundConfig {
  ControlLoopConfig control;
  LoopConfig loop;
  /// The planner's altitude band [m]: a replan starts inside it.
  double z_min_m = 0.3;
  double z_max_m = 3.0;
  Eigen::Vector3d goal = Eigen::Vector3d::Zero();  ///< final goal G [m]
  std::size_t drones = 3;                          ///< drone slots, indexed from 0
  std::vector<std::string> drone_ids;              ///< their names in TeamState (default drone<i>)
  double publish_rate_hz = 50.0;   ///< TeamState reports per second (every round at 50 Hz)
  double voxel_refresh_s = 0.25;   ///< how often the local copy of the map near the team is renewed [s]
  double voxel_radius_m = 6.0;     ///< its radius around the barycentre [m]
  /// Drones silent for longer than this are lost [s]: the team goes on without them.
  double drone_timeout_s = 1.0;
};

}  // namespace flockxr::team
