#pragma once

#include "map/core/voxel_key.hpp"

#include <array>
#include <cstdint>
#include <unordered_map>

namespace flockxr::map {

/// A sparse bit index of which voxels are known (observed) and which are occupied, in
/// blocks of 8x8x8 voxels. OctoMap stays the probabilistic store; this index mirrors its
/// occupied/known state so that window queries (distance fields, neighbourhoods, snapshots)
/// cost O(blocks touched) instead of one tree descent per voxel.
class VoxelIndex {
 public:
  static constexpr int kBlockBits = 3;
  static constexpr int kBlockEdge = 1 << kBlockBits;

  /// Records the state of voxel `key`. Returns whether it was occupied before.
  bool set(const VoxelKey& key, bool occupied);

  bool occupied(const VoxelKey& key) const;
  bool known(const VoxelKey& key) const;

  /// Number of occupied voxels.
  std::size_t occupied_count() const { return occupied_count_; }
  /// Number of observed voxels (free or occupied).
  std::size_t known_count() const { return known_count_; }

  void clear();

  /// Calls f(VoxelKey) for every occupied voxel with lo <= key <= hi on every axis.
  template <typename F>
  void for_each_occupied_in(const VoxelKey& lo, const VoxelKey& hi, F&& f) const;
  /// Calls f(VoxelKey) for every known voxel with lo <= key <= hi on every axis.
  template <typename F>
  void for_each_known_in(const VoxelKey& lo, const VoxelKey& hi, F&& f) const;
  /// Calls f(VoxelKey) for every occupied voxel of the map.
  template <typename F>
  void for_each_occupied(F&& f) const;

 private:
  struct Block {
    std::array<std::uint64_t, 8> known{};
    std::array<std::uint64_t, 8> occupied{};
  };

  static std::uint64_t block_id(int bx, int by, int bz) {
    return std::uint64_t(bx) | (std::uint64_t(by) << 16) | (std::uint64_t(bz) << 32);
  }
  static std::uint64_t block_of(const VoxelKey& k) {
    return block_id(k.x >> kBlockBits, k.y >> kBlockBits, k.z >> kBlockBits);
  }
  static int bit_of(const VoxelKey& k) {
    constexpr int m = kBlockEdge - 1;
    return (k.x & m) | ((k.y & m) << 3) | ((k.z & m) << 6);
  }
  template <typename F>
  void for_each_in(const VoxelKey& lo, const VoxelKey& hi, bool occupied_only, F&& f) const;

  std::unordered_map<std::uint64_t, Block> blocks_;
  std::size_t occupied_count_ = 0;
  std::size_t known_count_ = 0;
};

template <typename F>
void VoxelIndex::for_each_in(const VoxelKey& lo, const VoxelKey& hi, bool occupied_only, F&& f) const {
  for (int bz = lo.z >> kBlockBits; bz <= (hi.z >> kBlockBits); ++bz) {
    for (int by = lo.y >> kBlockBits; by <= (hi.y >> kBlockBits); ++by) {
      for (int bx = lo.x >> kBlockBits; bx <= (hi.x >> kBlockBits); ++bx) {
        const auto it = blocks_.find(block_id(bx, by, bz));
        if (it == blocks_.end()) continue;
        const auto& words = occupied_only ? it->second.occupied : it->second.known;
        for (int w = 0; w < 8; ++w) {
          std::uint64_t bits = words[w];
          while (bits != 0) {
            const int b = w * 64 + __builtin_ctzll(bits);
            bits &= bits - 1;
            const VoxelKey k{static_cast<std::uint16_t>((bx << kBlockBits) | (b & 7)),
                             static_cast<std::uint16_t>((by << kBlockBits) | ((b >> 3) & 7)),
                             static_cast<std::uint16_t>((bz << kBlockBits) | (b >> 6))};
            if (k.x < lo.x || k.x > hi.x || k.y < lo.y || k.y > hi.y || k.z < lo.z || k.z > hi.z) continue;
            f(k);
          }
        }
      }
    }
  }
}

template <typename F>
void VoxelIndex::for_each_occupied_in(const VoxelKey& lo, const VoxelKey& hi, F&& f) const {
  for_each_in(lo, hi, true, f);
}

template <typename F>
void VoxelIndex::for_each_known_in(const VoxelKey& lo, const VoxelKey& hi, F&& f) const {
  for_each_in(lo, hi, false, f);
}

template <typename F>
void VoxelIndex::for_each_occupied(F&& f) const {
  for (const auto& [id, block] : blocks_) {
    const int bx = static_cast<int>(id & 0xFFFF), by = static_cast<int>((id >> 16) & 0xFFFF),
              bz = static_cast<int>(id >> 32);
    for (int w = 0; w < 8; ++w) {
      std::uint64_t bits = block.occupied[w];
      while (bits != 0) {
        const int b = w * 64 + __builtin_ctzll(bits);
        bits &= bits - 1;
        f(VoxelKey{static_cast<std::uint16_t>((bx << kBlockBits) | (b & 7)),
                   static_cast<std::uint16_t>((by << kBlockBits) | ((b >> 3) & 7)),
                   static_cast<std::uint16_t>((bz << kBlockBits) | (b >> 6))});
      }
    }
  }
}

}  // namespace flockxr::map
