#pragma once

#include "team/core/team_config.hpp"

#include <Eigen/Core>

namespace flockxr::team {

/// sigma-norm of a length: (sqrt(1 + eps z^2) - 1) / eps [m-like].
double sigma_norm(double z, double epsilon);

/// Olfati-Saber's bump function rho_h: 1 on [0, h), a cosine fade on [h, 1], 0 beyond.
double bump(double z, double h);

/// Cohesion phi(p_ji) of eq. 6 [m/s^2] for the offset p_ji = p_j - p_i [m]: a spring in
/// sigma space that attracts beyond d_ref, repels inside it and fades to zero at R.
/// Holds sigma(R) and sigma(d_ref) so that a pair costs one square root and one cosine.
class CohesionLaw {
 public:
  explicit CohesionLaw(const TeamConfig& config);
  Eigen::Vector3d operator()(const Eigen::Vector3d& p_ji) const;

 private:
  double alpha_, epsilon_, h_, sigma_r_, sigma_ref_;
};

/// The same for one pair, without the precomputation.
Eigen::Vector3d cohesion(const Eigen::Vector3d& p_ji, const TeamConfig& config);

}  // namespace flockxr::team
