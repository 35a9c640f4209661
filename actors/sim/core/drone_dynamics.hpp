#pragma once

#include <Eigen/Core>

#include <optional>

namespace flockxr::sim {

/// A quadrotor under its own flight controller, reduced to what the team law sees: a
/// position controller (PD on the commanded position and velocity plus the acceleration
/// feed-forward) whose demanded acceleration is reached through a first-order lag, the
/// attitude and thrust loop of a real multirotor (tau about 0.1-0.2 s), with the tilt-limited
/// acceleration and the speed saturated.
struct DroneDynamicsConfig {
  double position_gain = 4.0;      ///< [1/s^2]
  double velocity_gain = 3.0;      ///< [1/s]
  double response_time_s = 0.15;   ///< lag of the achieved acceleration [s], > 0
  double max_accel_mps2 = 4.0;     ///< [m/s^2]
  double max_speed_mps = 2.0;      ///< [m/s]
};

struct DroneState {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();  ///< [m]
  Eigen::Vector3d v = Eigen::Vector3d::Zero();  ///< [m/s]
  Eigen::Vector3d a = Eigen::Vector3d::Zero();  ///< achieved acceleration [m/s^2]
  double yaw_rad = 0.0;                          ///< heading (the camera looks along it)
};

struct DroneCommand {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();  ///< [m]
  Eigen::Vector3d v = Eigen::Vector3d::Zero();  ///< [m/s]
  Eigen::Vector3d a = Eigen::Vector3d::Zero();  ///< feed-forward [m/s^2]
  /// Heading set-point [rad] (from x toward y of the map frame). None: the team law gives no
  /// heading and the drone link chooses one (drone/core/heading.hpp).
  std::optional<double> yaw_rad;
};

/// Advances `state` by `dt_s` [s] toward `command`. The lag is integrated exactly
/// (a += (1 - e^(-dt/tau)) (a_des - a)), then velocity and position semi-implicitly; stable at
/// any step. Non-finite commands are ignored (the drone hovers: command = its own position).
void step_drone(DroneState& state, const DroneCommand& command, const DroneDynamicsConfig& config, double dt_s);

/// Turns the heading (and so the camera) toward the horizontal velocity at pi/3 rad/s when
/// the drone moves faster than 0.1 m/s; `dt_s` [s].
void yaw_toward_velocity(DroneState& state, double dt_s);

/// Turns the heading toward `yaw_rad` [rad] the short way round at the same rate (pi/3 rad/s)
/// over `dt_s` [s]: a drone following a commanded heading.
void turn_toward_yaw(DroneState& state, double yaw_rad, double dt_s);

}  // namespace flockxr::sim
