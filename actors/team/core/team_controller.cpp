#include "team/core/team_controller.hpp"

#include "team/core/cohesion.hpp"
#include "team/core/separation.hpp"

#include <cmath>
#include <stdexcept>

namespace flockxr::team {

Result<void> validate(const TeamConfig& c) {
  auto positive = [](double x) { return std::isfinite(x) && x > 0.0; };
  auto non_negative = [](double x) { return std::isfinite(x) && x >= 0.0; };
  if (!positive(c.desired_distance_m) || !positive(c.interaction_radius_m)) return invalid_input("distances must be > 0");
  if (c.desired_distance_m >= c.interaction_radius_m) return invalid_input("desired_distance_m must be below interaction_radius_m");
  if (!non_negative(c.cohesion_gain) || !non_negative(c.consensus_gain) || !non_negative(c.tracking_kp) ||
      !non_negative(c.tracking_kv))
    return invalid_input("gains must be >= 0");
  if (!positive(c.sigma_epsilon)) return invalid_input("sigma_epsilon must be > 0");
  if (!(c.bump_h > 0.0 && c.bump_h < 1.0)) return invalid_input("bump_h must be in (0, 1)");
  if (!positive(c.max_accel_mps2) || !positive(c.max_speed_mps) || !positive(c.agent_mass_kg) ||
      !positive(c.max_command_drift_m))
    return invalid_input("limits and mass must be > 0");
  if (!std::isfinite(c.obstacle_standoff_m)) return invalid_input("obstacle_standoff_m must be finite");
  if (!positive(c.standoff_brake_mps2) || c.standoff_brake_mps2 > c.max_accel_mps2)
    return invalid_input("standoff_brake_mps2 must be > 0 and at most max_accel_mps2");
  if (!non_negative(c.drone_radius_m) || !non_negative(c.separation_margin_m) || !non_negative(c.separation_tracking_m))
    return invalid_input("drone_radius_m, separation_margin_m and separation_tracking_m must be >= 0");
  if (separation_floor_m(c) + c.separation_tracking_m >= c.desired_distance_m)
    return invalid_input("2 drone_radius_m + separation_margin_m + separation_tracking_m must be below desired_distance_m");
  return {};
}

namespace {
Eigen::Vector3d clamp_norm(const Eigen::Vector3d& x, double limit) {
  const double n = x.norm();
  return n > limit ? Eigen::Vector3d(x * (limit / n)) : x;
}
}  // namespace

TeamController::TeamController(const TeamConfig& config) : config_(valid_or_throw(config)) {}

void TeamController::hold_separation(std::size_t i, std::span<const AgentState> agents, double floor,
                                     const std::optional<NearestObstacle>& nearest, double dt) {
  const TeamConfig& c = config_;
  const AgentCommand& me = commands_[i];
  limits_.clear();
  bool binds = false;
  const Eigen::Vector3d after = me.v + accelerations_[i] * dt;
  // Beyond a stop from the fastest approach a command can make, a neighbour's limit cannot bind.
  const double fastest = c.max_speed_mps + c.max_accel_mps2 * dt;
  const double reach = floor + fastest * fastest / c.standoff_brake_mps2;
  grid_.for_each_neighbor(i, c.interaction_radius_m, [&](std::size_t j) {
    // The nearer of the two pairs, commands or drones: the floor holds for both.
    const Eigen::Vector3d between = commands_[j].p - me.p;
    const double distance = std::min(between.norm(), (agents[j].p - agents[i].p).norm());
    if (distance >= reach) return;
    Eigen::Vector3d toward = between.norm() > 1e-9 ? Eigen::Vector3d(between.normalized())
                                                   : Eigen::Vector3d((agents[j].p - agents[i].p).normalized());
    if (!toward.allFinite()) return;  // two drones at one point: no direction to keep apart along
    limits_.push_back(neighbour_limit(toward, distance, floor, c.standoff_brake_mps2));
    binds = binds || after.dot(toward) > limits_.back().allowed_mps;
  });
  if (!binds) return;
  // The obstacle standoff's limit too, so that keeping the floor never drives a drone into a wall.
  if (nearest && c.obstacle_standoff_m > 0.0)
    limits_.push_back(obstacle_limit(*nearest, c.obstacle_standoff_m, c.standoff_brake_mps2));
  accelerations_[i] = hold_limits(accelerations_[i], me.v, limits_, c.max_accel_mps2, dt);
}

AgentCommand TeamController::restart_from(const AgentState& drone) const {
  // A drone can fly faster than the team's cap (its own controller overshoots): the command
  // restarts at its position but never above the cap.
  return {drone.p, clamp_norm(drone.v, config_.max_speed_mps), Eigen::Vector3d::Zero()};
}

void TeamController::reset(std::span<const AgentState> agents) {
  commands_.resize(agents.size());
  for (std::size_t i = 0; i < agents.size(); ++i) commands_[i] = restart_from(agents[i]);
}

std::span<const AgentCommand> TeamController::step(std::span<const AgentState> agents, const Eigen::Vector3d& p_c,
                                                   const Eigen::Vector3d& v_c,
                                                   std::span<const Eigen::Vector3d> repulsion_n, double dt,
                                                   std::span<const std::optional<NearestObstacle>> nearest) {
  if (agents.size() != commands_.size()) reset(agents);
  if (!(dt > 0.0) || !std::isfinite(dt) || !p_c.allFinite() || !v_c.allFinite()) return commands_;
  const std::size_t n = agents.size();
  positions_.resize(n);

  const TeamConfig& c = config_;
  // The law runs on the commanded references (a virtual team that integrates its own
  // accelerations exactly); a reference that drifted from its drone restarts from it.
  for (std::size_t i = 0; i < n; ++i) {
    AgentCommand& cmd = commands_[i];
    if ((cmd.p - agents[i].p).norm() > c.max_command_drift_m) cmd = restart_from(agents[i]);
    positions_[i] = cmd.p;
  }
  grid_.build(positions_, c.interaction_radius_m);
  accelerations_.resize(n);
  const CohesionLaw cohesion_law(c);
  for (std::size_t i = 0; i < n; ++i) {
    const AgentCommand& me = commands_[i];
    Eigen::Vector3d a = c.tracking_kp * (p_c - me.p) + c.tracking_kv * (v_c - me.v);
    Eigen::Vector3d velocity_sum = Eigen::Vector3d::Zero();
    grid_.for_each_neighbor(i, c.interaction_radius_m, [&](std::size_t j) {
      a += cohesion_law(commands_[j].p - me.p);
      velocity_sum += commands_[j].v - me.v;
    });
    a += c.consensus_gain * velocity_sum;
    if (i < repulsion_n.size() && repulsion_n[i].allFinite()) a += repulsion_n[i] / c.agent_mass_kg;
    accelerations_[i] = clamp_norm(a, c.max_accel_mps2);
    if (i < nearest.size() && c.obstacle_standoff_m > 0.0)
      accelerations_[i] = hold_standoff(accelerations_[i], me.v, nearest[i], c.obstacle_standoff_m, c.standoff_brake_mps2,
                                        c.max_accel_mps2, dt);
  }
  // A floor of 0 switches the layer off; otherwise the commands keep the tracking room more.
  const double floor = separation_floor_m(c) > 0.0 ? separation_floor_m(c) + c.separation_tracking_m : 0.0;
  if (floor > 0.0)
    for (std::size_t i = 0; i < n; ++i) hold_separation(i, agents, floor, i < nearest.size() ? nearest[i] : std::nullopt, dt);
  for (std::size_t i = 0; i < n; ++i) {
    AgentCommand& cmd = commands_[i];
    cmd.a = accelerations_[i];
    cmd.v = clamp_norm(cmd.v + cmd.a * dt, c.max_speed_mps);
    cmd.p += cmd.v * dt;
  }
  return commands_;
}

}  // namespace flockxr::team
