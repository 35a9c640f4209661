#pragma once

// The heading a drone is told to fly (the yaw of its command). A pure core.

#include "sim/core/drone_dynamics.hpp"

namespace flockxr::drone {

/// The heading rule of the drone link: a command's own yaw when the team law gives one;
/// otherwise toward the commanded horizontal velocity once it exceeds `min_speed_mps`, as the
/// simulated drones turn toward their motion (their cameras must look where they go); below
/// that speed the last heading is held, so a hovering drone does not spin on noise. Before
/// any command moved it, the held heading is the drone's own (from its odometry).
class HeadingRule {
 public:
  /// `min_speed_mps` >= 0 [m/s]: the commanded speed in the plane above which the heading follows it.
  explicit HeadingRule(double min_speed_mps = 0.1) : min_speed_mps_(min_speed_mps) {}

  /// The drone's measured heading [rad]; held until a command first gives or moves it.
  void on_odometry(double yaw_rad);

  /// The heading [rad, in (-pi, pi]] for `command`; remembered as the one to hold.
  double heading(const sim::DroneCommand& command);

 private:
  double min_speed_mps_;
  double held_rad_ = 0.0;
  bool commanded_ = false;  ///< a command has set the heading (odometry no longer does)
};

}  // namespace flockxr::drone
