#pragma once

#include "sim/core/marker_operator.hpp"

#include <Eigen/Core>

#include <optional>
#include <vector>

namespace flockxr::sim {

/// One step of the scripted operator's script.
struct OperatorStep {
  enum class Kind {
    kWaypoint,    ///< drag the marker to `p` (for at most `duration_s`), then wait `hold_s`
    kFollowPlan,  ///< drag the marker along the current plan, `lead_m` ahead of the team, for `duration_s`
  };
  Kind kind = Kind::kWaypoint;
  Eigen::Vector3d p = Eigen::Vector3d::Zero();  ///< waypoint [m]
  double speed_mps = 0.3;                        ///< hand speed [m/s], > 0
  double hold_s = 0.0;                           ///< pause after a waypoint [s]
  double lead_m = 1.0;                           ///< how far ahead on the plan [m]
  /// How long to follow the plan, or the most time spent reaching a waypoint [s].
  double duration_s = 1e9;
};

/// A person dragging the marker: it starts on the barycentre, waits `start_delay_s`, then
/// works through the steps; like a hand on a leash it never gets farther than `leash_m`
/// ahead of the team's barycentre (it waits for the team).
struct OperatorScript {
  std::vector<OperatorStep> steps;
  double start_delay_s = 2.0;
  double leash_m = 1.0;
  /// When and where the operator model (PlanFollowingOperator: flockxr-study, both conditions)
  /// suggests the safer route; the scripted steps do not use it.
  struct Suggestion {
    /// Its moment: when the barycentre's true clearance first falls below this [m], > 0 (the
    /// paper's scripted moment, t = 8 s, is at 1.24 m from the columns).
    double within_m = 1.25;
    /// Where: the point of the safer route this far ahead of the barycentre's projection on
    /// it [m], > 0 (beyond the leash the hand goes as far as the leash lets it).
    double ahead_m = 2.5;
    /// The safer route keeps this clearance from the true geometry where the scene allows
    /// it [m], > 0: the team's spread (~0.5 m) plus the planner's radius (0.5 m).
    double clearance_m = 1.0;
  } suggestion;
  /// When the operator model (PlanFollowingOperator) stops following the offered plan and
  /// leads the marker along the true route to the goal (the shortest that keeps the
  /// planner's clearance, with more room where the scene has it), and when it lets go again.
  /// "Progress" is the shrinking of that route's length from the barycentre to the goal.
  struct Lead {
    /// It leads when the team has made less than stall_m [m] of progress in the last
    /// stall_s [s] of following (> 0 both) ...
    double stall_s = 6.0;
    double stall_m = 0.5;
    /// ... or when the offered plan has headed away (its point ahead no nearer the goal by
    /// the route than the barycentre: into a dead end, or back) for away_s [s] (> 0).
    double away_s = 1.0;
    /// It lets go, and follows the plan again, once the team has made release_m [m] of
    /// progress since it began leading and the plan has headed toward the goal for away_s.
    double release_m = 1.0;
    /// While leading, the marker goes to the route's point this far ahead of the team [m]
    /// (the farthest point up to it that the team sees in a straight line).
    double ahead_m = 2.5;
  } lead;
};

/// The scripted operator of the experiment and of headless clients.
class ScriptedOperator final : public MarkerOperator {
 public:
  explicit ScriptedOperator(OperatorScript script) : script_(std::move(script)) {}

  /// Advances by `dt_s` [s] given the team's barycentre [m] and, for plan-following steps,
  /// the point of the current plan `lead_m` ahead of the team (none: the marker waits).
  /// Returns the marker position; the first call puts it on the barycentre.
  const Eigen::Vector3d& update(double dt_s, const Eigen::Vector3d& p_bar,
                                const std::optional<Eigen::Vector3d>& plan_point = std::nullopt) override;

  /// Lead distance wanted by the current step (for the caller's plan_point) [m].
  double current_lead_m() const override;
  const Eigen::Vector3d& position() const { return p_; }
  /// Marker velocity over the last update [m/s].
  const Eigen::Vector3d& velocity() const override { return v_; }
  /// True once every step is done.
  bool finished() const { return next_ >= script_.steps.size(); }

 private:
  void move_toward(const Eigen::Vector3d& target, double speed, double dt, const Eigen::Vector3d& p_bar);

  OperatorScript script_;
  Eigen::Vector3d p_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_ = Eigen::Vector3d::Zero();
  bool started_ = false;
  double clock_s_ = 0.0;
  double step_clock_s_ = 0.0;
  double hold_left_s_ = 0.0;
  std::size_t next_ = 0;
};

}  // namespace flockxr::sim
