#pragma once

#include "admittance/core/admittance_controller.hpp"
#include "admittance/core/path_reference.hpp"
#include "admittance/core/plan_repulsion.hpp"
#include "admittance/core/repulsion.hpp"
#include "planner/core/planner_config.hpp"
#include "planner/core/trajectory.hpp"
#include "team/core/team_controller.hpp"

#include <Eigen/Core>

#include <optional>
#include <span>
#include <vector>

namespace flockxr::team {

/// Where occupied voxels come from: the fused map, or a local copy of it near the team.
class VoxelSource {
 public:
  virtual ~VoxelSource() = default;
  /// Appends the centres [m] of the occupied voxels within `radius_m` of `center` to `out`.
  virtual void occupied_within(const Eigen::Vector3d& center, double radius_m, std::vector<Eigen::Vector3d>& out) const = 0;
};

/// A VoxelSource over a list of voxel centres (a local copy of the map near the team).
class VoxelList final : public VoxelSource {
 public:
  explicit VoxelList(std::vector<Eigen::Vector3d> centers = {}) : centers_(std::move(centers)) {}
  void occupied_within(const Eigen::Vector3d& center, double radius_m, std::vector<Eigen::Vector3d>& out) const override;
  std::size_t size() const { return centers_.size(); }

 private:
  std::vector<Eigen::Vector3d> centers_;
};

/// The operator's marker p_u and its velocity (present only while someone holds control).
struct Marker {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();  ///< [m]
  Eigen::Vector3d v = Eigen::Vector3d::Zero();  ///< [m/s]
};

struct ControlLoopConfig {
  admittance::AdmittanceConfig admittance;
  admittance::UserForceGains user;
  admittance::RepulsionConfig repulsion;        ///< F_rep on the migration point (paper eq. 3)
  /// F_rep,i on each agent: the same law with its own reach and strength, so that drones
  /// keep clear of what is near them without being pushed by everything within 3 m.
  admittance::RepulsionConfig agent_repulsion{{3.0, 0.55, 1.0}, 0.2,
                                              admittance::RepulsionAggregation::kNearestPerDirection, 0.3};
  TeamConfig team;
  /// The clearance the planner keeps between its plans and every known voxel [m] (the
  /// planner's robot radius; the scenario sets it from planner.robot_radius_m): within it of
  /// the plan, eq. 3 no longer holds the migration point back along the plan
  /// (admittance::repulsion_across_plan); <= 0 keeps eq. 3 whole.
  double plan_clearance_m = planner::PlannerConfig{}.robot_radius_m;
};

/// Everything one control step computed (the paper's topics p_bar, F_usr, F_rep, p_c, p_c,i).
struct ControlStep {
  Eigen::Vector3d p_bar = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_bar = Eigen::Vector3d::Zero();
  Eigen::Vector3d user_force_n = Eigen::Vector3d::Zero();
  Eigen::Vector3d repulsion_n = Eigen::Vector3d::Zero();  ///< on the migration point
  Eigen::Vector3d p_r = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_c = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_c = Eigen::Vector3d::Zero();
  std::span<const AgentCommand> commands;
};

/// One tick of the team's loop: barycentre -> user force -> p_r on the plan -> variable
/// admittance (with F_rep) -> migration point -> team law -> per-drone commands. A pure core:
/// the team actor and the experiment both drive it (through ControlRound).
///
/// Without a marker (control released or lost) the team holds where it is: the migration point
/// brakes to rest within its acceleration limit and stays (AdmittanceController::hold), so
/// neither eq. 4's spring toward p_r nor a moving p_r sets the team in motion; when a marker
/// comes back, p_r is re-anchored at the held migration point and eq. 4 resumes from there.
class ControlLoop {
 public:
  explicit ControlLoop(const ControlLoopConfig& config = {});

  /// Follows a new plan from now on; the migration point does not jump.
  void set_plan(const planner::Trajectory& plan, const Eigen::Vector3d& p_bar);
  /// Forgets the plan (the reference becomes the barycentre).
  void clear_plan();

  /// One step of `dt_s` [s]. `marker` is empty when nobody holds control: then F_usr = 0 and
  /// the team holds where it is. `voxels` may be null (no obstacles known).
  ControlStep step(std::span<const AgentState> agents, const std::optional<Marker>& marker, const VoxelSource* voxels,
                   double dt_s);

  const admittance::PathReference& reference() const { return reference_; }
  const ControlLoopConfig& config() const { return config_; }

 private:
  Eigen::Vector3d repulsion_at(const Eigen::Vector3d& p, const VoxelSource* voxels,
                               const admittance::RepulsionConfig& law);
  /// The nearest known obstacle within the standoff's braking reach of `p` [m].
  std::optional<NearestObstacle> nearest_at(const Eigen::Vector3d& p, const VoxelSource* voxels);

  ControlLoopConfig config_;
  admittance::AdmittanceController admittance_;
  admittance::PathReference reference_;
  TeamController team_;
  bool started_ = false;
  bool holding_ = false;  ///< the last step had no marker
  std::vector<Eigen::Vector3d> scratch_;
  std::vector<Eigen::Vector3d> agent_repulsion_;
  std::vector<std::optional<NearestObstacle>> nearest_;
};

}  // namespace flockxr::team
