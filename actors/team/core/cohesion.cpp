#include "team/core/cohesion.hpp"

#include <cmath>

namespace flockxr::team {

double sigma_norm(double z, double epsilon) { return (std::sqrt(1.0 + epsilon * z * z) - 1.0) / epsilon; }

double bump(double z, double h) {
  if (z < 0.0) return 0.0;
  if (z < h) return 1.0;
  if (z <= 1.0) return 0.5 * (1.0 + std::cos(M_PI * (z - h) / (1.0 - h)));
  return 0.0;
}

Eigen::Vector3d cohesion(const Eigen::Vector3d& p_ji, const TeamConfig& c) {
  const double d = p_ji.norm();
  if (d < 1e-9) return Eigen::Vector3d::Zero();
  const double s = sigma_norm(d, c.sigma_epsilon);
  const double weight = bump(s / sigma_norm(c.interaction_radius_m, c.sigma_epsilon), c.bump_h);
  if (weight == 0.0) return Eigen::Vector3d::Zero();
  return c.cohesion_gain * weight * (s - sigma_norm(c.desired_distance_m, c.sigma_epsilon)) * (p_ji / d);
}

}  // namespace flockxr::team
