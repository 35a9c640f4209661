#pragma once

#include "common/core/result.hpp"

#include <cmath>

namespace flockxr::planner {

/// Eq. 3's profile, written once: the magnitude of the repulsion at clearance d,
///   F(d) = F_s e^(-lambda d) (1 - e^(h - d)) / (1 - e^h),
/// F_s at d <= 0, falling to 0 at d >= h. The admittance's F_rep (per voxel, on the migration
/// point and on each drone) and the planner's obstacle cost J_c (its integral along the plan)
/// both evaluate it; a scenario's `repulsion:` block sets the one both use.
struct RepulsionProfile {
  double max_force_n = 25.0;  ///< F_s [N], >= 0
  double decay_per_m = 0.55;  ///< lambda [1/m], >= 0
  double horizon_m = 3.0;     ///< h [m], > 0: nothing beyond it

  /// F(d) [N] at clearance `d_m` [m].
  double at(double d_m) const {
    if (d_m >= horizon_m) return 0.0;
    if (d_m <= 0.0) return max_force_n;
    return max_force_n * std::exp(-decay_per_m * d_m) * (1.0 - std::exp(horizon_m - d_m)) / (1.0 - std::exp(horizon_m));
  }
};

/// Success when `profile` is usable, otherwise the reason it is not (kInvalidInput).
inline Result<void> validate(const RepulsionProfile& profile) {
  if (!(profile.max_force_n >= 0.0) || !(profile.decay_per_m >= 0.0) || !std::isfinite(profile.max_force_n) ||
      !std::isfinite(profile.decay_per_m))
    return invalid_input("max_force_n and decay_per_m must be finite and >= 0");
  if (!(profile.horizon_m > 0.0) || !std::isfinite(profile.horizon_m)) return invalid_input("horizon_m must be finite and > 0");
  return {};
}

}  // namespace flockxr::planner
