#pragma once

#include "sim/core/marker_operator.hpp"
#include "sim/scenario/scenario.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace flockxr::experiment {

/// The experiment's two conditions, the only difference J_usr in the planner, and the study's
/// third: the team alone, no operator at all.
enum class Condition {
  kBaseline,    ///< the operator pulls, J_usr off (rho_usr = 0)
  kShared,      ///< the operator pulls, J_usr on (the scenario's rho_usr)
  kAutonomous,  ///< no operator: an autopilot drags the marker along the offered plan (sim::PlanAutopilot), J_usr off
};
const char* to_string(Condition c);

/// One logged instant of a run.
struct Sample {
  double t_s = 0.0;
  std::vector<Eigen::Vector3d> drones;       ///< positions [m]
  std::vector<double> obstacle_distance_m;   ///< per drone, to the true geometry
  std::vector<double> pair_distance_m;       ///< per pair (0,1), (0,2), ..., (1,2), ...
  Eigen::Vector3d p_bar = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_r = Eigen::Vector3d::Zero();  ///< the reference on the plan
  Eigen::Vector3d p_c = Eigen::Vector3d::Zero();
  Eigen::Vector3d marker = Eigen::Vector3d::Zero();
  double user_force_n = 0.0;                 ///< |F_usr|
};

/// A whole run from the operator's takeover: samples at the loop rate, plan statistics and
/// whether the goal was reached.
struct RunLog {
  Condition condition = Condition::kShared;
  unsigned seed = 0;
  Eigen::Vector3d goal = Eigen::Vector3d::Zero();  ///< the scenario's final goal [m]
  double planner_clearance_m = 0.0;  ///< the planner's robot_radius_m: what its plans keep clear [m]
  std::vector<Sample> samples;
  bool reached_goal = false;
  double time_to_goal_s = 0.0;  ///< or the run's duration when not reached
  std::size_t plans = 0;
  std::size_t failed_plans = 0;
  double plan_ms_total = 0.0;
  /// How long after the team settled the operator took control [s], drawn from the seed in
  /// [0, replan_period_s): where in the replan schedule the run starts.
  double takeover_delay_s = 0.0;
};

/// What a study varies in a run besides the scenario.
struct MissionOptions {
  /// The operator moving the marker; null: the scenario's own (sim::scenario_operator: its
  /// script, or the operator model when it has none), or in Condition::kAutonomous a
  /// sim::PlanAutopilot with the lead and speed of the script's first follow_plan step and its
  /// leash. Not owned.
  sim::MarkerOperator* person = nullptr;
  /// Only the first drone's depth camera fills the map (the paper's perception, A_0), not
  /// every drone's (the fused map).
  bool map_from_first_drone_only = false;
};

/// Runs the scenario closed-loop, faster than real time: simulated drones with depth sensors
/// fill the map (which starts empty), and the server's own control round
/// (team::ControlRound, as the team actor drives it) turns the operator's marker and
/// the plans into commands, its plan requests and map queries answered at once; the drones'
/// dynamics follow the commands. As in a session, the team first settles with nobody holding
/// control (every drone below 0.05 m/s, 1-10 s), and the operator takes control a seeded
/// moment later (RunLog::takeover_delay_s, within one replan period); the run's clock and
/// samples start then, where a client's measurement through the server starts. In
/// Condition::kAutonomous the planner's rho_usr is 0 and, unless options.person is given,
/// the marker is an autopilot's that follows the plan (sim::PlanAutopilot). The
/// planner's search is bounded by max_expansions only (PlannerConfig::wall_clock_budget off),
/// so a run is deterministic for a scenario, condition and seed, under any load.
RunLog run_mission(const sim::Scenario& scenario, Condition condition, unsigned seed, const MissionOptions& options = {});

}  // namespace flockxr::experiment
