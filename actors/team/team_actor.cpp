#include "team/team_actor.hpp"

#include "protocol/codec.hpp"
#include "team/core/control_round.hpp"

#include <caf/actor_cast.hpp>
#include <caf/actor_system.hpp>
#include <caf/stateful_actor.hpp>
#include <caf/typed_event_based_actor.hpp>

#include <chrono>
#include <memory>
#include <optional>

namespace flockxr::actors {
namespace {

/// (round_due, rounds then): the fallback round is due unless a round ran since the timer was
/// armed (the actor's own timer).
using round_due_atom = caf::atom_constant<caf::atom("rounddue")>;

/// The team actor as it is spawned: its interface and its own timer.
using team_impl = team_actor::extend<caf::reacts_to<round_due_atom, std::uint64_t>>;

struct TeamActorState {
  std::optional<team::ControlRound> round;
  planner_actor planner;
  map_actor map;
  std::vector<drone_actor> drones;  ///< where each slot's commands go: the sender of its odometry
  frame_sink_actor session;
  std::uint64_t plan_version = 0;
  caf::actor_clock::time_point last_round{};
  std::uint64_t rounds = 0;
  caf::actor_clock::duration_type fallback{};  ///< the fallback round's delay after the last round
};

using team_pointer = team_impl::stateful_pointer<TeamActorState>;

protocol::Frame encode_plan(const planner::PlanResult& plan, std::uint64_t version, double time_s) {
  protocol::PlanPath path;
  path.version = version;
  path.time_s = time_s;
  path.status = planner::to_string(plan.status);
  for (const auto& s : plan.trajectory.sample(0.1)) path.points.push_back(s.p);
  return protocol::encode_plan(path);
}

protocol::Frame encode_report(const team::TeamReport& r) {
  protocol::TeamState msg;
  msg.time_s = r.time_s;
  msg.stamp_s = r.stamp_s;
  msg.barycenter = r.p_bar;
  msg.migration_point = r.p_c;
  msg.user_force_n = r.user_force_n;
  for (const auto& d : r.drones) {
    protocol::DroneState drone;
    drone.id = d.id;
    drone.position = d.odometry.p;
    drone.velocity = d.odometry.v;
    drone.yaw_rad = d.odometry.yaw_rad;
    drone.lost = d.lost;
    msg.drones.push_back(std::move(drone));
  }
  msg.commanded = r.commanded;
  return protocol::encode_team_state(msg);
}

double since_last_round(team_pointer self) {
  return std::chrono::duration<double>(self->clock().now() - self->state.last_round).count();
}

void run_round(team_pointer self) {
  auto& s = self->state;
  const double elapsed = since_last_round(self);
  s.last_round = self->clock().now();
  ++s.rounds;
  self->delayed_send(self, s.fallback, round_due_atom::value, s.rounds);

  const auto needs = s.round->begin(elapsed);
  if (!needs.live) return;
  if (needs.voxels) {
    self->request(s.map, caf::infinite, voxels_atom::value, needs.voxels->center, needs.voxels->radius_m)
        .then([self](const Voxels& v) { self->state.round->accept_voxels(v ? *v : std::vector<Eigen::Vector3d>{}); });
  }
  if (needs.plan) {
    self->request(s.planner, caf::infinite, plan_atom::value, *needs.plan)
        .then(
            [self](const Plan& plan) {
              auto& st = self->state;
              if (!plan) {
                st.round->plan_failed();
                return;
              }
              st.round->accept_plan(*plan);
              if (st.session)
                self->send(st.session, broadcast_atom::value,
                           WireFrame{encode_plan(*plan, ++st.plan_version, st.round->clock_s())});
            },
            [self](caf::error&) { self->state.round->plan_failed(); });
  }
  const auto& result = s.round->control();
  for (const auto& c : result.commands)
    if (s.drones[c.slot])
      self->send(s.drones[c.slot], command_atom::value, sim::DroneCommand{c.command.p, c.command.v, c.command.a, std::nullopt});
  if (s.session && result.publish) self->send(s.session, broadcast_atom::value, WireFrame{encode_report(s.round->report())});
}

team_impl::behavior_type team_fn(team_pointer self, TeamActorConfig config, planner_actor planner, map_actor map) {
  auto& s = self->state;
  s.round.emplace(std::move(config));
  s.drones.resize(s.round->config().drones);
  s.planner = std::move(planner);
  s.map = std::move(map);
  const auto period = std::chrono::microseconds(static_cast<long>(1e6 * s.round->period_s()));
  // The fallback when odometry is late or drones fell silent: a round 1.5 periods after the
  // last one (a timer on its own period would beat the odometry and age every state by up to
  // a period).
  s.fallback = period * 3 / 2;
  self->delayed_send(self, s.fallback, round_due_atom::value, std::uint64_t{0});
  return {
      [self](odom_atom, std::size_t index, const sim::DroneState& drone, double stamp_s) {
        auto& s = self->state;
        if (!s.round->report(index, team::DroneOdometry{drone.p, drone.v, drone.yaw_rad}, stamp_s)) return;
        s.drones[index] = caf::actor_cast<drone_actor>(self->current_sender());
        if (s.round->ready(since_last_round(self))) run_round(self);
      },
      [self](lost_atom, std::size_t index) { self->state.round->lose(index); },
      [self](subscribe_atom, const frame_sink_actor& session) { self->state.session = session; },
      [self](marker_atom, const team::Marker& marker) { self->state.round->set_marker(marker); },
      [self](hold_atom) { self->state.round->set_marker(std::nullopt); },
      [self](goal_atom, const Eigen::Vector3d& goal) { self->state.round->set_goal(goal); },
      [self](round_due_atom, std::uint64_t rounds_then) {
        if (rounds_then == self->state.rounds) run_round(self);  // no round since that one: odometry is late
      },
  };
}

}  // namespace

team_actor spawn_team(caf::actor_system& system, TeamActorConfig config, planner_actor planner, map_actor map) {
  return system.spawn(team_fn, std::move(config), std::move(planner), std::move(map));
}

}  // namespace flockxr::actors
