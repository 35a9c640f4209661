#pragma once

#include "team/core/obstacle_standoff.hpp"

#include <Eigen/Core>

#include <optional>
#include <span>
#include <vector>

namespace flockxr::team {

/// One limit on a command's velocity after the step, v' = v + a dt: its speed toward a hazard
/// along the unit `toward` stays within `allowed_mps` (>= 0): v' . toward <= allowed_mps.
struct ApproachLimit {
  Eigen::Vector3d toward = Eigen::Vector3d::UnitX();  ///< unit, from the command toward the hazard
  double allowed_mps = 0.0;                            ///< [m/s], >= 0
};

/// The approach limit of one drone toward a neighbour `distance_m` [m] away along the unit
/// `toward`: both may approach at once and both brake at `brake_mps2` [m/s^2], so each keeps
/// its own approach speed within sqrt(brake_mps2 max(0, distance_m - floor_m)): then the two
/// together can always stop `floor_m` [m] apart, whatever the other does within its own limit.
ApproachLimit neighbour_limit(const Eigen::Vector3d& toward, double distance_m, double floor_m, double brake_mps2);

/// The obstacle standoff's limit (hold_standoff's envelope) as an ApproachLimit:
/// sqrt(2 brake_mps2 max(0, d - standoff_m)) toward the obstacle.
ApproachLimit obstacle_limit(const NearestObstacle& nearest, double standoff_m, double brake_mps2);

/// The separation layer after eq. 5 (and after the obstacle standoff): eq. 5's acceleration
/// `a` [m/s^2] for the command's velocity `v` [m/s] over a step of `dt_s` [s] is returned
/// unchanged when v' = v + a dt keeps every limit in `limits`; otherwise v' is moved to a
/// velocity that keeps them all, as little as the limits allow (alternating projections onto
/// each limit's half-space, then scaled toward rest, which keeps every limit since each
/// allows >= 0), and the acceleration that reaches it is returned within `max_accel_mps2`.
/// Only speed toward a hazard is taken away: motion across and away is left alone, so two
/// drones slide past each other instead of stopping.
Eigen::Vector3d hold_limits(const Eigen::Vector3d& a, const Eigen::Vector3d& v, std::span<const ApproachLimit> limits,
                            double max_accel_mps2, double dt_s);

}  // namespace flockxr::team
