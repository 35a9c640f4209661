#include "team/team_actor.hpp"

#include "protocol/codec.hpp"
#include "team/core/control_round.hpp"

#include <chrono>
#include <memory>

namespace flockxr::actors {
namespace {

struct TeamActorState {
  explicit TeamActorState(TeamActorConfig c) : round(std::move(c)), drones(round.config().drones) {}
  team::ControlRound round;
  std::vector<caf::actor> drones;  ///< where each slot's commands go: the sender of its odometry
  caf::actor session;
  std::uint64_t plan_version = 0;
  caf::actor_clock::time_point last_round{};
  std::uint64_t rounds = 0;
};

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

}  // namespace

caf::behavior team_actor(caf::event_based_actor* self, TeamActorConfig config, caf::actor planner, caf::actor map) {
  auto state = std::make_shared<TeamActorState>(std::move(config));
  const auto period = std::chrono::microseconds(static_cast<long>(1e6 * state->round.period_s()));
  // The fallback when odometry is late or drones fell silent: a round 1.5 periods after the
  // last one (a timer on its own period would beat the odometry and age every state by up to
  // a period).
  const auto fallback = period * 3 / 2;
  self->delayed_send(self, fallback, tick_atom::value, std::uint64_t{0});

  auto since_last_round = [=] {
    return std::chrono::duration<double>(self->clock().now() - state->last_round).count();
  };

  auto run_round = [=]() {
    auto& s = *state;
    const double elapsed = since_last_round();
    s.last_round = self->clock().now();
    ++s.rounds;
    self->delayed_send(self, fallback, tick_atom::value, s.rounds);

    const auto needs = s.round.begin(elapsed);
    if (!needs.live) return;
    if (needs.voxels) {
      self->request(map, caf::infinite, voxels_atom::value, needs.voxels->center, needs.voxels->radius_m)
          .then([=](const Voxels& v) { state->round.accept_voxels(v ? *v : std::vector<Eigen::Vector3d>{}); });
    }
    if (needs.plan) {
      self->request(planner, caf::infinite, plan_atom::value, *needs.plan)
          .then(
              [=](const Plan& plan) {
                auto& st = *state;
                if (!plan) {
                  st.round.plan_failed();
                  return;
                }
                st.round.accept_plan(*plan);
                if (st.session) self->send(st.session, frame_atom::value, encode_plan(*plan, ++st.plan_version, st.round.clock_s()));
              },
              [=](caf::error&) { state->round.plan_failed(); });
    }
    const auto& result = s.round.control();
    for (const auto& c : result.commands)
      self->send(s.drones[c.slot], command_atom::value, sim::DroneCommand{c.command.p, c.command.v, c.command.a});
    if (s.session && result.publish) self->send(s.session, frame_atom::value, encode_report(s.round.report()));
  };

  return {
      [=](odom_atom, std::size_t index, const sim::DroneState& drone, double stamp_s) {
        if (!state->round.report(index, team::DroneOdometry{drone.p, drone.v, drone.yaw_rad}, stamp_s)) return;
        state->drones[index] = caf::actor_cast<caf::actor>(self->current_sender());
        if (state->round.ready(since_last_round())) run_round();
      },
      [=](lost_atom, std::size_t index) { state->round.lose(index); },
      [=](subscribe_atom, const caf::actor& session) { state->session = session; },
      [=](marker_atom, const std::optional<team::Marker>& marker) { state->round.set_marker(marker); },
      [=](final_atom, const Eigen::Vector3d& goal) { state->round.set_goal(goal); },
      [=](tick_atom, std::uint64_t rounds_then) {
        if (rounds_then == state->rounds) run_round();  // no round since that one: odometry is late
      },
  };
}

}  // namespace flockxr::actors
