#include "team/core/neighbor_grid.hpp"

namespace flockxr::team {

void NeighborGrid::build(std::span<const Eigen::Vector3d> positions, double cell_m) {
  cell_m_ = cell_m;
  positions_ = positions;
  const std::size_t n = positions.size();
  cells_.resize(n);
  cell_index_.clear();
  cell_index_.reserve(n);
  std::vector<std::uint32_t> slot_of(n);
  std::vector<std::uint32_t> counts;
  for (std::size_t i = 0; i < n; ++i) {
    cells_[i] = cell_of(positions[i]);
    const auto [it, inserted] = cell_index_.try_emplace(cell_key(cells_[i].x(), cells_[i].y(), cells_[i].z()),
                                                        static_cast<std::uint32_t>(counts.size()));
    if (inserted) counts.push_back(0);
    slot_of[i] = it->second;
    ++counts[it->second];
  }
  slot_start_.assign(counts.size() + 1, 0);
  for (std::size_t s = 0; s < counts.size(); ++s) slot_start_[s + 1] = slot_start_[s] + counts[s];
  order_.resize(n);
  std::vector<std::uint32_t> fill(slot_start_.begin(), slot_start_.end() - 1);
  for (std::size_t i = 0; i < n; ++i) order_[fill[slot_of[i]]++] = static_cast<std::uint32_t>(i);
}

}  // namespace flockxr::team
