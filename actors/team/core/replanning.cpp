#include "team/core/replanning.hpp"

#include <cmath>

namespace flockxr::team {

planner::State replan_start(const admittance::PathReference& reference, const Eigen::Vector3d& p_bar,
                            const Eigen::Vector3d& v_bar, double max_gap_m) {
  planner::State start;
  start.p = reference.has_path() && (reference.position() - p_bar).norm() <= max_gap_m ? reference.position() : p_bar;
  start.v = v_bar;
  return start;
}

bool pull_changed(const Eigen::Vector3d& now, const Eigen::Vector3d& planned, double angle_deg, double change_n) {
  if (change_n > 0.0 && (now - planned).norm() > change_n) return true;
  if (!(angle_deg > 0.0) || now.norm() < 1e-3 || planned.norm() < 1e-3) return false;
  const double cos_angle = now.dot(planned) / (now.norm() * planned.norm());
  return cos_angle < std::cos(angle_deg * M_PI / 180.0);
}

}  // namespace flockxr::team
