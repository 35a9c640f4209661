#include "team/core/obstacle_standoff.hpp"

#include <algorithm>
#include <cmath>

namespace flockxr::team {

std::optional<NearestObstacle> nearest_obstacle(const Eigen::Vector3d& p, std::span<const Eigen::Vector3d> voxels,
                                                double voxel_size_m, double ground_height_m, double reach_m) {
  const double half = 0.5 * voxel_size_m;
  std::optional<NearestObstacle> best;
  double best_d = reach_m;
  for (const auto& c : voxels) {
    if (c.z() < ground_height_m) continue;
    // The distance to the voxel's cube, not to its inscribed sphere: a wall of voxels is as
    // near as its face.
    const Eigen::Vector3d d = p - c;
    const Eigen::Vector3d outside = (d.cwiseAbs().array() - half).max(0.0).matrix().cwiseProduct(d.cwiseSign());
    const double r = outside.norm();
    if (r >= best_d) continue;
    best_d = r;
    // Inside the cube (r = 0) the way out is from its centre.
    const Eigen::Vector3d away = r > 1e-9 ? Eigen::Vector3d(outside / r) : d.normalized();
    if (!away.allFinite()) continue;
    best = NearestObstacle{r, away};
  }
  return best;
}

Eigen::Vector3d hold_standoff(const Eigen::Vector3d& a, const Eigen::Vector3d& v,
                              const std::optional<NearestObstacle>& nearest, double standoff_m, double brake_mps2,
                              double max_accel_mps2, double dt) {
  if (!nearest || !(dt > 0.0) || !(brake_mps2 > 0.0) || !a.allFinite() || !v.allFinite()) return a;
  const Eigen::Vector3d& n = nearest->away;
  const double allowed = std::sqrt(2.0 * brake_mps2 * std::max(0.0, nearest->distance_m - standoff_m));
  const double approach = -(v + a * dt).dot(n);
  if (approach <= allowed) return a;
  // The acceleration along `away` that brings the approach speed back onto the envelope.
  const double along = a.dot(n) + (approach - allowed) / dt;
  Eigen::Vector3d out = a + (approach - allowed) / dt * n;
  if (out.norm() <= max_accel_mps2) return out;
  const double braking = std::min(along, max_accel_mps2);
  const Eigen::Vector3d across = out - along * n;
  const double room = std::sqrt(std::max(0.0, max_accel_mps2 * max_accel_mps2 - braking * braking));
  const double across_norm = across.norm();
  return braking * n + (across_norm > room ? Eigen::Vector3d(across * (room / across_norm)) : across);
}

}  // namespace flockxr::team
