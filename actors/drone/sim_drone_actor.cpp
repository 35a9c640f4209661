#include "drone/sim_drone_actor.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>

namespace flockxr::actors {
namespace {

struct DroneActorState {
  explicit DroneActorState(SimDroneConfig c)
      : config(std::move(c)), drone(config.start), sensor(config.sensor), rng(config.seed) {
    command = {drone.p, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), std::nullopt};
  }
  SimDroneConfig config;
  sim::DroneState drone;
  sim::DroneCommand command;
  sim::DepthSensor sensor;
  std::mt19937 rng;
  double clock_s = 0.0;
  double next_cloud_s = 0.0;
  caf::actor_clock::time_point next_tick{};  ///< when the next fixed step is due (the actor's clock)
};

}  // namespace

caf::behavior sim_drone_actor(caf::event_based_actor* self, SimDroneConfig config, caf::actor team, caf::actor map) {
  auto state = std::make_shared<DroneActorState>(std::move(config));
  const auto period = std::chrono::duration_cast<caf::actor_clock::duration_type>(
      std::chrono::duration<double>(1.0 / state->config.rate_hz));
  state->next_tick = self->clock().now();
  self->send(self, tick_atom::value);
  return {
      [=](command_atom, const sim::DroneCommand& command) { state->command = command; },
      [=](tick_atom) {
        auto& s = *state;
        const double dt = 1.0 / s.config.rate_hz;
        sim::step_drone(s.drone, s.command, s.config.dynamics, dt);
        sim::yaw_toward_velocity(s.drone, dt);
        s.clock_s += dt;
        const double stamp = std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
        self->send(team, odom_atom::value, s.config.index, s.drone, stamp);
        if (s.config.world && s.clock_s >= s.next_cloud_s) {
          Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
          T.translate(s.drone.p);
          T.rotate(Eigen::AngleAxisd(s.drone.yaw_rad, Eigen::Vector3d::UnitZ()));
          self->send(map, cloud_atom::value, Cloud{std::make_shared<const std::vector<Eigen::Vector3f>>(
                                                  s.sensor.scan(*s.config.world, T, s.rng))},
                     T);
          s.next_cloud_s += 1.0 / s.config.sensor.rate_hz;
        }
        // Steps are due on a fixed grid of the actor's clock, so the simulated drone keeps real
        // time as a real one does: a timer that fires late (it always does, by the time a tick
        // takes and the scheduler's latency) shortens the next wait instead of slowing the
        // physics (a delay after each tick ran the dynamics 2 % slow on an idle machine while
        // the team's rounds measure real time). More than two steps behind, the grid restarts.
        s.next_tick += period;
        const auto now = self->clock().now();
        if (now - s.next_tick > 2 * period) s.next_tick = now;
        self->delayed_send(self, std::max(caf::actor_clock::duration_type::zero(), s.next_tick - now), tick_atom::value);
      },
  };
}

}  // namespace flockxr::actors
