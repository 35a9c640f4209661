#pragma once

#include "team/core/neighbor_grid.hpp"
#include "team/core/obstacle_standoff.hpp"
#include "team/core/separation.hpp"
#include "team/core/team_config.hpp"

#include <Eigen/Core>

#include <optional>
#include <span>
#include <vector>

namespace flockxr::team {

/// Measured state of one drone, inertial frame.
struct AgentState {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();  ///< [m]
  Eigen::Vector3d v = Eigen::Vector3d::Zero();  ///< [m/s]
};

/// What one drone is told to do: the commanded position p_c,i with its velocity and the
/// reference acceleration as feed-forward.
struct AgentCommand {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();  ///< p_c,i [m]
  Eigen::Vector3d v = Eigen::Vector3d::Zero();  ///< [m/s]
  Eigen::Vector3d a = Eigen::Vector3d::Zero();  ///< saturated a_i^ref [m/s^2]
};

/// The paper's team law (eq. 5): for each agent
///   a_i = sum_j phi(p_ji) + beta sum_j (v_j - v_i) + Kp (p_c - p_i) + Kv (v_c - v_i) + F_rep,i / m
/// over the neighbours within R, then saturated and integrated twice into the command
/// (p_c,i, v_c,i) with the speed saturated. p_i and v_i are the commanded references: the
/// law integrates its own double integrators exactly (no drone lag inside the loop, so its
/// gains mean what the paper's mean), and every drone's controller tracks its reference. A
/// reference farther than max_command_drift_m from its measured drone (a real drone held
/// back, a gust) restarts from the drone, so the team never commands what a drone cannot
/// follow. Given each drone's nearest known obstacle, no command approaches it faster than it
/// can stop obstacle_standoff_m from it (hold_standoff): the cohesion of a team that closes up
/// behind a braking drone cannot push that drone into what lies ahead. Likewise no command
/// approaches a neighbour faster than the two can stop separation_floor_m(config) apart,
/// 2 drone_radius_m + separation_margin_m centre to centre (measured between the commands and
/// between the drones, the nearer pair), braking at standoff_brake_mps2 each (hold_limits, a
/// safety layer after eq. 5 like the standoff: eq. 5 is unchanged wherever it keeps the
/// floor by itself). Every command keeps |v| <= max_speed_mps and |a| <= max_accel_mps2, and between
/// restarts its velocity changes by at most max_accel_mps2 per second and its position by
/// exactly v dt.
class TeamController {
 public:
  /// Throws std::invalid_argument with the reason when validate(config) fails.
  explicit TeamController(const TeamConfig& config = {});

  /// One step of `dt_s` [s] for `agents`, toward migration point `p_c` [m] moving at `v_c`
  /// [m/s], with per-agent repulsion forces `repulsion_n` [N] (empty: none; otherwise one per
  /// agent), and each agent's nearest known obstacle `nearest` (empty: none known; otherwise
  /// one per agent) that its command keeps its standoff from. When the number of agents
  /// changes, every command restarts from its drone.
  std::span<const AgentCommand> step(std::span<const AgentState> agents, const Eigen::Vector3d& p_c,
                                     const Eigen::Vector3d& v_c, std::span<const Eigen::Vector3d> repulsion_n,
                                     double dt_s, std::span<const std::optional<NearestObstacle>> nearest = {});

  /// Commands restart from the measured states (e.g. after a hold), their speed within the cap.
  void reset(std::span<const AgentState> agents);

  std::span<const AgentCommand> commands() const { return commands_; }
  const TeamConfig& config() const { return config_; }

 private:
  AgentCommand restart_from(const AgentState& drone) const;
  /// The separation layer on drone i's acceleration: no approach toward a neighbour faster
  /// than the two can stop `floor` [m] apart (hold_limits), the obstacle standoff kept too.
  void hold_separation(std::size_t i, std::span<const AgentState> agents, double floor,
                       const std::optional<NearestObstacle>& nearest, double dt);

  TeamConfig config_;
  NeighborGrid grid_;
  std::vector<Eigen::Vector3d> positions_;
  std::vector<AgentCommand> commands_;
  std::vector<Eigen::Vector3d> accelerations_;
  std::vector<ApproachLimit> limits_;
};

}  // namespace flockxr::team
