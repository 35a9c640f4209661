#pragma once

// The part of PX4's commander that a simulated px4 drone needs: arming and offboard by
// VehicleCommand only, offboard only while OffboardControlMode keeps coming (PX4 refuses to
// switch without it and leaves offboard when it stops for COM_OF_LOSS_T, holding position),
// and the set-points followed only while armed in offboard. Pure: no DDS.

#include "sim/core/drone_dynamics.hpp"

#include <cstdint>
#include <string>

namespace flockxr::dronesim {

class Px4Vehicle {
 public:
  /// `offboard_loss_s` > 0 [s]: heartbeat silence after which offboard is left (PX4's
  /// COM_OF_LOSS_T). `preflight_done`: starts armed and switches to offboard by itself at the
  /// first heartbeat, as a PX4 whose pilot armed it and chose offboard (tests that are not
  /// about arming).
  Px4Vehicle(double offboard_loss_s, bool preflight_done);

  /// An OffboardControlMode heartbeat at `now_s` [s].
  void on_heartbeat(double now_s);
  /// A TrajectorySetpoint already in the map's frame.
  void on_setpoint(const sim::DroneCommand& setpoint);

  struct Answer {
    std::uint8_t result = 0;  ///< VehicleCommandAck result (0 accepted, 1 temporarily rejected, 3 unsupported)
    std::string why;          ///< for the simulator's log
  };
  /// A VehicleCommand (MAV_CMD `command` with param1, param2) at `now_s`.
  Answer on_command(std::uint32_t command, float param1, float param2, double now_s);

  /// The command to fly at `now_s` for a drone in `state`: the newest set-point while armed in
  /// offboard with a fresh heartbeat, else a hold where the drone is (latched).
  sim::DroneCommand active(double now_s, const sim::DroneState& state);

  bool armed() const { return armed_; }
  bool offboard() const { return offboard_; }
  /// VehicleStatus.nav_state: 14 offboard, 4 hold (auto loiter), 2 position.
  std::uint8_t nav_state() const;
  /// How many times offboard was left because the heartbeat stopped.
  unsigned offboard_losses() const { return losses_; }

 private:
  bool heartbeat_fresh(double now_s) const;

  double loss_s_;
  bool preflight_done_;
  bool armed_ = false;
  bool offboard_ = false;
  bool held_ = false;  ///< in hold after leaving offboard
  bool heard_ = false;
  double last_heartbeat_s_ = 0.0;
  bool have_setpoint_ = false;
  sim::DroneCommand setpoint_;
  bool latched_ = false;
  sim::DroneCommand hold_;
  unsigned losses_ = 0;
};

}  // namespace flockxr::dronesim
