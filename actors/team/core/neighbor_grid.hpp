#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <span>
#include <unordered_map>
#include <vector>

namespace flockxr::team {

/// A uniform grid over agent positions with cells of the interaction radius: the neighbours
/// within R of an agent lie in its cell and the 26 around it. Building is O(N) (a counting
/// sort into cells), a query is O(agents nearby), so a team step is linear in N at a given
/// density.
class NeighborGrid {
 public:
  /// Rebuilds the grid over `positions` [m] with cell edge `cell_m` > 0.
  void build(std::span<const Eigen::Vector3d> positions, double cell_m);

  /// Calls f(j) for every agent j != i within `radius_m` of agent i.
  template <typename F>
  void for_each_neighbor(std::size_t i, double radius_m, F&& f) const;

 private:
  static std::uint64_t cell_key(int x, int y, int z) {
    return (std::uint64_t(std::uint32_t(x) & 0x1FFFFF)) | (std::uint64_t(std::uint32_t(y) & 0x1FFFFF) << 21) |
           (std::uint64_t(std::uint32_t(z) & 0x1FFFFF) << 42);
  }
  Eigen::Vector3i cell_of(const Eigen::Vector3d& p) const {
    return (p / cell_m_).array().floor().cast<int>();
  }

  double cell_m_ = 1.0;
  std::span<const Eigen::Vector3d> positions_;
  std::vector<Eigen::Vector3i> cells_;
  std::unordered_map<std::uint64_t, std::uint32_t> cell_index_;  ///< cell -> slot
  std::vector<std::uint32_t> slot_start_;                        ///< slot -> first entry in order_
  std::vector<std::uint32_t> order_;                             ///< agents sorted by slot
};

template <typename F>
void NeighborGrid::for_each_neighbor(std::size_t i, double radius_m, F&& f) const {
  const Eigen::Vector3i c = cells_[i];
  const Eigen::Vector3d& p = positions_[i];
  const double r2 = radius_m * radius_m;
  for (int dz = -1; dz <= 1; ++dz)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const auto it = cell_index_.find(cell_key(c.x() + dx, c.y() + dy, c.z() + dz));
        if (it == cell_index_.end()) continue;
        for (std::uint32_t k = slot_start_[it->second]; k < slot_start_[it->second + 1]; ++k) {
          const std::uint32_t j = order_[k];
          if (j == i) continue;
          if ((positions_[j] - p).squaredNorm() <= r2) f(static_cast<std::size_t>(j));
        }
      }
}

}  // namespace flockxr::team
