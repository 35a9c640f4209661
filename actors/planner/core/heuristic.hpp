#pragma once

#include <Eigen/Core>

namespace flockxr::planner {

/// A lower bound on the time [s] to bring a point at `p` [m] with velocity `v` [m/s] into the
/// ball of radius `tolerance_m` around `goal`, under per-axis limits |v| <= v_max and
/// |a| <= a_max and any final velocity: the largest over the axes of the per-axis minimum
/// time (full acceleration toward the goal's slab, then cruise at v_max). Admissible for A*
/// with acceleration and with jerk control (jerk limits only make motion slower).
double min_time_to_goal(const Eigen::Vector3d& p, const Eigen::Vector3d& v, const Eigen::Vector3d& goal,
                        double tolerance_m, double v_max, double a_max);

/// Per-axis minimum time to cover `distance_m` >= 0 starting at signed speed `v0` along it.
double min_time_1d(double distance_m, double v0, double v_max, double a_max);

}  // namespace flockxr::planner
