#pragma once

#include "admittance/core/path_reference.hpp"

#include <Eigen/Core>

#include <optional>

namespace flockxr::admittance {

/// The repulsion F_rep that eq. 4 applies to the migration point p_c: eq. 3's force at p_c
/// (`repulsion_n` [N], any aggregation), less the part that pushes p_c back along a plan that
/// goes on ahead of it.
///
/// Why: the plan already keeps the planner's clearance from every known voxel, so along the
/// plan eq. 3 has nothing left to protect; what it does there is stop the team at the mouth of
/// every opening the plan passes through. Both sides of a gap push p_c back toward the team
/// (their lateral parts cancel, their backward parts add: 9-10.6 N at 0.53-0.62 m from the
/// nearest voxel, as much as the operator's largest pull, docs/EXPERIMENT.md), and p_r, the
/// team's projection on the plan, waits for a team that waits for p_c. Across the plan, and
/// wherever p_c leaves the plan, eq. 3 acts unchanged and keeps p_c clear of obstacles.
///
/// With `nearest` the plan's point nearest to p_c (PlanPoint::distance_m = delta), the backward
/// part -(F_rep . t)^- t along the plan's tangent t is removed with weight
/// w = max(0, 1 - delta / plan_clearance_m): fully on the plan, not at all at the edge of the
/// plan's clearance tube or beyond it, nor at the plan's end (nothing ahead to follow), nor
/// without a plan or a tangent. `plan_clearance_m` [m] is the planner's robot radius (<= 0:
/// eq. 3 unchanged).
Eigen::Vector3d repulsion_across_plan(const Eigen::Vector3d& repulsion_n, const std::optional<PlanPoint>& nearest,
                                      double plan_clearance_m);

}  // namespace flockxr::admittance
