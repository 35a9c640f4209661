#pragma once

#include <Eigen/Core>

#include <optional>
#include <span>

namespace flockxr::team {

/// The known obstacle nearest to a drone: the distance to the nearest occupied voxel (its
/// cube) and the unit direction from that voxel's nearest point toward the drone.
struct NearestObstacle {
  double distance_m = 0.0;                          ///< to the voxel's cube [m], 0 inside it
  Eigen::Vector3d away = Eigen::Vector3d::UnitX();  ///< unit, from the voxel toward the drone
};

/// The nearest of the occupied voxels `voxel_centers` [m] (each `voxel_size_m` [m] wide) to `p`
/// [m], ignoring voxels with centres below `ground_height_m` [m] (the floor) and those whose
/// surface is `reach_m` [m] or farther; none when no voxel is left.
std::optional<NearestObstacle> nearest_obstacle(const Eigen::Vector3d& p, std::span<const Eigen::Vector3d> voxel_centers,
                                                double voxel_size_m, double ground_height_m, double reach_m);

/// The standoff of the team law's commands from known obstacles: a command never approaches
/// the nearest obstacle faster than it can still stop `standoff_m` from it, braking at
/// `brake_mps2`: its approach speed u = -(v . away) stays within
///   u <= sqrt(2 brake_mps2 max(0, d - standoff_m)).
/// Eq. 5's acceleration `a` [m/s^2] for the command's velocity `v` [m/s] over a step of `dt_s`
/// [s] is returned unchanged when the envelope holds after the step; otherwise the
/// acceleration along `away` is raised just enough to hold it, and when that makes |a| exceed
/// `max_accel_mps2` the braking part is kept (up to max_accel_mps2) and the rest scaled down,
/// so |a| <= max_accel_mps2 always. Motion across the obstacle's direction and away from it
/// is never restrained. `brake_mps2` below `max_accel_mps2` leaves room for a newly seen
/// obstacle; without an obstacle (`nearest` empty) `a` is returned unchanged.
Eigen::Vector3d hold_standoff(const Eigen::Vector3d& a, const Eigen::Vector3d& v,
                              const std::optional<NearestObstacle>& nearest, double standoff_m, double brake_mps2,
                              double max_accel_mps2, double dt_s);

}  // namespace flockxr::team
