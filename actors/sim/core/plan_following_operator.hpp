#pragma once

#include "sim/core/clearance_grid.hpp"
#include "sim/core/marker_operator.hpp"
#include "sim/core/scripted_operator.hpp"
#include "sim/core/world.hpp"

#include <Eigen/Core>

#include <optional>

namespace flockxr::sim {

/// How the operator model drags and when and where it suggests; one set for both conditions.
struct PlanFollowingOperatorConfig {
  double start_delay_s = 2.0;      ///< the marker rests on the team this long first [s]
  double leash_m = 2.0;            ///< the hand never gets farther than this ahead of the barycentre [m]
  double lead_m = 1.5;             ///< while following, the marker goes to the plan's point this far ahead [m]
  double follow_speed_mps = 0.4;   ///< hand speed while following [m/s], > 0
  double suggest_speed_mps = 0.5;  ///< hand speed toward the suggestion [m/s], > 0
  double suggest_timeout_s = 6.0;  ///< gives up reaching the suggestion after this [s]
  double hold_s = 2.0;             ///< then holds the marker there this long [s]
  /// The moment, the suggestion's look-ahead and the safer route's clearance cap [m]: the
  /// scenario's operator.suggestion (OperatorScript::Suggestion documents them).
  double suggest_within_m = OperatorScript::Suggestion{}.within_m;
  double suggest_ahead_m = OperatorScript::Suggestion{}.ahead_m;
  double safe_clearance_m = OperatorScript::Suggestion{}.clearance_m;
  double route_cell_m = 0.05;  ///< cell of the safer route's grid [m]
};

/// The operator parameters a scenario's script gives: start delay and leash, the suggestion's
/// moment, look-ahead and clearance, lead and speed of its first plan-following step, speed,
/// time-out and hold of its first waypoint; the rest keep `defaults`.
PlanFollowingOperatorConfig operator_config_from_script(const OperatorScript& script,
                                                        const PlanFollowingOperatorConfig& defaults = {});

/// The operator of the paper on any scene: it drags the marker along the offered plan (lead,
/// leash), and at its moment suggests the safer route, the route of largest clearance on the
/// true geometry (ClearanceGrid::safest_route, capped at safe_clearance_m), by moving the
/// marker to a point ahead on it and holding it there; then it follows the plan to the goal.
/// It knows the world as a person in the room does; the team knows only its map.
class PlanFollowingOperator final : public MarkerOperator {
 public:
  enum class Phase { kWaiting, kFollowing, kSuggesting, kHolding, kFollowingToGoal };

  /// The safer route is searched from `start` to `goal` [m] over the rectangle
  /// [area_min, area_max] [m] at the start's height.
  PlanFollowingOperator(PlanFollowingOperatorConfig config, const World& world, const Eigen::Vector3d& start,
                        const Eigen::Vector3d& goal, const Eigen::Vector2d& area_min, const Eigen::Vector2d& area_max);

  const Eigen::Vector3d& update(double dt_s, const Eigen::Vector3d& p_bar,
                                const std::optional<Eigen::Vector3d>& plan_point) override;
  double current_lead_m() const override { return config_.lead_m; }
  const Eigen::Vector3d& velocity() const override { return v_; }

  Phase phase() const { return phase_; }
  /// The safer route (none when start or goal lie outside the area or inside an obstacle).
  const std::optional<ClearanceRoute>& safer_route() const { return route_; }
  /// Where the marker was sent to suggest the safer route, once it has been [m].
  const std::optional<Eigen::Vector3d>& suggestion() const { return suggestion_; }
  /// When the suggestion began [s since the first update], or a negative value before.
  double suggested_at_s() const { return suggested_at_s_; }

 private:
  void move_toward(const Eigen::Vector3d& target, double speed, double dt, const Eigen::Vector3d& p_bar);
  Eigen::Vector3d point_ahead_on_route(const Eigen::Vector3d& p_bar, double ahead_m) const;

  PlanFollowingOperatorConfig config_;
  World world_;
  std::optional<ClearanceRoute> route_;
  Phase phase_ = Phase::kWaiting;
  Eigen::Vector3d p_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_ = Eigen::Vector3d::Zero();
  std::optional<Eigen::Vector3d> suggestion_;
  bool started_ = false;
  double clock_s_ = 0.0, phase_clock_s_ = 0.0, suggested_at_s_ = -1.0;
};

}  // namespace flockxr::sim
