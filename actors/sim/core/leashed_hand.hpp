#pragma once

#include <Eigen/Core>

#include <algorithm>

namespace flockxr::sim {

/// One step of a simulated operator's hand [m] from `hand` toward `target` at `speed_mps` over
/// `dt_s` [s], on a leash: the hand never gets farther than `leash_m` from the barycentre
/// `p_bar` [m], unless the step brings it closer. Returns where the hand is after the step.
inline Eigen::Vector3d leashed_hand_step(const Eigen::Vector3d& hand, const Eigen::Vector3d& target, double speed_mps,
                                         double dt_s, const Eigen::Vector3d& p_bar, double leash_m) {
  const Eigen::Vector3d to_go = target - hand;
  const double distance = to_go.norm();
  if (distance < 1e-9) return hand;
  const double step = std::min(distance, std::max(speed_mps, 1e-6) * dt_s);
  const Eigen::Vector3d candidate = hand + to_go * (step / distance);
  const double from_team = (candidate - p_bar).norm();
  return from_team <= leash_m || from_team < (hand - p_bar).norm() ? candidate : hand;
}

}  // namespace flockxr::sim
