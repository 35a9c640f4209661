#pragma once

#include "map/core/distance_field.hpp"
#include "planner/core/cost_terms.hpp"
#include "planner/core/planner_config.hpp"
#include "planner/core/primitive.hpp"
#include "planner/core/trajectory.hpp"

#include <Eigen/Core>

#include <cstddef>
#include <string>

namespace flockxr::map {
class OccupancyMap;
}

namespace flockxr::planner {

/// What to plan: from the team's current state toward its final goal, bent by the user.
struct PlanRequest {
  /// Start state; the plan begins exactly here so that a replan keeps the motion continuous.
  State start;
  /// The operator's final goal G [m], inertial frame; projected onto the horizon.
  Eigen::Vector3d final_goal = Eigen::Vector3d::Zero();
  /// The user force F_usr [N] (pull from the barycentre toward the marker); zero for none.
  Eigen::Vector3d user_force_n = Eigen::Vector3d::Zero();
};

enum class PlanStatus {
  kOk,
  kInvalidRequest,    ///< non-finite input, or a start outside the altitude band
  kNoPath,            ///< nothing toward the goal is reachable from the start
  kPartial,           ///< a budget ran out: the trajectory ends at the explored state nearest the goal
};

/// Name of a status, for logs and error messages.
const char* to_string(PlanStatus status);

/// Figures of one search.
struct PlanStats {
  std::size_t expansions = 0;          ///< states taken from the open set
  std::size_t generated = 0;           ///< primitives built
  std::size_t rejected_limits = 0;     ///< primitives beyond v_max / a_max
  std::size_t rejected_collision = 0;  ///< primitives hitting obstacles, the band or the horizon
  double field_ms = 0.0;               ///< building the distance field (plan(map) only)
  double search_ms = 0.0;              ///< the A* search
  /// Cost terms of the returned plan (eq. 1), unweighted, and the weighted total.
  double effort = 0.0;          ///< J_q
  double duration_s = 0.0;      ///< T
  double proximity = 0.0;       ///< J_c [N s]
  double user_alignment = 0.0;  ///< J_usr [N s]
  double total_cost = 0.0;      ///< J_q + rho T + rho_c J_c + rho_usr J_usr
  bool start_in_collision = false;  ///< the start was closer than the robot radius
  /// How far the virtual goal was moved because it was not reachable (inside or behind an
  /// obstacle) [m]; 0 when it was reachable.
  double goal_moved_m = 0.0;
  std::size_t reachable_cells = 0;  ///< cells of the flood fill from the start
};

struct PlanResult {
  PlanStatus status = PlanStatus::kInvalidRequest;
  /// Why there is no plan (empty when ok()).
  std::string reason;
  Trajectory trajectory;
  /// The goal the search aimed for: the final goal projected onto the horizon [m].
  Eigen::Vector3d virtual_goal = Eigen::Vector3d::Zero();
  PlanStats stats;

  /// The search reached the (virtual) goal.
  bool ok() const { return status == PlanStatus::kOk; }
  /// There is a trajectory to follow: a full plan, or a partial one toward the goal.
  bool has_trajectory() const { return (ok() || status == PlanStatus::kPartial) && !trajectory.empty(); }
};

/// The user-in-the-loop motion-primitive planner of the paper (Section III-B, eq. 1-2),
/// after Liu et al. 2017: A* over a lattice of LQMT primitives minimising
/// J = J_q + rho T + rho_c J_c + rho_usr J_usr.
///
/// The virtual goal is first checked against a flood fill of the space reachable from the
/// start; a goal inside or behind an obstacle is moved to the nearest reachable cell (see
/// PlanStats::goal_moved_m). A search whose budget runs out returns the partial plan to the
/// explored state nearest the goal (kPartial) with the reason.
///
/// Duplicate states are merged on exact lattice indices and quarter-voxel positions (see
/// StateKey in planner.cpp).
class Planner {
 public:
  /// Throws std::invalid_argument with the reason when validate(config) fails.
  explicit Planner(const PlannerConfig& config = {});

  /// Plans over `map`, building the distance field of the search window first.
  PlanResult plan(const PlanRequest& request, const map::OccupancyMap& map) const;
  /// Plans over a distance field that covers search_window(request.start.p).
  PlanResult plan(const PlanRequest& request, const map::DistanceField& field) const;

  /// The box [lo, hi] [m] a distance field must cover for a plan from `start_p`.
  std::pair<Eigen::Vector3d, Eigen::Vector3d> search_window(const Eigen::Vector3d& start_p) const;

  /// The final goal projected onto the horizon sphere around `start_p` (or the goal itself
  /// when it is nearer).
  Eigen::Vector3d virtual_goal(const Eigen::Vector3d& start_p, const Eigen::Vector3d& final_goal) const;

  const PlannerConfig& config() const { return config_; }

 private:
  PlannerConfig config_;
  ProximityTable proximity_;
};

}  // namespace flockxr::planner
