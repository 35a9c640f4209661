#include "planner/core/heuristic.hpp"

#include <algorithm>
#include <cmath>

namespace flockxr::planner {

double min_time_1d(double distance, double v0, double v_max, double a_max) {
  if (distance <= 0.0) return 0.0;
  // Above the limit (a replan from an over-fast start) the point may keep its speed.
  const double cruise = std::max(v_max, v0);
  if (v0 >= cruise) return distance / cruise;
  const double t_ramp = (cruise - v0) / a_max;
  const double d_ramp = 0.5 * (v0 + cruise) * t_ramp;
  if (distance <= d_ramp) return (-v0 + std::sqrt(v0 * v0 + 2.0 * a_max * distance)) / a_max;
  return t_ramp + (distance - d_ramp) / cruise;
}

double min_time_to_goal(const Eigen::Vector3d& p, const Eigen::Vector3d& v, const Eigen::Vector3d& goal,
                        double tolerance_m, double v_max, double a_max) {
  double t = 0.0;
  for (int k = 0; k < 3; ++k) {
    const double delta = goal[k] - p[k];
    const double gap = std::abs(delta) - tolerance_m;  // to the nearest face of the goal's slab
    if (gap <= 0.0) continue;
    const double toward = delta > 0 ? v[k] : -v[k];
    t = std::max(t, min_time_1d(gap, toward, v_max, a_max));
  }
  return t;
}

}  // namespace flockxr::planner
