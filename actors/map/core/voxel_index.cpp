#include "map/core/voxel_index.hpp"

namespace flockxr::map {

bool VoxelIndex::set(const VoxelKey& key, bool occupied) {
  Block& block = blocks_[block_of(key)];
  const int bit = bit_of(key);
  const std::uint64_t mask = std::uint64_t{1} << (bit & 63);
  std::uint64_t& known_word = block.known[bit >> 6];
  std::uint64_t& occupied_word = block.occupied[bit >> 6];
  const bool was_occupied = (occupied_word & mask) != 0;
  if ((known_word & mask) == 0) {
    known_word |= mask;
    ++known_count_;
  }
  if (occupied && !was_occupied) {
    occupied_word |= mask;
    ++occupied_count_;
  } else if (!occupied && was_occupied) {
    occupied_word &= ~mask;
    --occupied_count_;
  }
  return was_occupied;
}

bool VoxelIndex::occupied(const VoxelKey& key) const {
  const auto it = blocks_.find(block_of(key));
  if (it == blocks_.end()) return false;
  const int bit = bit_of(key);
  return (it->second.occupied[bit >> 6] >> (bit & 63)) & 1u;
}

bool VoxelIndex::known(const VoxelKey& key) const {
  const auto it = blocks_.find(block_of(key));
  if (it == blocks_.end()) return false;
  const int bit = bit_of(key);
  return (it->second.known[bit >> 6] >> (bit & 63)) & 1u;
}

void VoxelIndex::clear() {
  blocks_.clear();
  occupied_count_ = 0;
  known_count_ = 0;
}

}  // namespace flockxr::map
