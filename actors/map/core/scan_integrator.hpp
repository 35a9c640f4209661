#pragma once

#include "map/core/voxel_key.hpp"

#include <Eigen/Geometry>

#include <cstdint>
#include <span>
#include <vector>

namespace flockxr::map {

/// One voxel to update after a scan: hit (occupied) or crossed by a ray (free).
struct ScanUpdate {
  VoxelKey key;
  bool occupied;
};

/// What one scan held.
struct ScanStats {
  std::size_t points = 0;            ///< points given
  std::size_t points_rejected = 0;   ///< non-finite, or at the sensor's own position
  std::size_t points_truncated = 0;  ///< beyond the max range: cut, nothing marked occupied
  std::size_t rays_cast = 0;         ///< distinct end voxels, one ray each
};

/// Turns a point cloud into the set of voxel updates of OctoMap's discretised insertion:
/// end points are merged per voxel, one ray is cast from the sensor to each end voxel's
/// centre, every voxel crossed is free unless some ray ends in it (occupied wins).
/// Deduplication uses a dense byte window around the sensor instead of hash sets, which is
/// where most of the speed-up over OcTree::insertPointCloud comes from.
class ScanIntegrator {
 public:
  ScanIntegrator(double resolution_m, double max_range_m);

  /// Appends the updates of `points_body` (sensor/body frame, [m]) seen from pose `T_I_B`
  /// (body to inertial) to `out` and returns the scan's statistics. The pose must be finite
  /// and inside the map's bounds (checked by the caller).
  ScanStats integrate(std::span<const Eigen::Vector3f> points_body, const Eigen::Isometry3d& T_I_B,
                      std::vector<ScanUpdate>& out);

 private:
  enum Mark : std::uint8_t { kFree = 1, kOccupied = 2, kRayDone = 4 };

  int window_index(int dx, int dy, int dz) const {
    return ((dz + half_) * edge_ + (dy + half_)) * edge_ + (dx + half_);
  }
  void mark(int index, std::uint8_t bits);
  void cast_free(const Eigen::Vector3d& origin_vox, const Eigen::Vector3i& origin_cell,
                 const Eigen::Vector3i& end_cell);

  double resolution_m_;
  double max_range_m_;
  int half_;  ///< window half extent [voxels]
  int edge_;  ///< window edge, 2 * half + 1 [voxels]
  std::vector<std::uint8_t> marks_;
  std::vector<int> touched_;
};

}  // namespace flockxr::map
