#pragma once

#include "metrics.hpp"
#include "mission.hpp"
#include "sim/core/plan_following_operator.hpp"
#include "sim/core/scene_family.hpp"
#include "sim/scenario/scenario.hpp"

#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace flockxr::study {

/// The conditions a family is flown in: the paper's two (the operator model in both) and the
/// team alone (an autopilot that follows the plan, J_usr off).
inline constexpr std::array<experiment::Condition, 3> kConditions = {
    experiment::Condition::kBaseline, experiment::Condition::kShared, experiment::Condition::kAutonomous};

/// A drone centre closer than this to the true surface is a collision [m].
inline constexpr double kCollisionDistanceM = 0.15;

/// One run to fly: a scenario in a scene, the operator model's parameters, a condition and a seed.
struct Job {
  std::string group;  ///< what the run belongs to (a sensitivity row, or "family")
  sim::Scene scene;
  sim::Scenario scenario;
  sim::PlanFollowingOperatorConfig person;
  experiment::Condition condition = experiment::Condition::kShared;
  unsigned seed = 1;
  bool map_from_first_drone_only = false;
  std::string trace_path;  ///< when set, every sample of the run is written there (experiment::write_trace)
};

/// What a study keeps of a run.
struct RunResult {
  std::string group;
  std::size_t scene = 0;
  sim::SceneClass kind = sim::SceneClass::kTwoColumns;
  experiment::Condition condition = experiment::Condition::kShared;
  unsigned seed = 1;
  experiment::Metrics metrics;
  bool collided = false;        ///< min obstacle distance below kCollisionDistanceM
  /// The scenario's drone-to-drone floor, team::separation_floor_m [m].
  double separation_floor_m = 0.0;
  /// Two drones came closer than separation_floor_m, centre to centre.
  bool near_collision = false;
  /// The two drones (indices) that came closest to each other, and when [s].
  std::size_t closest_pair_a = 0, closest_pair_b = 0;
  double closest_pair_t_s = 0.0;
  double suggested_at_s = -1.0;  ///< when the operator suggested the safer route; < 0: never
  int leads = 0;                 ///< how often the operator began to lead along the true route
  double first_led_at_s = -1.0;  ///< when it first did [s]; < 0: never
  double led_s = 0.0;            ///< how long it led in all [s]
  std::size_t plans = 0, failed_plans = 0;
  std::vector<Eigen::Vector2d> path;  ///< the barycentre every 0.5 s [m]
  std::vector<Eigen::Vector2d> safer_route;  ///< the operator's safer route (corners) [m]
  std::optional<Eigen::Vector2d> suggestion;  ///< where the operator sent the marker to suggest it [m]
  double peak_user_force_n = 0.0;
  /// Time with |F_usr| above 8 N [s]: how long the operator strained against the team.
  double strained_s = 0.0;
  std::string error;  ///< why the trace could not be written, or empty
};

/// Flies one job (a PlanFollowingOperator on the job's scene, run_mission, the metrics); in
/// Condition::kAutonomous a sim::PlanAutopilot with the operator model's lead, follow speed
/// and leash instead (it only follows the plan).
RunResult fly(const Job& job);

/// Flies every job on `workers` threads (>= 1), printing a progress line on stderr prefixed
/// with `label`; results in the jobs' order, the same for any number of workers.
std::vector<RunResult> fly_all(const std::vector<Job>& jobs, unsigned workers, const std::string& label);

}  // namespace flockxr::study
