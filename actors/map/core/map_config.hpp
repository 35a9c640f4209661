#pragma once

#include "common/core/result.hpp"

#include <cstddef>

namespace flockxr::map {

/// Parameters of the fused occupancy map. Defaults follow the paper (Section IV-A):
/// 0.2 m voxels and a 3 m perception range.
struct MapConfig {
  /// Edge of one voxel [m], > 0. The paper uses 0.2 m.
  double resolution_m = 0.2;
  /// Rays longer than this are cut here [m]; the cut end clears space but marks nothing
  /// occupied. The paper's line of sight is 3 m.
  double max_range_m = 3.0;
  /// Probability that a voxel holding a return is occupied, in (0.5, 1).
  double prob_hit = 0.7;
  /// Probability that a voxel crossed by a ray is occupied, in (0, 0.5).
  double prob_miss = 0.4;
  /// Clamping of the occupancy probability, 0 < min < 0.5 < max < 1 (OctoMap's defaults).
  double clamp_min = 0.1192;
  double clamp_max = 0.971;
  /// Voxels with probability above this are occupied, in (0, 1).
  double occupancy_threshold = 0.5;
  /// Number of voxel changes kept for delta queries; older changes need a snapshot.
  std::size_t journal_capacity = 1u << 20;
  /// Clouds with more points than this are refused whole (a sensor fault or an attack).
  std::size_t max_points_per_cloud = 1u << 20;
};

/// Success when `config` is usable, otherwise the reason it is not (kInvalidInput).
Result<void> validate(const MapConfig& config);

}  // namespace flockxr::map
