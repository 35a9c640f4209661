#pragma once

#include "map/core/change_journal.hpp"
#include "map/core/map_config.hpp"
#include "map/core/scan_integrator.hpp"
#include "map/core/voxel_index.hpp"
#include "map/core/voxel_key.hpp"

#include <Eigen/Geometry>

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace octomap {
class OcTree;
}

namespace flockxr::map {

enum class Occupancy { kUnknown, kFree, kOccupied };

/// Outcome of inserting one cloud.
struct InsertReport {
  /// Empty on success, otherwise why the whole cloud was refused (nothing was inserted).
  std::string error;
  ScanStats scan;
  std::size_t voxels_updated = 0;     ///< voxels whose log-odds were updated
  std::size_t occupancy_changes = 0;  ///< voxels that became or stopped being occupied
  std::uint64_t version = 0;          ///< map version after the insertion

  bool ok() const { return error.empty(); }
};

/// The nearest occupied voxel to a point.
struct NearestVoxel {
  Eigen::Vector3d center;  ///< voxel centre [m], inertial frame
  double distance_m;       ///< from the query point to the voxel's cube (0 inside it) [m]
};

/// The team's fused occupancy map: an OctoMap OcTree (probabilistic log-odds store) fed with
/// every drone's clouds, plus an index of occupied voxels and a journal of changes so that
/// queries and browser deltas never walk the whole tree.
///
/// The version counter starts at 0 and grows by one with every insertion that changes the
/// set of occupied voxels.
class OccupancyMap {
 public:
  explicit OccupancyMap(const MapConfig& config = {});
  ~OccupancyMap();
  OccupancyMap(const OccupancyMap&) = delete;
  OccupancyMap& operator=(const OccupancyMap&) = delete;

  /// Inserts a cloud given in a drone's body frame [m], seen from pose `T_I_B` (body to
  /// inertial). Rays clear free space up to their end (or the max range). Non-finite points
  /// are skipped and counted; a non-finite or out-of-bounds pose or an oversized cloud is
  /// refused whole with a reason.
  InsertReport insert_cloud(std::span<const Eigen::Vector3f> points_body, const Eigen::Isometry3d& T_I_B);

  /// State of the voxel holding `p_I` [m]; outside the map's bounds: unknown.
  Occupancy occupancy_at(const Eigen::Vector3d& p_I) const;

  /// Centres of the occupied voxels whose cube lies within `radius_m` of `center_I`.
  std::vector<Eigen::Vector3d> occupied_within(const Eigen::Vector3d& center_I, double radius_m) const;

  /// The occupied voxel nearest to `center_I` within `radius_m`, if any.
  std::optional<NearestVoxel> nearest_occupied(const Eigen::Vector3d& center_I, double radius_m) const;

  /// True when a sphere of `radius_m` at `center_I` touches no occupied voxel (and, when
  /// `unknown_is_free` is false, no unknown voxel).
  bool sphere_is_free(const Eigen::Vector3d& center_I, double radius_m, bool unknown_is_free = true) const;

  std::uint64_t version() const { return version_; }
  /// Occupied voxels added and removed since `from_version` (see MapDelta).
  MapDelta changes_since(std::uint64_t from_version) const { return journal_.since(from_version, version_); }
  /// Every occupied voxel now (for a snapshot on join).
  std::vector<VoxelKey> occupied_voxels() const;

  std::size_t occupied_count() const { return index_.occupied_count(); }
  std::size_t known_count() const { return index_.known_count(); }
  const VoxelGrid& grid() const { return grid_; }
  const VoxelIndex& index() const { return index_; }
  const MapConfig& config() const { return config_; }

  /// Forgets everything; the version grows by one so that clients resynchronise.
  void clear();

 private:
  /// Keys of the voxels whose cubes may intersect a sphere, clamped to the map.
  std::pair<VoxelKey, VoxelKey> key_box(const Eigen::Vector3d& center_I, double radius_m) const;
  double distance_to_voxel(const Eigen::Vector3d& p, const VoxelKey& k) const;

  MapConfig config_;
  VoxelGrid grid_;
  std::unique_ptr<octomap::OcTree> tree_;
  ScanIntegrator integrator_;
  VoxelIndex index_;
  ChangeJournal journal_;
  std::vector<ScanUpdate> updates_;
  std::uint64_t version_ = 0;
};

}  // namespace flockxr::map
