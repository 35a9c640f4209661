#include "sim/core/scripted_operator.hpp"

#include <algorithm>

namespace flockxr::sim {

const Eigen::Vector3d& ScriptedOperator::update(double dt, const Eigen::Vector3d& p_bar) {
  if (!started_) {
    p_ = p_bar;
    started_ = true;
  }
  const Eigen::Vector3d before = p_;
  clock_s_ += dt;
  if (clock_s_ >= script_.start_delay_s && !finished()) {
    if (hold_left_s_ > 0.0) {
      hold_left_s_ -= dt;
    } else {
      const MarkerWaypoint& w = script_.waypoints[next_];
      const Eigen::Vector3d to_go = w.p - p_;
      const double distance = to_go.norm();
      const double step = std::min(distance, std::max(w.speed_mps, 1e-6) * dt);
      const Eigen::Vector3d candidate = distance > 1e-9 ? Eigen::Vector3d(p_ + to_go * (step / distance)) : p_;
      // A hand on a leash: no further from the team than the leash (but never pulled back).
      if ((candidate - p_bar).norm() <= script_.leash_m || (candidate - p_bar).norm() < (p_ - p_bar).norm()) p_ = candidate;
      if ((w.p - p_).norm() < 1e-6) {
        hold_left_s_ = w.hold_s;
        ++next_;
      }
    }
  }
  v_ = dt > 0.0 ? Eigen::Vector3d((p_ - before) / dt) : Eigen::Vector3d::Zero();
  return p_;
}

}  // namespace flockxr::sim
