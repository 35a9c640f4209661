#pragma once

#include "planner/core/repulsion_profile.hpp"

#include <Eigen/Core>

#include <span>

namespace flockxr::admittance {

/// How the per-voxel forces of eq. 3 are combined. A plain sum grows with the number of
/// voxels a wall shows (hundreds within 3 m at 0.2 m), so the default keeps, in each of the
/// 26 directions around the robot (the cube's faces, edges and corners), only the nearest
/// voxel, sums those and caps the magnitude at the strongest single one: a wall pushes like
/// its nearest point, a corner pushes along its bisector, a symmetric gap cancels.
enum class RepulsionAggregation {
  kNearestPerDirection,  ///< nearest voxel per direction sector, summed, capped at the strongest
  kNearest,              ///< the single nearest voxel
  kSumCapped,            ///< the paper's literal sum over all voxels, capped at F_s
};

/// Obstacle repulsion of eq. 3: per voxel a force of eq. 3's profile (the base: F_s,
/// lambda, h; see planner::RepulsionProfile) of the voxel's surface distance d, pointing from
/// the voxel to the robot; F_s at d = 0, 0 at d >= h: voxels farther away exert nothing.
struct RepulsionConfig : planner::RepulsionProfile {
  double voxel_size_m = 0.2;     ///< distances are to the voxel's surface (centre minus half a voxel)
  RepulsionAggregation aggregation = RepulsionAggregation::kNearestPerDirection;
  /// Voxels with centres below this height are the ground [m]: altitude is held by the
  /// planner's band and the drones' controllers, so the floor does not push the team.
  double ground_height_m = 0.3;
};

/// Magnitude of one voxel's force at surface distance `d_m` [N].
double voxel_repulsion(double d_m, const RepulsionConfig& config);

/// Total repulsion [N] on a robot at `p` [m] from occupied voxels with centres
/// `voxel_centers` [m] (those beyond the horizon are ignored).
Eigen::Vector3d repulsion_force(const Eigen::Vector3d& p, std::span<const Eigen::Vector3d> voxel_centers,
                                const RepulsionConfig& config);

}  // namespace flockxr::admittance
