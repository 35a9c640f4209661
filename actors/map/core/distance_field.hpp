#pragma once

#include "map/core/voxel_key.hpp"

#include <Eigen/Core>

#include <vector>

namespace flockxr::map {

class OccupancyMap;

/// An exact Euclidean distance transform of the occupied voxels inside a box of the map,
/// built in O(voxels in the box) (Felzenszwalb & Huttenlocher's separable transform) from
/// the map's voxel index. The planner builds one per replan over its horizon; J_c, collision
/// checks and repulsion read it in O(1).
///
/// Distances are between voxel centres [m]: 0 in an occupied voxel, the resolution next to
/// one. Obstacles outside the box are not seen; make the box larger than the region of
/// interest by the largest distance that matters.
class DistanceField {
 public:
  /// Treatment of voxels that no ray has reached.
  enum class Unknown { kFree, kOccupied };

  DistanceField() = default;

  /// Builds the field over the voxels intersecting the axis-aligned box [lo_I, hi_I] [m].
  static DistanceField build(const OccupancyMap& map, const Eigen::Vector3d& lo_I, const Eigen::Vector3d& hi_I,
                             Unknown unknown = Unknown::kFree);

  /// Distance from the centre of the voxel holding `p_I` to the nearest occupied voxel
  /// centre [m]; +infinity when the box holds no obstacle; 0 outside the box (nothing is
  /// known to be safe there).
  double distance_at(const Eigen::Vector3d& p_I) const {
    const Eigen::Vector3i c = cell_of(p_I);
    if ((c.array() < 0).any() || (c.array() >= dims_.array()).any()) return 0.0;
    return distance_m_[static_cast<std::size_t>(linear(c))];
  }

  /// Distance from `p_I` itself to the surface of the nearest occupied voxel (its cube) [m],
  /// exact where it is below `within_m`; elsewhere a lower bound of it that is at least
  /// `within_m`. 0 outside the box, as distance_at. A check "clearance >= r" with
  /// within_m = r therefore holds at the point, not only at its voxel's centre. Cheap far from
  /// obstacles (a bound from distance_at: the point is at most |p - centre| from its voxel's
  /// centre, and every cube lies within half a voxel's diagonal of its own centre); near them
  /// it scans the occupied cells within `within_m` of the point.
  double surface_distance_at(const Eigen::Vector3d& p_I, double within_m) const;

  /// True when `p_I` lies inside the box.
  bool contains(const Eigen::Vector3d& p_I) const {
    const Eigen::Vector3i c = cell_of(p_I);
    return (c.array() >= 0).all() && (c.array() < dims_.array()).all();
  }

  /// Gradient of the distance by central differences [m/m], pointing away from obstacles;
  /// zero where the field is flat or at the box's edge.
  Eigen::Vector3d gradient_at(const Eigen::Vector3d& p_I) const;

  double resolution_m() const { return resolution_m_; }
  const Eigen::Vector3i& dims() const { return dims_; }
  /// Lower corner of the box actually covered (voxel-aligned) [m].
  Eigen::Vector3d lower_corner() const { return origin_cell_.cast<double>() * resolution_m_; }
  std::size_t occupied_cells() const { return occupied_cells_; }

  /// Cell of the box holding `p_I` (may lie outside 0 .. dims - 1).
  Eigen::Vector3i cell_of(const Eigen::Vector3d& p_I) const {
    return Eigen::Vector3i(static_cast<int>(std::floor(p_I.x() * inv_res_)),
                           static_cast<int>(std::floor(p_I.y() * inv_res_)),
                           static_cast<int>(std::floor(p_I.z() * inv_res_))) -
           origin_cell_;
  }
  /// Centre of cell `c` [m].
  Eigen::Vector3d cell_center(const Eigen::Vector3i& c) const {
    return ((c + origin_cell_).cast<double>() + Eigen::Vector3d::Constant(0.5)) * resolution_m_;
  }
  /// Distance at cell `c`, which must lie inside the box [m].
  double distance_at_cell(const Eigen::Vector3i& c) const { return distance_m_[static_cast<std::size_t>(linear(c))]; }
  /// Row-major index of cell `c` (x fastest).
  long linear(const Eigen::Vector3i& c) const { return (long(c.z()) * dims_.y() + c.y()) * dims_.x() + c.x(); }

 private:

  double resolution_m_ = 0.2;
  double inv_res_ = 5.0;
  Eigen::Vector3i origin_cell_ = Eigen::Vector3i::Zero();
  Eigen::Vector3i dims_ = Eigen::Vector3i::Zero();
  std::vector<float> distance_m_;
  std::size_t occupied_cells_ = 0;
};

}  // namespace flockxr::map
