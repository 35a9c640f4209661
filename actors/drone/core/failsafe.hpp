#pragma once

#include "sim/core/drone_dynamics.hpp"

namespace flockxr::drone {

/// A drone's command failsafe: it follows the newest command while commands keep coming, and
/// hovers where it is (position and heading latched when the failsafe engages, zero velocity
/// and acceleration) once none arrived for `timeout_s`, and before the first one.
class CommandFailsafe {
 public:
  /// `timeout_s` > 0 [s].
  explicit CommandFailsafe(double timeout_s = 0.5) : timeout_s_(timeout_s) {}

  /// A valid command received at `now_s` [s].
  void on_command(const sim::DroneCommand& command, double now_s);

  /// The command to fly at `now_s` for a drone in `state`.
  sim::DroneCommand active(double now_s, const sim::DroneState& state);

  /// True while hovering on the failsafe.
  bool engaged() const { return engaged_; }
  /// How many times it engaged after commands had been coming.
  unsigned engagements() const { return engagements_; }

 private:
  double timeout_s_;
  sim::DroneCommand last_;
  sim::DroneCommand hover_;
  double last_s_ = 0.0;
  bool have_command_ = false;
  bool engaged_ = true;
  bool latched_ = false;
  unsigned engagements_ = 0;
};

}  // namespace flockxr::drone
