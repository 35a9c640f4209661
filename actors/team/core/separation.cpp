#include "team/core/separation.hpp"

#include <algorithm>
#include <cmath>

namespace flockxr::team {

ApproachLimit neighbour_limit(const Eigen::Vector3d& toward, double distance_m, double floor_m, double brake_mps2) {
  return {toward, std::sqrt(std::max(0.0, brake_mps2 * (distance_m - floor_m)))};
}

ApproachLimit obstacle_limit(const NearestObstacle& nearest, double standoff_m, double brake_mps2) {
  return {-nearest.away, std::sqrt(2.0 * brake_mps2 * std::max(0.0, nearest.distance_m - standoff_m))};
}

namespace {
bool keeps(const Eigen::Vector3d& v, std::span<const ApproachLimit> limits, double tolerance) {
  for (const ApproachLimit& l : limits)
    if (v.dot(l.toward) > l.allowed_mps + tolerance) return false;
  return true;
}
}  // namespace

Eigen::Vector3d hold_limits(const Eigen::Vector3d& a, const Eigen::Vector3d& v, std::span<const ApproachLimit> limits,
                            double max_accel_mps2, double dt) {
  if (limits.empty() || !(dt > 0.0) || !a.allFinite() || !v.allFinite()) return a;
  Eigen::Vector3d target = v + a * dt;
  if (keeps(target, limits, 0.0)) return a;
  // Alternating projections onto the half-spaces v' . toward <= allowed: with two or three
  // limits they meet within a few rounds.
  for (int round = 0; round < 16 && !keeps(target, limits, 1e-9); ++round)
    for (const ApproachLimit& l : limits) {
      const double excess = target.dot(l.toward) - l.allowed_mps;
      if (excess > 0.0) target -= excess * l.toward;
    }
  // Whatever the projections left, rest keeps every limit (each allows >= 0) and the limits
  // are half-spaces, so the largest scale of `target` toward rest that keeps them all does.
  double scale = 1.0;
  for (const ApproachLimit& l : limits) {
    const double along = target.dot(l.toward);
    if (along > l.allowed_mps) scale = std::min(scale, l.allowed_mps / along);
  }
  target *= scale;
  const Eigen::Vector3d out = (target - v) / dt;
  const double n = out.norm();
  return n > max_accel_mps2 ? Eigen::Vector3d(out * (max_accel_mps2 / n)) : out;
}

}  // namespace flockxr::team
