#pragma once

#include "sim/core/clearance_grid.hpp"
#include "sim/core/marker_operator.hpp"
#include "sim/core/route_field.hpp"
#include "sim/core/scripted_operator.hpp"
#include "sim/core/world.hpp"

#include <Eigen/Core>

#include <deque>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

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
  /// The clearance every true route of the operator keeps [m]: the planner's robot radius
  /// (the scenario's planner.robot_radius_m); the lead's route keeps up to safe_clearance_m
  /// where the scene has the room.
  double route_clearance_m = 0.5;
  /// When it leads and lets go (OperatorScript::Lead documents them).
  OperatorScript::Lead lead;
};

/// The operator parameters a scenario's script gives: start delay and leash, the suggestion's
/// moment, look-ahead and clearance, lead and speed of its first plan-following step, speed,
/// time-out and hold of its first waypoint, when it leads; the rest keep `defaults`.
PlanFollowingOperatorConfig operator_config_from_script(const OperatorScript& script,
                                                        const PlanFollowingOperatorConfig& defaults = {});

/// The operator of the paper on any scene: it drags the marker along the offered plan (lead,
/// leash), and at its moment suggests the safer route, the route of largest clearance on the
/// true geometry (ClearanceGrid::safest_route, capped at safe_clearance_m), by moving the
/// marker to a point ahead on it and holding it there; then it follows the plan to the goal.
/// While it follows, it leads instead when the team stops making progress toward the goal or
/// the offered plan heads away from it (OperatorScript::Lead): it moves the marker along the
/// true route from the team to the goal (RouteField: the shortest route keeping the largest of
/// safe_clearance_m, its midpoint with route_clearance_m, or route_clearance_m that joins the
/// team to the goal) until the team has made progress and the plan heads toward the goal again.
/// Progress is measured on the true route that keeps route_clearance_m. No case per kind of
/// scene: a pocket, a wall or a dead end all show as a plan that heads away or a team that
/// stalls. It knows the world as a person in the room does; the team knows only its map.
class PlanFollowingOperator final : public MarkerOperator {
 public:
  enum class Phase { kWaiting, kFollowing, kSuggesting, kHolding, kFollowingToGoal, kLeading };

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
  /// How often it began to lead, when first [s since the first update; < 0: never], and for
  /// how long in all [s].
  int leads() const { return leads_; }
  double first_led_at_s() const { return first_led_at_s_; }
  double led_s() const { return led_s_; }
  /// The length of the true route from `p` to the goal keeping route_clearance_m [m]: what
  /// the operator counts as progress; none when no such route reaches near `p`.
  std::optional<double> route_to_goal_m(const Eigen::Vector3d& p) const;

 private:
  void move_toward(const Eigen::Vector3d& target, double speed, double dt, const Eigen::Vector3d& p_bar);
  Eigen::Vector3d point_ahead_on_route(const Eigen::Vector3d& p_bar, double ahead_m) const;
  /// The marker's target while leading: the farthest point of the roomiest field's route from
  /// the team, up to lead.ahead_m along it, that the team sees in a straight line keeping
  /// route_clearance_m [m].
  Eigen::Vector3d lead_target(const Eigen::Vector3d& p_bar) const;
  /// Whether the plan's point ahead is no nearer the goal by the route than the team.
  bool heads_away(const Eigen::Vector3d& p_bar, const std::optional<Eigen::Vector3d>& plan_point) const;
  /// Tracks progress while following; true when the team should be led.
  bool should_lead(double dt, const Eigen::Vector3d& p_bar, const std::optional<Eigen::Vector3d>& plan_point);
  void start_following(Phase phase);

  PlanFollowingOperatorConfig config_;
  World world_;
  std::optional<ClearanceRoute> route_;
  /// The grid of the true world and the fields to the goal, roomiest first; the last keeps
  /// route_clearance_m and measures progress.
  std::unique_ptr<ClearanceGrid> grid_;
  std::vector<std::unique_ptr<RouteField>> fields_;
  Phase phase_ = Phase::kWaiting;
  Phase resume_ = Phase::kFollowing;  ///< the following phase a lead returns to
  std::deque<std::pair<double, double>> progress_;  ///< (clock, route to goal) while following [s, m]
  double away_for_s_ = 0.0, toward_for_s_ = 0.0, lead_from_m_ = 0.0;
  int leads_ = 0;
  double first_led_at_s_ = -1.0, led_s_ = 0.0;
  Eigen::Vector3d p_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_ = Eigen::Vector3d::Zero();
  std::optional<Eigen::Vector3d> suggestion_;
  bool started_ = false;
  double clock_s_ = 0.0, phase_clock_s_ = 0.0, suggested_at_s_ = -1.0;
};

}  // namespace flockxr::sim
