#pragma once

#include "planner/core/planner_config.hpp"
#include "planner/core/primitive.hpp"

#include <Eigen/Core>

#include <array>
#include <vector>

namespace flockxr::planner {

/// Control effort J_q of one primitive: the integral of |input|^2 over its duration
/// ([m^2/s^3] for acceleration control, [m^2/s^5] for jerk control).
double control_effort(const Primitive& primitive);

/// The user alignment term of eq. 2 over one primitive that starts `t_offset_s` after the
/// plan's start: integral of |F| (1 - F_hat . v_hat(t)) e^(-t/tau) dt with t counted from the
/// plan's start [N s]. Where the velocity vanishes v_hat is taken as zero (no alignment).
/// Zero when |F| = 0. Computed by composite Simpson's rule on 8 intervals.
double user_alignment(const Primitive& primitive, double t_offset_s, const Eigen::Vector3d& user_force_n,
                      double tau_s);

/// Number of Simpson nodes used by user_alignment (8 intervals).
inline constexpr int kAlignmentNodes = 9;

/// Simpson weights times e^(-t/tau) at the nodes of a primitive of `duration_s` starting
/// `t_offset_s` after the plan's start, times h/3: the decay part of eq. 2, reusable for
/// every primitive at the same depth.
std::array<double, kAlignmentNodes> alignment_weights(double duration_s, double t_offset_s, double tau_s);

/// eq. 2 over one primitive with precomputed `weights` (see alignment_weights).
double user_alignment(const Primitive& primitive, const Eigen::Vector3d& user_force_n,
                      const std::array<double, kAlignmentNodes>& weights);

/// Obstacle proximity cost density at clearance `distance_m` [N]: eq. 3's profile
/// (config.proximity, see RepulsionProfile). J_c is its integral along the plan [N s].
double proximity_density(double distance_m, const PlannerConfig& config);

/// proximity_density tabulated every millimetre up to the profile's horizon: one lookup instead of two
/// exponentials per collision sample.
class ProximityTable {
 public:
  explicit ProximityTable(const PlannerConfig& config);
  /// Density at clearance `distance_m` [N], within 1 mm of proximity_density.
  double operator()(double distance_m) const {
    if (!(distance_m > 0.0)) return table_.front();
    const double i = distance_m * kPerMetre;
    return i >= static_cast<double>(table_.size() - 1) ? 0.0 : table_[static_cast<std::size_t>(i)];
  }

 private:
  static constexpr double kPerMetre = 1000.0;
  std::vector<float> table_;
};

}  // namespace flockxr::planner
