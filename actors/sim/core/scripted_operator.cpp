#include "sim/core/scripted_operator.hpp"

#include "sim/core/leashed_hand.hpp"

#include <algorithm>

namespace flockxr::sim {

double ScriptedOperator::current_lead_m() const { return finished() ? 0.0 : script_.steps[next_].lead_m; }

void ScriptedOperator::move_toward(const Eigen::Vector3d& target, double speed, double dt, const Eigen::Vector3d& p_bar) {
  p_ = leashed_hand_step(p_, target, speed, dt, p_bar, script_.leash_m);
}

const Eigen::Vector3d& ScriptedOperator::update(double dt, const Eigen::Vector3d& p_bar,
                                                const std::optional<Eigen::Vector3d>& plan_point) {
  if (!started_) {
    p_ = p_bar;
    started_ = true;
  }
  const Eigen::Vector3d before = p_;
  clock_s_ += dt;
  if (clock_s_ >= script_.start_delay_s && !finished()) {
    const OperatorStep& step = script_.steps[next_];
    step_clock_s_ += dt;
    if (step.kind == OperatorStep::Kind::kFollowPlan) {
      if (plan_point) move_toward(*plan_point, step.speed_mps, dt, p_bar);
      if (step_clock_s_ >= step.duration_s) {
        ++next_;
        step_clock_s_ = 0.0;
      }
    } else if (hold_left_s_ > 0.0) {
      hold_left_s_ -= dt;
      if (hold_left_s_ <= 0.0) {
        ++next_;
        step_clock_s_ = 0.0;
      }
    } else {
      move_toward(step.p, step.speed_mps, dt, p_bar);
      // Reached, or given up on after duration_s (a hand on a leash that cannot get there).
      if ((step.p - p_).norm() < 1e-6 || step_clock_s_ >= step.duration_s) {
        hold_left_s_ = step.hold_s;
        if (hold_left_s_ <= 0.0) {
          ++next_;
          step_clock_s_ = 0.0;
        }
      }
    }
  }
  v_ = dt > 0.0 ? Eigen::Vector3d((p_ - before) / dt) : Eigen::Vector3d::Zero();
  return p_;
}

}  // namespace flockxr::sim
