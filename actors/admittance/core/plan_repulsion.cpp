#include "admittance/core/plan_repulsion.hpp"

#include <algorithm>

namespace flockxr::admittance {

Eigen::Vector3d repulsion_across_plan(const Eigen::Vector3d& repulsion_n, const std::optional<PlanPoint>& nearest,
                                      double plan_clearance_m) {
  if (!nearest || nearest->at_end || !(plan_clearance_m > 0.0) || !repulsion_n.allFinite()) return repulsion_n;
  const Eigen::Vector3d& t = nearest->tangent;
  if (!t.allFinite() || t.norm() < 0.5) return repulsion_n;
  const double along = repulsion_n.dot(t);
  if (along >= 0.0) return repulsion_n;
  const double weight = std::clamp(1.0 - nearest->distance_m / plan_clearance_m, 0.0, 1.0);
  return repulsion_n - weight * along * t;
}

}  // namespace flockxr::admittance
