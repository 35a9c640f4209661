#include "sim/core/plan_following_operator.hpp"

#include "sim/core/leashed_hand.hpp"

#include <algorithm>
#include <limits>

namespace flockxr::sim {

PlanFollowingOperatorConfig operator_config_from_script(const OperatorScript& script,
                                                        const PlanFollowingOperatorConfig& defaults) {
  PlanFollowingOperatorConfig c = defaults;
  c.start_delay_s = script.start_delay_s;
  c.leash_m = script.leash_m;
  c.suggest_within_m = script.suggestion.within_m;
  c.suggest_ahead_m = script.suggestion.ahead_m;
  c.safe_clearance_m = script.suggestion.clearance_m;
  const auto first = [&](OperatorStep::Kind kind) -> const OperatorStep* {
    for (const auto& step : script.steps)
      if (step.kind == kind) return &step;
    return nullptr;
  };
  if (const auto* follow = first(OperatorStep::Kind::kFollowPlan)) {
    c.lead_m = follow->lead_m;
    c.follow_speed_mps = follow->speed_mps;
  }
  if (const auto* waypoint = first(OperatorStep::Kind::kWaypoint)) {
    c.suggest_speed_mps = waypoint->speed_mps;
    c.suggest_timeout_s = std::min(waypoint->duration_s, 60.0);
    c.hold_s = waypoint->hold_s;
  }
  c.lead = script.lead;
  return c;
}

PlanFollowingOperator::PlanFollowingOperator(PlanFollowingOperatorConfig config, const World& world,
                                             const Eigen::Vector3d& start, const Eigen::Vector3d& goal,
                                             const Eigen::Vector2d& area_min, const Eigen::Vector2d& area_max)
    : config_(config), world_(world) {
  grid_ = std::make_unique<ClearanceGrid>(world, area_min, area_max, config.route_cell_m, start.z());
  route_ = grid_->safest_route(start.head<2>(), goal.head<2>(), config_.safe_clearance_m);
  // Fields to the goal, roomiest first: the safer route's cap, halfway down, the planner's clearance.
  const double floor = config_.route_clearance_m, cap = std::max(floor, config_.safe_clearance_m);
  for (const double c : {cap, 0.5 * (cap + floor), floor})
    if (fields_.empty() || c < fields_.back()->min_clearance_m() - 1e-9)
      fields_.push_back(std::make_unique<RouteField>(*grid_, goal.head<2>(), c));
}

std::optional<double> PlanFollowingOperator::route_to_goal_m(const Eigen::Vector3d& p) const {
  return fields_.back()->distance_from(p.head<2>());
}

bool PlanFollowingOperator::heads_away(const Eigen::Vector3d& p_bar, const std::optional<Eigen::Vector3d>& plan_point) const {
  if (!plan_point) return false;
  const auto from_team = route_to_goal_m(p_bar), from_plan = route_to_goal_m(*plan_point);
  return from_team && from_plan && *from_plan >= *from_team;
}

Eigen::Vector3d PlanFollowingOperator::lead_target(const Eigen::Vector3d& p_bar) const {
  const Eigen::Vector2d team = p_bar.head<2>();
  const RouteField* field = fields_.back().get();
  for (const auto& f : fields_)
    if (f->reaches(team)) {
      field = f.get();
      break;
    }
  const auto route = field->route_from(team, config_.lead.ahead_m);
  // The farthest point the team sees in a straight line keeping the planner's clearance (or
  // the clearance it has, when less): a sight line held to the roomy route's clearance stops at
  // its first bend, a marker too close to pull a team off its plan.
  const double clear = std::min(config_.route_clearance_m, grid_->clearance_at(team)) - 1e-9;
  for (std::size_t i = route.size(); i-- > 1;)
    if (grid_->segment_clear(team, route[i], clear)) return Eigen::Vector3d(route[i].x(), route[i].y(), p_bar.z());
  const Eigen::Vector2d q = route.size() > 1 ? route[1] : route.front();
  return Eigen::Vector3d(q.x(), q.y(), p_bar.z());
}

void PlanFollowingOperator::start_following(Phase phase) {
  phase_ = phase;
  phase_clock_s_ = 0.0;
  progress_.clear();
  away_for_s_ = 0.0;
}

bool PlanFollowingOperator::should_lead(double dt, const Eigen::Vector3d& p_bar,
                                        const std::optional<Eigen::Vector3d>& plan_point) {
  away_for_s_ = heads_away(p_bar, plan_point) ? away_for_s_ + dt : 0.0;
  if (away_for_s_ >= config_.lead.away_s) return true;
  const auto left = route_to_goal_m(p_bar);
  if (!left) return false;
  // Progress over the last stall_s of following, sampled every 0.25 s.
  if (progress_.empty() || clock_s_ >= progress_.back().first + 0.25) progress_.emplace_back(clock_s_, *left);
  while (progress_.size() > 1 && progress_[1].first <= clock_s_ - config_.lead.stall_s) progress_.pop_front();
  return progress_.front().first <= clock_s_ - config_.lead.stall_s && *left > progress_.front().second - config_.lead.stall_m;
}

void PlanFollowingOperator::move_toward(const Eigen::Vector3d& target, double speed, double dt,
                                        const Eigen::Vector3d& p_bar) {
  p_ = leashed_hand_step(p_, target, speed, dt, p_bar, config_.leash_m);
}

Eigen::Vector3d PlanFollowingOperator::point_ahead_on_route(const Eigen::Vector3d& p_bar, double ahead_m) const {
  const auto& pts = route_->points;
  if (pts.size() < 2) return Eigen::Vector3d(pts.front().x(), pts.front().y(), p_bar.z());
  // The barycentre's projection on the route, as an arc length.
  double best = std::numeric_limits<double>::infinity(), s_at = 0.0, s = 0.0;
  for (std::size_t i = 1; i < pts.size(); ++i) {
    const Eigen::Vector2d seg = pts[i] - pts[i - 1];
    const double length = seg.norm();
    const double u = length > 1e-12 ? std::clamp((p_bar.head<2>() - pts[i - 1]).dot(seg) / (length * length), 0.0, 1.0) : 0.0;
    const double d = (pts[i - 1] + u * seg - p_bar.head<2>()).norm();
    if (d < best) {
      best = d;
      s_at = s + u * length;
    }
    s += length;
  }
  // Walk ahead from there, stopping at the route's end.
  double left = s_at + ahead_m;
  for (std::size_t i = 1; i < pts.size(); ++i) {
    const double length = (pts[i] - pts[i - 1]).norm();
    if (left <= length) {
      const Eigen::Vector2d q = pts[i - 1] + (pts[i] - pts[i - 1]) * (length > 1e-12 ? left / length : 0.0);
      return Eigen::Vector3d(q.x(), q.y(), p_bar.z());
    }
    left -= length;
  }
  return Eigen::Vector3d(pts.back().x(), pts.back().y(), p_bar.z());
}

const Eigen::Vector3d& PlanFollowingOperator::update(double dt, const Eigen::Vector3d& p_bar,
                                                     const std::optional<Eigen::Vector3d>& plan_point) {
  if (!started_) {
    p_ = p_bar;
    started_ = true;
  }
  const Eigen::Vector3d before = p_;
  clock_s_ += dt;
  phase_clock_s_ += dt;
  auto enter = [&](Phase next) {
    phase_ = next;
    phase_clock_s_ = 0.0;
  };
  // A following phase hands over to the lead when the team stalls or the plan heads away.
  auto lead_if_needed = [&] {
    if (!should_lead(dt, p_bar, plan_point)) return false;
    resume_ = phase_;
    enter(Phase::kLeading);
    ++leads_;
    if (first_led_at_s_ < 0.0) first_led_at_s_ = clock_s_;
    lead_from_m_ = route_to_goal_m(p_bar).value_or(0.0);
    toward_for_s_ = 0.0;
    return true;
  };
  switch (phase_) {
    case Phase::kWaiting:
      if (clock_s_ >= config_.start_delay_s) start_following(Phase::kFollowing);
      break;
    case Phase::kFollowing:
      if (plan_point) move_toward(*plan_point, config_.follow_speed_mps, dt, p_bar);
      if (route_ && world_.distance_to_obstacles(p_bar) < config_.suggest_within_m) {
        suggestion_ = point_ahead_on_route(p_bar, config_.suggest_ahead_m);
        suggested_at_s_ = clock_s_;
        enter(Phase::kSuggesting);
        break;
      }
      lead_if_needed();
      break;
    case Phase::kSuggesting:
      move_toward(*suggestion_, config_.suggest_speed_mps, dt, p_bar);
      // Reached, or given up on (a hand on a leash that cannot get there): hold.
      if ((*suggestion_ - p_).norm() < 1e-6 || phase_clock_s_ >= config_.suggest_timeout_s) enter(Phase::kHolding);
      break;
    case Phase::kHolding:
      if (phase_clock_s_ >= config_.hold_s) start_following(Phase::kFollowingToGoal);
      break;
    case Phase::kFollowingToGoal:
      if (plan_point) move_toward(*plan_point, config_.follow_speed_mps, dt, p_bar);
      lead_if_needed();
      break;
    case Phase::kLeading: {
      led_s_ += dt;
      move_toward(lead_target(p_bar), config_.suggest_speed_mps, dt, p_bar);
      // Lets go once the team has made progress and the plan heads toward the goal again.
      toward_for_s_ = plan_point && !heads_away(p_bar, plan_point) ? toward_for_s_ + dt : 0.0;
      const auto left = route_to_goal_m(p_bar);
      if (left && *left <= lead_from_m_ - config_.lead.release_m && toward_for_s_ >= config_.lead.away_s)
        start_following(resume_);
      break;
    }
  }
  v_ = dt > 0.0 ? Eigen::Vector3d((p_ - before) / dt) : Eigen::Vector3d::Zero();
  return p_;
}

}  // namespace flockxr::sim
