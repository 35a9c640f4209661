#include "sim/core/drone_dynamics.hpp"

#include <algorithm>
#include <cmath>

namespace flockxr::sim {
namespace {
Eigen::Vector3d clamp_norm(const Eigen::Vector3d& x, double limit) {
  const double n = x.norm();
  return n > limit ? Eigen::Vector3d(x * (limit / n)) : x;
}
}  // namespace

void step_drone(DroneState& s, const DroneCommand& command, const DroneDynamicsConfig& c, double dt) {
  if (!(dt > 0.0)) return;
  const bool valid = command.p.allFinite() && command.v.allFinite() && command.a.allFinite();
  const DroneCommand cmd = valid ? command : DroneCommand{s.p, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), std::nullopt};
  const Eigen::Vector3d demanded =
      clamp_norm(c.position_gain * (cmd.p - s.p) + c.velocity_gain * (cmd.v - s.v) + cmd.a, c.max_accel_mps2);
  s.a += (1.0 - std::exp(-dt / c.response_time_s)) * (demanded - s.a);
  s.v = clamp_norm(s.v + s.a * dt, c.max_speed_mps);
  s.p += s.v * dt;
}

void yaw_toward_velocity(DroneState& d, double dt_s) {
  const Eigen::Vector2d v = d.v.head<2>();
  if (v.norm() < 0.1) return;
  turn_toward_yaw(d, std::atan2(v.y(), v.x()), dt_s);
}

void turn_toward_yaw(DroneState& d, double yaw_rad, double dt_s) {
  if (!std::isfinite(yaw_rad)) return;
  constexpr double kYawRate = M_PI / 3.0;
  const double error = std::remainder(yaw_rad - d.yaw_rad, 2.0 * M_PI);
  d.yaw_rad += std::clamp(error, -kYawRate * dt_s, kYawRate * dt_s);
}

}  // namespace flockxr::sim
