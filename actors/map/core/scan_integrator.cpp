#include "map/core/scan_integrator.hpp"

#include <cmath>
#include <cstdlib>

namespace flockxr::map {

ScanIntegrator::ScanIntegrator(double resolution_m, double max_range_m)
    : resolution_m_(resolution_m),
      max_range_m_(max_range_m),
      half_(static_cast<int>(std::ceil(max_range_m / resolution_m)) + 2),
      edge_(2 * half_ + 1),
      marks_(static_cast<std::size_t>(edge_) * edge_ * edge_, 0) {
  touched_.reserve(1 << 14);
}

void ScanIntegrator::mark(int index, std::uint8_t bits) {
  std::uint8_t& m = marks_[static_cast<std::size_t>(index)];
  if (m == 0) touched_.push_back(index);
  m |= bits;
}

// Amanatides-Woo traversal in voxel units from the sensor to the centre of `end_cell`,
// marking every voxel before the end voxel free.
void ScanIntegrator::cast_free(const Eigen::Vector3d& origin_vox, const Eigen::Vector3i& origin_cell,
                               const Eigen::Vector3i& end_cell) {
  const Eigen::Vector3d target = end_cell.cast<double>() + Eigen::Vector3d::Constant(0.5);
  const Eigen::Vector3d dir = target - origin_vox;
  Eigen::Vector3i cell = origin_cell;
  Eigen::Vector3i step;
  Eigen::Vector3d t_max, t_delta;
  for (int a = 0; a < 3; ++a) {
    if (dir[a] > 0) {
      step[a] = 1;
      t_delta[a] = 1.0 / dir[a];
      t_max[a] = (cell[a] + 1 - origin_vox[a]) * t_delta[a];
    } else if (dir[a] < 0) {
      step[a] = -1;
      t_delta[a] = -1.0 / dir[a];
      t_max[a] = (origin_vox[a] - cell[a]) * t_delta[a];
    } else {
      step[a] = 0;
      t_delta[a] = INFINITY;
      t_max[a] = INFINITY;
    }
  }
  const Eigen::Vector3i span = (end_cell - origin_cell).cwiseAbs();
  int steps_left = span.sum();  // a 6-connected walk from origin to end has exactly this many steps
  while (steps_left-- > 0) {
    const Eigen::Vector3i rel = cell - origin_cell;
    mark(window_index(rel.x(), rel.y(), rel.z()), kFree);
    int axis = t_max.x() < t_max.y() ? (t_max.x() < t_max.z() ? 0 : 2) : (t_max.y() < t_max.z() ? 1 : 2);
    // Never step past the end cell on an axis (floating error at voxel corners).
    if (cell[axis] == end_cell[axis]) {
      axis = -1;
      for (int a = 0; a < 3; ++a)
        if (cell[a] != end_cell[a] && (axis < 0 || t_max[a] < t_max[axis])) axis = a;
      if (axis < 0) break;
    }
    cell[axis] += step[axis];
    t_max[axis] += t_delta[axis];
  }
}

ScanStats ScanIntegrator::integrate(std::span<const Eigen::Vector3f> points_body, const Eigen::Isometry3d& T_I_B,
                                    std::vector<ScanUpdate>& out) {
  ScanStats stats;
  stats.points = points_body.size();
  const Eigen::Matrix3f R = T_I_B.linear().cast<float>();
  const Eigen::Vector3f t = T_I_B.translation().cast<float>();
  const Eigen::Vector3d origin = T_I_B.translation();
  const double inv_res = 1.0 / resolution_m_;
  const Eigen::Vector3d origin_vox = origin * inv_res;
  const Eigen::Vector3i origin_cell = origin_vox.array().floor().cast<int>();
  const float max_range = static_cast<float>(max_range_m_);

  for (const Eigen::Vector3f& pb : points_body) {
    if (!pb.allFinite()) {
      ++stats.points_rejected;
      continue;
    }
    const float range = pb.norm();
    if (range < 1e-6f) {
      ++stats.points_rejected;
      continue;
    }
    const bool truncated = range > max_range;
    const Eigen::Vector3f pb_cut = truncated ? Eigen::Vector3f(pb * (max_range / range)) : pb;
    const Eigen::Vector3d p = (R * pb_cut + t).cast<double>();
    const Eigen::Vector3i end_cell = (p * inv_res).array().floor().cast<int>();
    const Eigen::Vector3i rel = end_cell - origin_cell;
    if (std::abs(rel.x()) > half_ || std::abs(rel.y()) > half_ || std::abs(rel.z()) > half_) {
      ++stats.points_rejected;  // cannot happen for finite points within range; kept as a guard
      continue;
    }
    const int idx = window_index(rel.x(), rel.y(), rel.z());
    if (truncated) ++stats.points_truncated;
    const std::uint8_t end_bits = truncated ? std::uint8_t{kRayDone} : std::uint8_t{kRayDone | kOccupied};
    const std::uint8_t before = marks_[static_cast<std::size_t>(idx)];
    if ((before & kRayDone) == 0) {
      ++stats.rays_cast;
      cast_free(origin_vox, origin_cell, end_cell);
    }
    if ((before & end_bits) != end_bits) mark(idx, end_bits);
  }

  out.reserve(out.size() + touched_.size());
  for (const int idx : touched_) {
    std::uint8_t& m = marks_[static_cast<std::size_t>(idx)];
    const bool occupied = (m & kOccupied) != 0;
    const bool crossed = (m & kFree) != 0;
    m = 0;
    if (!occupied && !crossed) continue;  // a truncated end voxel: OctoMap leaves it untouched
    const int dx = idx % edge_ - half_;
    const int dy = (idx / edge_) % edge_ - half_;
    const int dz = idx / (edge_ * edge_) - half_;
    out.push_back({VoxelKey{static_cast<std::uint16_t>(origin_cell.x() + dx + VoxelGrid::kKeyOffset),
                            static_cast<std::uint16_t>(origin_cell.y() + dy + VoxelGrid::kKeyOffset),
                            static_cast<std::uint16_t>(origin_cell.z() + dz + VoxelGrid::kKeyOffset)},
                   occupied});
  }
  touched_.clear();
  return stats;
}

}  // namespace flockxr::map
