#include "px4_vehicle.hpp"

namespace flockxr::dronesim {
namespace {
constexpr std::uint32_t kArmDisarm = 400, kSetMode = 176;
constexpr float kMainModeOffboard = 6.0f, kMainModeAuto = 4.0f;
constexpr std::uint8_t kAccepted = 0, kTemporarilyRejected = 1, kUnsupported = 3;
}  // namespace

Px4Vehicle::Px4Vehicle(double offboard_loss_s, bool preflight_done)
    : loss_s_(offboard_loss_s), preflight_done_(preflight_done), armed_(preflight_done) {}

bool Px4Vehicle::heartbeat_fresh(double now_s) const { return heard_ && now_s - last_heartbeat_s_ <= loss_s_; }

void Px4Vehicle::on_heartbeat(double now_s) {
  heard_ = true;
  last_heartbeat_s_ = now_s;
  if (preflight_done_ && armed_ && !offboard_ && !held_) offboard_ = true;
}

void Px4Vehicle::on_setpoint(const sim::DroneCommand& setpoint) {
  setpoint_ = setpoint;
  have_setpoint_ = true;
}

Px4Vehicle::Answer Px4Vehicle::on_command(std::uint32_t command, float param1, float param2, double now_s) {
  if (command == kArmDisarm) {
    armed_ = param1 > 0.5f;
    if (!armed_) offboard_ = false;
    return {kAccepted, armed_ ? "armed" : "disarmed"};
  }
  if (command == kSetMode && param2 == kMainModeOffboard) {
    // PX4 switches to offboard only while the heartbeat is streaming.
    if (!heartbeat_fresh(now_s)) return {kTemporarilyRejected, "offboard refused: no OffboardControlMode heartbeat"};
    offboard_ = true;
    held_ = false;
    return {kAccepted, "offboard"};
  }
  if (command == kSetMode && param2 == kMainModeAuto) {
    offboard_ = false;
    held_ = true;
    return {kAccepted, "hold"};
  }
  return {kUnsupported, "unsupported command " + std::to_string(command)};
}

sim::DroneCommand Px4Vehicle::active(double now_s, const sim::DroneState& state) {
  if (offboard_ && !heartbeat_fresh(now_s)) {
    offboard_ = false;
    held_ = true;
    ++losses_;
  }
  if (armed_ && offboard_ && have_setpoint_) {
    latched_ = false;
    return setpoint_;
  }
  if (!latched_) {
    hold_ = sim::DroneCommand{state.p, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), state.yaw_rad};
    latched_ = true;
  }
  return hold_;
}

std::uint8_t Px4Vehicle::nav_state() const { return offboard_ ? 14 : held_ ? 4 : 2; }

}  // namespace flockxr::dronesim
