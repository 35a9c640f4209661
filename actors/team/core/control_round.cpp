#include "team/core/control_round.hpp"

#include "admittance/core/admittance_controller.hpp"
#include "team/core/replanning.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace flockxr::team {

ControlRound::ControlRound(RoundConfig config)
    : config_(std::move(config)),
      loop_(config_.control),
      dt_(1.0 / config_.loop.control_rate_hz),
      slots_(config_.drones),
      goal_(config_.goal) {
  if (!(config_.loop.control_rate_hz > 0.0)) throw std::invalid_argument("control_rate_hz must be > 0");
}

bool ControlRound::report(std::size_t slot, const DroneOdometry& odometry, double stamp_s) {
  if (slot >= slots_.size() || !odometry.p.allFinite() || !odometry.v.allFinite() || !std::isfinite(odometry.yaw_rad))
    return false;
  auto& s = slots_[slot];
  s.odometry = odometry;
  s.last_seen_s = clock_s_;
  s.stamp_s = stamp_s;
  s.fresh = true;
  return true;
}

void ControlRound::lose(std::size_t slot) {
  if (slot < slots_.size()) slots_[slot].last_seen_s = -1e9;
}

void ControlRound::set_goal(const Eigen::Vector3d& goal) {
  goal_ = goal;
  replan_now_ = true;
}

bool ControlRound::live(std::size_t slot) const {
  if (slot >= slots_.size()) return false;
  const auto& s = slots_[slot];
  return s.odometry && clock_s_ - s.last_seen_s <= config_.drone_timeout_s;
}

bool ControlRound::ready(double since_last_s) const {
  if (started_ && since_last_s < dt_ / 2) return false;
  bool any = false;
  for (std::size_t i = 0; i < slots_.size(); ++i) {
    const auto& s = slots_[i];
    if (!s.odometry && clock_s_ <= config_.drone_timeout_s) return false;
    if (!live(i)) continue;
    if (!s.fresh) return false;
    any = true;
  }
  return any;
}

Eigen::Vector3d ControlRound::barycentre() const {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  std::size_t n = 0;
  for (std::size_t i = 0; i < slots_.size(); ++i)
    if (live(i)) sum += slots_[i].odometry->p, ++n;
  return n > 0 ? Eigen::Vector3d(sum / static_cast<double>(n)) : sum;
}

Eigen::Vector3d ControlRound::mean_velocity() const {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  std::size_t n = 0;
  for (std::size_t i = 0; i < slots_.size(); ++i)
    if (live(i)) sum += slots_[i].odometry->v, ++n;
  return n > 0 ? Eigen::Vector3d(sum / static_cast<double>(n)) : sum;
}

RoundNeeds ControlRound::begin(double elapsed_s) {
  round_dt_ = started_ ? std::clamp(elapsed_s, dt_ / 2, 2 * dt_) : dt_;
  if (started_) clock_s_ += round_dt_;
  started_ = true;
  for (auto& s : slots_) s.fresh = false;

  agents_.clear();
  live_.clear();
  for (std::size_t i = 0; i < slots_.size(); ++i) {
    if (!live(i)) continue;
    agents_.push_back({slots_[i].odometry->p, slots_[i].odometry->v});
    live_.push_back(i);
  }
  RoundNeeds needs;
  if (agents_.empty()) return needs;
  needs.live = true;
  const Eigen::Vector3d p_bar = barycentre(), v_bar = mean_velocity();

  // The clock is a sum of steps: a schedule met up to rounding is met.
  constexpr double kSlack = 1e-9;
  if (clock_s_ + kSlack >= next_voxels_s_) {
    next_voxels_s_ = clock_s_ + config_.voxel_refresh_s;
    needs.voxels = VoxelQuery{p_bar, config_.voxel_radius_m};
  }

  const Eigen::Vector3d pull = marker_ ? admittance::user_force(marker_->p, marker_->v, p_bar, v_bar, config_.control.user)
                                       : Eigen::Vector3d::Zero();
  const bool due = clock_s_ + kSlack >= next_plan_s_ || replan_now_ ||
                   pull_changed(pull, planned_force_, config_.loop.replan_force_angle_deg,
                                config_.loop.replan_force_change_n);
  if (due && !plan_in_flight_) {
    planner::PlanRequest request;
    request.start = replan_start(loop_.reference(), p_bar, v_bar, config_.loop.replan_from_team_m);
    request.start.p.z() = std::clamp(request.start.p.z(), config_.z_min_m, config_.z_max_m);
    request.final_goal = goal_;
    request.user_force_n = pull;
    plan_in_flight_ = true;
    replan_now_ = false;
    planned_force_ = pull;
    next_plan_s_ = clock_s_ + config_.loop.replan_period_s;
    needs.plan = request;
  }
  return needs;
}

void ControlRound::accept_plan(const planner::PlanResult& plan) {
  plan_in_flight_ = false;
  if (!plan.has_trajectory()) return;
  // Joined at the barycentre of the drones in the team now: a lost drone's last position
  // must not move where the new plan starts.
  bool any_live = false;
  for (std::size_t i = 0; i < slots_.size(); ++i) any_live = any_live || live(i);
  if (any_live) loop_.set_plan(plan.trajectory, barycentre());
}

const RoundResult& ControlRound::control() {
  result_.commands.clear();
  result_.publish = false;
  if (agents_.empty()) {
    result_.step = ControlStep{};
    return result_;
  }
  result_.step = loop_.step(agents_, marker_, &voxels_, round_dt_);
  for (std::size_t k = 0; k < live_.size(); ++k) result_.commands.push_back({live_[k], result_.step.commands[k]});
  // Half a step of slack: rounds paced by odometry come a little early or late, and a state
  // a hair early must not be skipped (that halved the rate under jitter).
  if (clock_s_ + dt_ / 2 >= next_publish_s_) {
    const double period = 1.0 / config_.publish_rate_hz;
    next_publish_s_ = std::max(next_publish_s_ + period, clock_s_ + period / 2);
    result_.publish = true;
  }
  return result_;
}

TeamReport ControlRound::report() const {
  TeamReport r;
  r.time_s = clock_s_;
  r.p_bar = result_.step.p_bar;
  r.p_r = result_.step.p_r;
  r.p_c = result_.step.p_c;
  r.user_force_n = result_.step.user_force_n;
  for (std::size_t i = 0; i < slots_.size(); ++i) {
    const auto& s = slots_[i];
    r.stamp_s = std::max(r.stamp_s, s.stamp_s);
    DroneReport d;
    d.id = i < config_.drone_ids.size() ? config_.drone_ids[i] : "drone" + std::to_string(i);
    if (s.odometry) d.odometry = *s.odometry;
    d.lost = !live(i);
    r.drones.push_back(std::move(d));
  }
  for (const auto& c : result_.commands) r.commanded.push_back(c.command.p);
  return r;
}

}  // namespace flockxr::team
