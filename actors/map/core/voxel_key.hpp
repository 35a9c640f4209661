#pragma once

#include <Eigen/Core>

#include <cmath>
#include <cstdint>
#include <functional>

namespace flockxr::map {

/// Integer address of a voxel, identical to OctoMap's OcTreeKey at tree depth 16:
/// key = floor(coordinate / resolution) + 32768 on each axis.
struct VoxelKey {
  std::uint16_t x = 0;
  std::uint16_t y = 0;
  std::uint16_t z = 0;

  friend bool operator==(const VoxelKey&, const VoxelKey&) = default;
};

/// Packs a key into one integer (x in the low 16 bits).
inline std::uint64_t pack(const VoxelKey& k) {
  return std::uint64_t{k.x} | (std::uint64_t{k.y} << 16) | (std::uint64_t{k.z} << 32);
}

struct VoxelKeyHash {
  std::size_t operator()(const VoxelKey& k) const noexcept {
    return std::hash<std::uint64_t>{}(pack(k) * 0x9E3779B97F4A7C15ull);
  }
};

/// The voxel lattice: conversions between inertial coordinates [m] and keys.
struct VoxelGrid {
  static constexpr int kKeyOffset = 32768;
  /// Half the representable extent on each axis [voxels].
  static constexpr int kMaxCells = 32767;

  double resolution_m = 0.2;

  /// Integer voxel coordinate (key minus offset) holding coordinate `c` [m].
  int cell_of(double c) const { return static_cast<int>(std::floor(c / resolution_m)); }

  /// True when `p` lies inside the representable map (about +-6.5 km at 0.2 m).
  bool in_bounds(const Eigen::Vector3d& p) const {
    const double limit = kMaxCells * resolution_m;
    return p.allFinite() && (p.array().abs() < limit).all();
  }

  /// Key of the voxel holding `p`; `p` must be in bounds.
  VoxelKey key_of(const Eigen::Vector3d& p) const {
    return {static_cast<std::uint16_t>(cell_of(p.x()) + kKeyOffset),
            static_cast<std::uint16_t>(cell_of(p.y()) + kKeyOffset),
            static_cast<std::uint16_t>(cell_of(p.z()) + kKeyOffset)};
  }

  /// Centre of the voxel `k` [m].
  Eigen::Vector3d center_of(const VoxelKey& k) const {
    return {(int{k.x} - kKeyOffset + 0.5) * resolution_m, (int{k.y} - kKeyOffset + 0.5) * resolution_m,
            (int{k.z} - kKeyOffset + 0.5) * resolution_m};
  }
};

}  // namespace flockxr::map
