#include "drone/sim_drone_actor.hpp"

#include <Eigen/Geometry>
#include <caf/actor_system.hpp>
#include <caf/stateful_actor.hpp>
#include <caf/typed_event_based_actor.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <random>

namespace flockxr::actors {
namespace {

/// (step): the next fixed step of the dynamics is due (the actor's own timer).
using step_atom = caf::atom_constant<caf::atom("dronestep")>;

/// The simulated drone as it is spawned: its interface and its own timer.
using sim_drone_impl = drone_actor::extend<caf::reacts_to<step_atom>>;

struct SimDroneState {
  SimDroneConfig config;
  team_actor team;
  map_actor map;
  sim::DroneState drone;
  sim::DroneCommand command;
  std::optional<sim::DepthSensor> sensor;
  std::mt19937 rng;
  double clock_s = 0.0;
  double next_cloud_s = 0.0;
  caf::actor_clock::duration_type period{};  ///< one fixed step
  caf::actor_clock::time_point next_tick{};  ///< when the next fixed step is due (the actor's clock)
};

sim_drone_impl::behavior_type sim_drone_fn(sim_drone_impl::stateful_pointer<SimDroneState> self, SimDroneConfig config,
                                           team_actor team, map_actor map) {
  auto& s = self->state;
  s.config = std::move(config);
  s.team = std::move(team);
  s.map = std::move(map);
  s.drone = s.config.start;
  s.command = {s.drone.p, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), std::nullopt};
  s.sensor.emplace(s.config.sensor);
  s.rng.seed(s.config.seed);
  s.period = std::chrono::duration_cast<caf::actor_clock::duration_type>(std::chrono::duration<double>(1.0 / s.config.rate_hz));
  s.next_tick = self->clock().now();
  self->send(self, step_atom::value);
  return {
      [self](command_atom, const sim::DroneCommand& command) { self->state.command = command; },
      [self](step_atom) {
        auto& s = self->state;
        const double dt = 1.0 / s.config.rate_hz;
        sim::step_drone(s.drone, s.command, s.config.dynamics, dt);
        sim::yaw_toward_velocity(s.drone, dt);
        s.clock_s += dt;
        const double stamp = std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
        self->send(s.team, odom_atom::value, s.config.index, s.drone, stamp);
        if (s.config.world && s.clock_s >= s.next_cloud_s) {
          Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
          T.translate(s.drone.p);
          T.rotate(Eigen::AngleAxisd(s.drone.yaw_rad, Eigen::Vector3d::UnitZ()));
          self->send(s.map, cloud_atom::value,
                     Cloud{std::make_shared<const std::vector<Eigen::Vector3f>>(s.sensor->scan(*s.config.world, T, s.rng))}, T);
          s.next_cloud_s += 1.0 / s.config.sensor.rate_hz;
        }
        // Steps are due on a fixed grid of the actor's clock, so the simulated drone keeps real
        // time as a real one does: a timer that fires late (it always does, by the time a tick
        // takes and the scheduler's latency) shortens the next wait instead of slowing the
        // physics (a delay after each tick ran the dynamics 2 % slow on an idle machine while
        // the team's rounds measure real time). More than two steps behind, the grid restarts.
        s.next_tick += s.period;
        const auto now = self->clock().now();
        if (now - s.next_tick > 2 * s.period) s.next_tick = now;
        self->delayed_send(self, std::max(caf::actor_clock::duration_type::zero(), s.next_tick - now), step_atom::value);
      },
  };
}

}  // namespace

drone_actor spawn_sim_drone(caf::actor_system& system, SimDroneConfig config, team_actor team, map_actor map) {
  return system.spawn(sim_drone_fn, std::move(config), std::move(team), std::move(map));
}

}  // namespace flockxr::actors
