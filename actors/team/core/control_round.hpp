#pragma once

#include "planner/core/planner.hpp"
#include "team/core/control_loop.hpp"
#include "team/core/round_config.hpp"

#include <Eigen/Core>

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace flockxr::team {

/// What one drone reported: its measured pose and velocity.
struct DroneOdometry {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();  ///< [m]
  Eigen::Vector3d v = Eigen::Vector3d::Zero();  ///< [m/s]
  double yaw_rad = 0.0;                         ///< heading
};

/// A request for the occupied voxels near the team (the local copy F_rep reads).
struct VoxelQuery {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();  ///< the barycentre [m]
  double radius_m = 0.0;                             ///< [m]
};

/// What a round needs from outside before its control step: a plan, a fresh local copy of
/// the map. Both are optional; answers may come in the same round (the experiment) or later
/// (the team actor) through ControlRound::accept_plan / accept_voxels.
struct RoundNeeds {
  bool live = false;                         ///< some drone is in the team: the round steps
  std::optional<planner::PlanRequest> plan;  ///< ask the planner (the request is then in flight)
  std::optional<VoxelQuery> voxels;          ///< renew the local copy of the map
};

/// A command for the drone in slot `slot`.
struct SlotCommand {
  std::size_t slot = 0;
  AgentCommand command;
};

/// One drone as a TeamState reports it.
struct DroneReport {
  std::string id;
  DroneOdometry odometry;  ///< the latest (zero before the first)
  bool lost = true;        ///< not in the team: never heard of, silent too long, or lost by its link
};

/// What a TeamState reports after a round: the team's clock, the paper's topics and every slot.
struct TeamReport {
  double time_s = 0.0;   ///< the round's clock [s]
  double stamp_s = 0.0;  ///< the newest odometry's stamp [s] (the drones' clock)
  Eigen::Vector3d p_bar = Eigen::Vector3d::Zero();         ///< barycentre of the live drones [m]
  Eigen::Vector3d p_r = Eigen::Vector3d::Zero();           ///< the reference on the plan [m]
  Eigen::Vector3d p_c = Eigen::Vector3d::Zero();           ///< migration point [m]
  Eigen::Vector3d user_force_n = Eigen::Vector3d::Zero();  ///< F_usr [N]
  std::vector<DroneReport> drones;                         ///< one per slot
  std::vector<Eigen::Vector3d> commanded;                  ///< p_c,i of the live drones [m]
};

/// What a round's control step produced.
struct RoundResult {
  ControlStep step;                   ///< p_bar, F_usr, F_rep, p_r, p_c (empty when nobody is live)
  std::vector<SlotCommand> commands;  ///< one per live drone
  bool publish = false;               ///< a TeamState is due (publish_rate_hz)
};

/// One control round of the team, the paper's loop as a pure core that the team actor and
/// the experiment both drive. It owns the drone slots (which are live), the barycentre over
/// the live drones, when a replan is due and the request it makes, the control step
/// (ControlLoop: p_r, eq. 4, eq. 5-6) and what a TeamState reports. A host moves data and
/// time in and out:
///
///   report(i, odometry) ... ready(since_last_s) ... needs = begin(elapsed_s)
///   [ask the planner for needs.plan, the map for needs.voxels: accept_plan, accept_voxels]
///   result = control()  -> commands to the drones, report() when result.publish
///
/// The first round runs at clock 0; each later round advances the clock by the time since
/// the previous one, held within [dt/2, 2 dt] (dt = 1 / control_rate_hz).
class ControlRound {
 public:
  /// Throws std::invalid_argument when the team law's parameters are unusable.
  explicit ControlRound(RoundConfig config);

  /// Odometry of the drone in `slot` at the drones' clock `stamp_s` [s]: the drone is live
  /// (again) from now on. Refused (false, with nothing changed) when the slot does not exist or
  /// a value is not finite.
  bool report(std::size_t slot, const DroneOdometry& odometry, double stamp_s);
  /// The drone's link saw it fall silent: out of the team at once, until its next odometry.
  void lose(std::size_t slot);
  /// The operator's marker; empty while nobody holds control.
  void set_marker(const std::optional<Marker>& marker) { marker_ = marker; }
  /// A new final goal [m]: the next round replans.
  void set_goal(const Eigen::Vector3d& goal);

  /// True when every live drone has reported since the last round (a drone never heard of
  /// counts as pending for its first drone_timeout_s, then as lost) and at least half a
  /// period has passed since it (`since_last_s` [s]; ignored before the first round).
  bool ready(double since_last_s) const;

  /// Starts a round `elapsed_s` [s] after the previous one: advances the clock, takes the
  /// live drones and their barycentre, and says what the round needs (a plan when one is due
  /// on the period, after a new goal or, when configured, a turned or grown pull, and none is
  /// in flight; the map near the team on its refresh period).
  RoundNeeds begin(double elapsed_s);
  /// The planner's answer to the request in flight: a plan with a trajectory is followed
  /// from now on (the migration point does not jump); one without keeps the current plan.
  void accept_plan(const planner::PlanResult& plan);
  /// The request in flight failed (no answer): the next due round asks again.
  void plan_failed() { plan_in_flight_ = false; }
  /// The occupied voxel centres [m] near the team, answering a VoxelQuery.
  void accept_voxels(std::vector<Eigen::Vector3d> centers) { voxels_ = VoxelList(std::move(centers)); }
  /// The control step of the round begun last: commands for the live drones. Empty when no
  /// drone is live.
  const RoundResult& control();

  /// What a TeamState reports now (after the last round).
  TeamReport report() const;

  /// Barycentre [m] and mean velocity [m/s] of the live drones now (zero when none is).
  Eigen::Vector3d barycentre() const;
  Eigen::Vector3d mean_velocity() const;
  /// True when the drone in `slot` is in the team now.
  bool live(std::size_t slot) const;
  double clock_s() const { return clock_s_; }
  const admittance::PathReference& reference() const { return loop_.reference(); }
  const RoundConfig& config() const { return config_; }
  /// The nominal period [s] (1 / control_rate_hz).
  double period_s() const { return dt_; }

 private:
  struct Slot {
    std::optional<DroneOdometry> odometry;
    double last_seen_s = -1e9;
    double stamp_s = 0.0;
    bool fresh = false;  ///< odometry arrived since the last round
  };

  RoundConfig config_;
  ControlLoop loop_;
  double dt_;
  std::vector<Slot> slots_;
  std::optional<Marker> marker_;
  Eigen::Vector3d goal_;
  VoxelList voxels_;
  double clock_s_ = 0.0;
  double round_dt_ = 0.0;  ///< the integration step of the round begun last [s]
  bool started_ = false;
  double next_plan_s_ = 0.0;
  double next_voxels_s_ = 0.0;
  double next_publish_s_ = 0.0;
  bool plan_in_flight_ = false;
  bool replan_now_ = false;
  Eigen::Vector3d planned_force_ = Eigen::Vector3d::Zero();
  std::vector<AgentState> agents_;
  std::vector<std::size_t> live_;
  RoundResult result_;
};

}  // namespace flockxr::team
