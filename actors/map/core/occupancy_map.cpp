#include "map/core/occupancy_map.hpp"

#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace flockxr::map {

Result<void> validate(const MapConfig& c) {
  if (!(c.resolution_m > 0.0) || !std::isfinite(c.resolution_m)) return invalid_input("resolution_m must be > 0");
  if (!(c.max_range_m > 0.0) || !std::isfinite(c.max_range_m)) return invalid_input("max_range_m must be > 0");
  if (c.max_range_m / c.resolution_m > 1000.0) return invalid_input("max_range_m / resolution_m must be <= 1000");
  if (!(c.prob_hit > 0.5 && c.prob_hit < 1.0)) return invalid_input("prob_hit must be in (0.5, 1)");
  if (!(c.prob_miss > 0.0 && c.prob_miss < 0.5)) return invalid_input("prob_miss must be in (0, 0.5)");
  if (!(c.clamp_min > 0.0 && c.clamp_min < 0.5 && c.clamp_max > 0.5 && c.clamp_max < 1.0))
    return invalid_input("clamping must satisfy 0 < clamp_min < 0.5 < clamp_max < 1");
  if (!(c.occupancy_threshold > 0.0 && c.occupancy_threshold < 1.0)) return invalid_input("occupancy_threshold must be in (0, 1)");
  if (c.journal_capacity == 0) return invalid_input("journal_capacity must be > 0");
  return {};
}

OccupancyMap::OccupancyMap(const MapConfig& config)
    : config_(valid_or_throw(config)),
      grid_{config.resolution_m},
      tree_(std::make_unique<octomap::OcTree>(config.resolution_m)),
      integrator_(config.resolution_m, config.max_range_m),
      journal_(config.journal_capacity) {
  tree_->setProbHit(config.prob_hit);
  tree_->setProbMiss(config.prob_miss);
  tree_->setClampingThresMin(config.clamp_min);
  tree_->setClampingThresMax(config.clamp_max);
  tree_->setOccupancyThres(config.occupancy_threshold);
}

OccupancyMap::~OccupancyMap() = default;

InsertReport OccupancyMap::insert_cloud(std::span<const Eigen::Vector3f> points_body,
                                        const Eigen::Isometry3d& T_I_B) {
  InsertReport report;
  report.version = version_;
  if (!T_I_B.matrix().allFinite()) {
    report.error = "pose is not finite";
    return report;
  }
  const Eigen::Vector3d origin = T_I_B.translation();
  const double margin = config_.max_range_m + 2 * config_.resolution_m;
  if (!grid_.in_bounds(origin + Eigen::Vector3d::Constant(margin)) ||
      !grid_.in_bounds(origin - Eigen::Vector3d::Constant(margin))) {
    report.error = "pose is outside the map's bounds";
    return report;
  }
  if (points_body.size() > config_.max_points_per_cloud) {
    report.error = "cloud has " + std::to_string(points_body.size()) + " points, more than the limit of " +
                   std::to_string(config_.max_points_per_cloud);
    return report;
  }

  updates_.clear();
  report.scan = integrator_.integrate(points_body, T_I_B, updates_);

  const float hit = tree_->getProbHitLog();
  const float miss = tree_->getProbMissLog();
  const std::uint64_t next_version = version_ + 1;
  for (const ScanUpdate& u : updates_) {
    const octomap::OcTreeKey key(u.key.x, u.key.y, u.key.z);
    const octomap::OcTreeNode* node = tree_->updateNode(key, u.occupied ? hit : miss, false);
    // updateNode returns the leaf, or the pruned ancestor that now holds its value.
    const bool occupied_now = tree_->isNodeOccupied(node);
    const bool occupied_before = index_.set(u.key, occupied_now);
    if (occupied_before != occupied_now) {
      journal_.record(next_version, u.key, occupied_now);
      ++report.occupancy_changes;
    }
  }
  report.voxels_updated = updates_.size();
  if (report.occupancy_changes > 0) version_ = next_version;
  report.version = version_;
  return report;
}

Occupancy OccupancyMap::occupancy_at(const Eigen::Vector3d& p_I) const {
  if (!grid_.in_bounds(p_I)) return Occupancy::kUnknown;
  const VoxelKey k = grid_.key_of(p_I);
  if (!index_.known(k)) return Occupancy::kUnknown;
  return index_.occupied(k) ? Occupancy::kOccupied : Occupancy::kFree;
}

std::pair<VoxelKey, VoxelKey> OccupancyMap::key_box(const Eigen::Vector3d& c, double r) const {
  auto clamp_key = [](int cell) {
    return static_cast<std::uint16_t>(
        std::clamp(cell, -VoxelGrid::kMaxCells, VoxelGrid::kMaxCells - 1) + VoxelGrid::kKeyOffset);
  };
  VoxelKey lo, hi;
  lo.x = clamp_key(grid_.cell_of(c.x() - r));
  lo.y = clamp_key(grid_.cell_of(c.y() - r));
  lo.z = clamp_key(grid_.cell_of(c.z() - r));
  hi.x = clamp_key(grid_.cell_of(c.x() + r));
  hi.y = clamp_key(grid_.cell_of(c.y() + r));
  hi.z = clamp_key(grid_.cell_of(c.z() + r));
  return {lo, hi};
}

double OccupancyMap::distance_to_voxel(const Eigen::Vector3d& p, const VoxelKey& k) const {
  const Eigen::Vector3d half = Eigen::Vector3d::Constant(0.5 * grid_.resolution_m);
  const Eigen::Vector3d d = ((p - grid_.center_of(k)).cwiseAbs() - half).cwiseMax(0.0);
  return d.norm();
}

std::vector<Eigen::Vector3d> OccupancyMap::occupied_within(const Eigen::Vector3d& center_I, double radius_m) const {
  std::vector<Eigen::Vector3d> out;
  if (!center_I.allFinite() || !(radius_m >= 0.0) || !std::isfinite(radius_m)) return out;
  const auto [lo, hi] = key_box(center_I, radius_m);
  index_.for_each_occupied_in(lo, hi, [&](const VoxelKey& k) {
    if (distance_to_voxel(center_I, k) <= radius_m) out.push_back(grid_.center_of(k));
  });
  return out;
}

std::optional<NearestVoxel> OccupancyMap::nearest_occupied(const Eigen::Vector3d& center_I, double radius_m) const {
  if (!center_I.allFinite() || !(radius_m >= 0.0) || !std::isfinite(radius_m)) return std::nullopt;
  std::optional<NearestVoxel> best;
  const auto [lo, hi] = key_box(center_I, radius_m);
  index_.for_each_occupied_in(lo, hi, [&](const VoxelKey& k) {
    const double d = distance_to_voxel(center_I, k);
    if (d <= radius_m && (!best || d < best->distance_m)) best = NearestVoxel{grid_.center_of(k), d};
  });
  return best;
}

bool OccupancyMap::sphere_is_free(const Eigen::Vector3d& center_I, double radius_m, bool unknown_is_free) const {
  if (!center_I.allFinite() || !grid_.in_bounds(center_I)) return false;
  if (nearest_occupied(center_I, radius_m)) return false;
  if (unknown_is_free) return true;
  const auto [lo, hi] = key_box(center_I, radius_m);
  for (int z = lo.z; z <= hi.z; ++z)
    for (int y = lo.y; y <= hi.y; ++y)
      for (int x = lo.x; x <= hi.x; ++x) {
        const VoxelKey k{static_cast<std::uint16_t>(x), static_cast<std::uint16_t>(y), static_cast<std::uint16_t>(z)};
        if (distance_to_voxel(center_I, k) <= radius_m && !index_.known(k)) return false;
      }
  return true;
}

std::vector<VoxelKey> OccupancyMap::occupied_voxels() const {
  std::vector<VoxelKey> out;
  out.reserve(index_.occupied_count());
  index_.for_each_occupied([&](const VoxelKey& k) { out.push_back(k); });
  return out;
}

void OccupancyMap::clear() {
  tree_->clear();
  index_.clear();
  ++version_;
  journal_.clear(version_);
}

}  // namespace flockxr::map
