#pragma once

#include "sim/core/leashed_hand.hpp"
#include "sim/core/marker_operator.hpp"

#include <Eigen/Core>

#include <optional>

namespace flockxr::sim {

/// The team with no operator. The loop moves a team only under a pull (p_r is the
/// barycentre's projection on the plan, and eq. 4 pulls p_c only toward p_r), so a team
/// that follows its planner alone is pulled by an autopilot: the marker goes to the offered
/// plan's point `lead_m` [m] ahead at `speed_mps` [m/s], never farther than `leash_m` [m]
/// from the barycentre, from the first update on. It knows nothing but the plan: it never
/// suggests a route nor leads, and without a plan it rests.
class PlanAutopilot final : public MarkerOperator {
 public:
  PlanAutopilot(double lead_m, double speed_mps, double leash_m) : lead_(lead_m), speed_(speed_mps), leash_(leash_m) {}

  const Eigen::Vector3d& update(double dt_s, const Eigen::Vector3d& p_bar,
                                const std::optional<Eigen::Vector3d>& plan_point) override {
    if (!started_) p_ = p_bar, started_ = true;
    const Eigen::Vector3d before = p_;
    if (plan_point) p_ = leashed_hand_step(p_, *plan_point, speed_, dt_s, p_bar, leash_);
    v_ = dt_s > 0.0 ? Eigen::Vector3d((p_ - before) / dt_s) : Eigen::Vector3d::Zero();
    return p_;
  }
  double current_lead_m() const override { return lead_; }
  const Eigen::Vector3d& velocity() const override { return v_; }

 private:
  double lead_, speed_, leash_;
  bool started_ = false;
  Eigen::Vector3d p_ = Eigen::Vector3d::Zero(), v_ = Eigen::Vector3d::Zero();
};

}  // namespace flockxr::sim
