#pragma once

#include "planner/core/planner_config.hpp"
#include "planner/core/primitive.hpp"

#include <Eigen/Core>

namespace flockxr::planner {

/// Control effort J_q of one primitive: the integral of |input|^2 over its duration
/// ([m^2/s^3] for acceleration control, [m^2/s^5] for jerk control).
double control_effort(const Primitive& primitive);

/// The user alignment term of eq. 2 over one primitive that starts `t_offset_s` after the
/// plan's start: integral of |F| (1 - F_hat . v_hat(t)) e^(-t/tau) dt with t counted from the
/// plan's start [N s]. Where the velocity vanishes v_hat is taken as zero (no alignment).
/// Zero when |F| = 0. Computed by composite Simpson's rule on 8 intervals.
double user_alignment(const Primitive& primitive, double t_offset_s, const Eigen::Vector3d& user_force_n,
                      double tau_s);

/// Obstacle proximity cost density at clearance `distance_m` [N]: eq. 3's magnitude
/// F_s e^(-lambda d) (1 - e^(h_c - d)) / (1 - e^h_c), F_s at d <= 0, 0 at d >= h_c.
/// J_c is its integral along the plan [N s].
double proximity_density(double distance_m, const PlannerConfig& config);

}  // namespace flockxr::planner
