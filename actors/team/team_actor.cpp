#include "team/team_actor.hpp"

#include "admittance/core/admittance_controller.hpp"
#include "protocol/codec.hpp"
#include "team/core/replanning.hpp"

#include <algorithm>
#include <chrono>
#include <memory>

namespace flockxr::actors {
namespace {

struct DroneSlot {
  std::optional<sim::DroneState> state;
  caf::actor handle;
  double last_seen_s = -1e9;
  double stamp_s = 0.0;
  bool fresh = false;  ///< odometry arrived since the last control step
};

struct TeamState {
  explicit TeamState(TeamActorConfig c) : config(std::move(c)), loop(config.control), slots(config.drones) {}
  TeamActorConfig config;
  team::ControlLoop loop;
  std::vector<DroneSlot> slots;
  std::optional<team::Marker> marker;
  Eigen::Vector3d goal;
  team::VoxelList voxels;
  double clock_s = 0.0;
  double next_plan_s = 0.0;
  double next_voxels_s = 0.0;
  double next_publish_s = 0.0;
  bool plan_in_flight = false;
  bool replan_now = false;
  std::uint64_t plan_version = 0;
  caf::actor session;
  Eigen::Vector3d planned_force = Eigen::Vector3d::Zero();
  caf::actor_clock::time_point last_step{};
  bool stepped = false;
  std::uint64_t steps = 0;
};

/// True when every drone still in the team has sent odometry since the last step. A drone not
/// heard of yet counts as pending for the first drone_timeout_s, then as lost.
bool round_complete(const TeamState& s) {
  bool any = false;
  for (const auto& slot : s.slots) {
    if (!slot.state && s.clock_s <= s.config.drone_timeout_s) return false;
    if (!slot.state || s.clock_s - slot.last_seen_s > s.config.drone_timeout_s) continue;
    if (!slot.fresh) return false;
    any = true;
  }
  return any;
}

protocol::Frame encode_plan(const planner::PlanResult& plan, std::uint64_t version, double time_s) {
  protocol::PlanPath path;
  path.version = version;
  path.time_s = time_s;
  path.status = planner::to_string(plan.status);
  for (const auto& s : plan.trajectory.sample(0.1)) path.points.push_back(s.p);
  return protocol::encode_plan(path);
}

}  // namespace

caf::behavior team_actor(caf::event_based_actor* self, TeamActorConfig config, caf::actor planner, caf::actor map) {
  auto state = std::make_shared<TeamState>(std::move(config));
  state->goal = state->config.goal;
  const double dt = 1.0 / state->config.loop.control_rate_hz;
  const auto period = std::chrono::microseconds(static_cast<long>(1e6 * dt));
  // The fallback when odometry is late or drones fell silent: a step 1.5 periods after the
  // last one (a timer on its own period would beat the odometry and age every state by up to
  // a period).
  const auto fallback = period * 3 / 2;
  self->delayed_send(self, fallback, tick_atom::value, std::uint64_t{0});

  // One control step: the ControlLoop core on the latest odometry, commands to the drones, the
  // plan request when due, TeamState to the session. Runs as soon as every live drone has
  // reported since the last step (so fresh odometry never waits for a timer), at most every
  // half period, and by the fallback timer when odometry is late.
  auto control_step = [=]() {
    auto& s = *state;
    // The time since the last step [s], within [dt/2, 2 dt]: odometry paces the steps.
    const auto now = self->clock().now();
    const double step_dt =
        s.stepped ? std::clamp(std::chrono::duration<double>(now - s.last_step).count(), dt / 2, 2 * dt) : dt;
    s.clock_s += step_dt;
    s.last_step = now;
    s.stepped = true;
    ++s.steps;
    self->delayed_send(self, fallback, tick_atom::value, s.steps);
    for (auto& slot : s.slots) slot.fresh = false;

    std::vector<team::AgentState> agents;
    std::vector<std::size_t> live;
    for (std::size_t i = 0; i < s.slots.size(); ++i) {
      const auto& slot = s.slots[i];
      if (!slot.state || s.clock_s - slot.last_seen_s > s.config.drone_timeout_s) continue;
      agents.push_back({slot.state->p, slot.state->v});
      live.push_back(i);
    }
    if (agents.empty()) return;
    Eigen::Vector3d p_bar = Eigen::Vector3d::Zero(), v_bar = Eigen::Vector3d::Zero();
    for (const auto& a : agents) {
      p_bar += a.p / static_cast<double>(agents.size());
      v_bar += a.v / static_cast<double>(agents.size());
    }

    // The local copy of the map near the team, for F_rep.
    if (s.clock_s >= s.next_voxels_s) {
      s.next_voxels_s = s.clock_s + s.config.voxel_refresh_s;
      self->request(map, caf::infinite, voxels_atom::value, p_bar, s.config.voxel_radius_m)
          .then([=](const Voxels& v) { state->voxels = team::VoxelList(v ? *v : std::vector<Eigen::Vector3d>{}); });
    }

    const Eigen::Vector3d pull =
        s.marker ? admittance::user_force(s.marker->p, s.marker->v, p_bar, v_bar, s.config.control.user)
                 : Eigen::Vector3d::Zero();
    const bool due = s.clock_s >= s.next_plan_s || s.replan_now ||
                     team::pull_changed(pull, s.planned_force, s.config.loop.replan_force_angle_deg,
                                        s.config.loop.replan_force_change_n);
    if (due && !s.plan_in_flight) {
      planner::PlanRequest request;
      request.start = team::replan_start(s.loop.reference(), p_bar, v_bar, s.config.loop.replan_from_team_m);
      request.start.p.z() = std::clamp(request.start.p.z(), s.config.z_min_m, s.config.z_max_m);
      request.final_goal = s.goal;
      request.user_force_n = pull;
      s.plan_in_flight = true;
      s.replan_now = false;
      s.planned_force = pull;
      s.next_plan_s = s.clock_s + s.config.loop.replan_period_s;
      self->request(planner, caf::infinite, plan_atom::value, request)
          .then(
              [=](const Plan& plan) {
                auto& st = *state;
                st.plan_in_flight = false;
                if (!plan) return;
                if (plan->has_trajectory()) {
                  Eigen::Vector3d bar = Eigen::Vector3d::Zero();
                  std::size_t n = 0;
                  for (const auto& slot : st.slots)
                    if (slot.state) bar += slot.state->p, ++n;
                  if (n > 0) st.loop.set_plan(plan->trajectory, bar / static_cast<double>(n));
                }
                if (st.session) self->send(st.session, frame_atom::value, encode_plan(*plan, ++st.plan_version, st.clock_s));
              },
              [=](caf::error&) { state->plan_in_flight = false; });
    }

    const auto step = s.loop.step(agents, s.marker, &s.voxels, step_dt);
    for (std::size_t k = 0; k < live.size(); ++k) {
      const auto& c = step.commands[k];
      self->send(s.slots[live[k]].handle, command_atom::value, sim::DroneCommand{c.p, c.v, c.a, std::nullopt});
    }

    // Half a step of slack: steps paced by odometry come a little early or late, and a state
    // a hair early must not be skipped (that halved the rate under jitter).
    if (s.session && s.clock_s + dt / 2 >= s.next_publish_s) {
      const double publish_period = 1.0 / s.config.publish_rate_hz;
      s.next_publish_s = std::max(s.next_publish_s + publish_period, s.clock_s + publish_period / 2);
      protocol::TeamState msg;
      msg.time_s = s.clock_s;
      for (const auto& slot : s.slots) msg.stamp_s = std::max(msg.stamp_s, slot.stamp_s);
      msg.barycenter = step.p_bar;
      msg.migration_point = step.p_c;
      msg.user_force_n = step.user_force_n;
      for (std::size_t i = 0; i < s.slots.size(); ++i) {
        const auto& slot = s.slots[i];
        protocol::DroneState d;
        d.id = i < s.config.drone_ids.size() ? s.config.drone_ids[i] : "drone" + std::to_string(i);
        if (slot.state) {
          d.position = slot.state->p;
          d.velocity = slot.state->v;
          d.yaw_rad = slot.state->yaw_rad;
        }
        d.lost = !slot.state || s.clock_s - slot.last_seen_s > s.config.drone_timeout_s;
        msg.drones.push_back(d);
      }
      for (const auto& c : step.commands) msg.commanded.push_back(c.p);
      self->send(s.session, frame_atom::value, protocol::encode_team_state(msg));
    }
  };

  return {
      [=](odom_atom, std::size_t index, const sim::DroneState& drone, double stamp_s) {
        if (index >= state->slots.size() || !drone.p.allFinite() || !drone.v.allFinite()) return;
        auto& slot = state->slots[index];
        slot.state = drone;
        slot.handle = caf::actor_cast<caf::actor>(self->current_sender());
        slot.last_seen_s = state->clock_s;
        slot.stamp_s = stamp_s;
        slot.fresh = true;
        if (round_complete(*state) && (!state->stepped || self->clock().now() - state->last_step >= period / 2)) control_step();
      },
      [=](lost_atom, std::size_t index) {
        // The link saw the drone fall silent: out of the team now, not after drone_timeout_s.
        if (index < state->slots.size()) state->slots[index].last_seen_s = -1e9;
      },
      [=](subscribe_atom, const caf::actor& session) { state->session = session; },
      [=](marker_atom, const std::optional<team::Marker>& marker) { state->marker = marker; },
      [=](final_atom, const Eigen::Vector3d& goal) {
        state->goal = goal;
        state->replan_now = true;
      },
      [=](tick_atom, std::uint64_t steps_then) {
        if (steps_then == state->steps) control_step();  // no step since that one: odometry is late
      },
  };
}

}  // namespace flockxr::actors
