#include "planner/core/cost_terms.hpp"

#include <cmath>

namespace flockxr::planner {

double control_effort(const Primitive& m) { return m.input.squaredNorm() * m.duration_s; }

double user_alignment(const Primitive& m, double t_offset_s, const Eigen::Vector3d& user_force_n, double tau_s) {
  const double magnitude = user_force_n.norm();
  if (!(magnitude > 0.0)) return 0.0;
  const Eigen::Vector3d f_hat = user_force_n / magnitude;
  constexpr int kIntervals = 8;
  const double h = m.duration_s / kIntervals;
  double sum = 0.0;
  for (int i = 0; i <= kIntervals; ++i) {
    const double t = i * h;
    const Eigen::Vector3d v = m.at(t).v;
    const double speed = v.norm();
    const double alignment = speed > 1e-9 ? f_hat.dot(v) / speed : 0.0;
    const double value = (1.0 - alignment) * std::exp(-(t_offset_s + t) / tau_s);
    const double weight = (i == 0 || i == kIntervals) ? 1.0 : (i % 2 == 1 ? 4.0 : 2.0);
    sum += weight * value;
  }
  return magnitude * sum * h / 3.0;
}

double proximity_density(double d, const PlannerConfig& c) {
  const double h = c.proximity_range_m;
  if (d >= h) return 0.0;
  if (d <= 0.0) return c.proximity_force_n;
  return c.proximity_force_n * std::exp(-c.proximity_decay_per_m * d) * (1.0 - std::exp(h - d)) / (1.0 - std::exp(h));
}

}  // namespace flockxr::planner
