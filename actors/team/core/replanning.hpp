#pragma once

#include "admittance/core/path_reference.hpp"
#include "planner/core/primitive.hpp"

#include <Eigen/Core>

namespace flockxr::team {

/// Where a replan starts: on the current plan at the reference p_r with the team's velocity,
/// so that consecutive plans join where the team is along the path and the pull bends the
/// plan only through J_usr (not by dragging the start sideways); at the barycentre itself
/// when there is no plan or the team is farther than `max_gap_m` from it.
planner::State replan_start(const admittance::PathReference& reference, const Eigen::Vector3d& p_bar,
                            const Eigen::Vector3d& v_bar, double max_gap_m);

/// True when the pull changed enough since the last plan to replan early: its magnitude by
/// more than `change_n` [N] or its direction by more than `angle_deg`. A threshold <= 0
/// switches that trigger off (the paper replans on its period only, Section III-B).
bool pull_changed(const Eigen::Vector3d& now, const Eigen::Vector3d& planned, double angle_deg, double change_n);

}  // namespace flockxr::team
