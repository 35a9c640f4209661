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

CohesionLaw::CohesionLaw(const TeamConfig& c)
    : alpha_(c.cohesion_gain),
      epsilon_(c.sigma_epsilon),
      h_(c.bump_h),
      sigma_r_(sigma_norm(c.interaction_radius_m, c.sigma_epsilon)),
      sigma_ref_(sigma_norm(c.desired_distance_m, c.sigma_epsilon)) {}

Eigen::Vector3d CohesionLaw::operator()(const Eigen::Vector3d& p_ji) const {
  const double d2 = p_ji.squaredNorm();
  if (d2 < 1e-18) return Eigen::Vector3d::Zero();
  const double d = std::sqrt(d2);
  const double s = (std::sqrt(1.0 + epsilon_ * d2) - 1.0) / epsilon_;
  const double weight = bump(s / sigma_r_, h_);
  if (weight == 0.0) return Eigen::Vector3d::Zero();
  return (alpha_ * weight * (s - sigma_ref_) / d) * p_ji;
}

Eigen::Vector3d cohesion(const Eigen::Vector3d& p_ji, const TeamConfig& c) { return CohesionLaw(c)(p_ji); }

}  // namespace flockxr::team
