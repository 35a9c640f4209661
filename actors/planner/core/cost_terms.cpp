#include "planner/core/cost_terms.hpp"

#include <cmath>

namespace flockxr::planner {

double control_effort(const Primitive& m) { return m.input.squaredNorm() * m.duration_s; }

std::array<double, kAlignmentNodes> alignment_weights(double duration_s, double t_offset_s, double tau_s) {
  constexpr int kIntervals = kAlignmentNodes - 1;
  const double h = duration_s / kIntervals;
  std::array<double, kAlignmentNodes> w{};
  for (int i = 0; i <= kIntervals; ++i) {
    const double simpson = (i == 0 || i == kIntervals) ? 1.0 : (i % 2 == 1 ? 4.0 : 2.0);
    w[static_cast<std::size_t>(i)] = simpson * std::exp(-(t_offset_s + i * h) / tau_s) * h / 3.0;
  }
  return w;
}

double user_alignment(const Primitive& m, const Eigen::Vector3d& user_force_n,
                      const std::array<double, kAlignmentNodes>& weights) {
  const double magnitude = user_force_n.norm();
  if (!(magnitude > 0.0)) return 0.0;
  const Eigen::Vector3d f_hat = user_force_n / magnitude;
  const double h = m.duration_s / (kAlignmentNodes - 1);
  double sum = 0.0;
  for (int i = 0; i < kAlignmentNodes; ++i) {
    const Eigen::Vector3d v = m.at(i * h).v;
    const double speed = v.norm();
    const double alignment = speed > 1e-9 ? f_hat.dot(v) / speed : 0.0;
    sum += weights[static_cast<std::size_t>(i)] * (1.0 - alignment);
  }
  return magnitude * sum;
}

double user_alignment(const Primitive& m, double t_offset_s, const Eigen::Vector3d& user_force_n, double tau_s) {
  return user_alignment(m, user_force_n, alignment_weights(m.duration_s, t_offset_s, tau_s));
}

double proximity_density(double d, const PlannerConfig& c) { return c.proximity.at(d); }

}  // namespace flockxr::planner

namespace flockxr::planner {

ProximityTable::ProximityTable(const PlannerConfig& config) {
  const auto n = static_cast<std::size_t>(std::ceil(config.proximity.horizon_m * kPerMetre)) + 2;
  table_.resize(n);
  for (std::size_t i = 0; i < n; ++i) table_[i] = static_cast<float>(proximity_density(i / kPerMetre, config));
}

}  // namespace flockxr::planner
