#include "admittance/core/repulsion.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace flockxr::admittance {

double voxel_repulsion(double d, const RepulsionConfig& c) { return c.at(d); }

namespace {

/// Sector 0..26 of a direction: each component quantised to -1, 0, 1 at cos(67.5 deg).
int sector_of(const Eigen::Vector3d& u) {
  constexpr double kEdge = 0.38268343236;
  int s = 0;
  for (int a = 0; a < 3; ++a) s = s * 3 + (u[a] > kEdge ? 2 : (u[a] < -kEdge ? 0 : 1));
  return s;
}

Eigen::Vector3d capped(const Eigen::Vector3d& f, double cap) {
  const double n = f.norm();
  return n > cap ? Eigen::Vector3d(f * (cap / n)) : f;
}

}  // namespace

Eigen::Vector3d repulsion_force(const Eigen::Vector3d& p, std::span<const Eigen::Vector3d> voxels,
                                const RepulsionConfig& c) {
  const double half = 0.5 * c.voxel_size_m;
  Eigen::Vector3d total = Eigen::Vector3d::Zero();
  switch (c.aggregation) {
    case RepulsionAggregation::kSumCapped: {
      for (const auto& v : voxels) {
        if (v.z() < c.ground_height_m) continue;
        const Eigen::Vector3d away = p - v;
        const double r = away.norm();
        if (r < 1e-9) continue;
        total += voxel_repulsion(r - half, c) * (away / r);
      }
      return capped(total, c.max_force_n);
    }
    case RepulsionAggregation::kNearest:
    case RepulsionAggregation::kNearestPerDirection: {
      const bool per_direction = c.aggregation == RepulsionAggregation::kNearestPerDirection;
      std::array<double, 27> nearest;
      std::array<Eigen::Vector3d, 27> direction;
      nearest.fill(std::numeric_limits<double>::infinity());
      for (const auto& v : voxels) {
        if (v.z() < c.ground_height_m) continue;
        const Eigen::Vector3d away = p - v;
        const double r = away.norm();
        if (r < 1e-9 || r - half >= c.horizon_m) continue;
        const Eigen::Vector3d u = away / r;
        const int s = per_direction ? sector_of(-u) : 0;
        if (r < nearest[static_cast<std::size_t>(s)]) {
          nearest[static_cast<std::size_t>(s)] = r;
          direction[static_cast<std::size_t>(s)] = u;
        }
      }
      double strongest = 0.0;
      for (std::size_t s = 0; s < nearest.size(); ++s) {
        if (!std::isfinite(nearest[s])) continue;
        const double f = voxel_repulsion(nearest[s] - half, c);
        strongest = std::max(strongest, f);
        total += f * direction[s];
      }
      // A wall fills several sectors: the sum keeps their combined direction, its magnitude
      // is that of the strongest single sector (opposite sectors still cancel).
      return capped(total, strongest);
    }
  }
  return total;
}

}  // namespace flockxr::admittance
