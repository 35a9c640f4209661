#include "drone/core/failsafe.hpp"

namespace flockxr::drone {

void CommandFailsafe::on_command(const sim::DroneCommand& command, double now_s) {
  last_ = command;
  last_s_ = now_s;
  have_command_ = true;
}

sim::DroneCommand CommandFailsafe::active(double now_s, const sim::DroneState& state) {
  const bool fresh = have_command_ && now_s - last_s_ <= timeout_s_;
  if (fresh) {
    engaged_ = false;
    latched_ = false;
    return last_;
  }
  if (!engaged_ && have_command_) ++engagements_;
  engaged_ = true;
  if (!latched_) {
    hover_ = sim::DroneCommand{state.p, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), state.yaw_rad};
    latched_ = true;
  }
  return hover_;
}

}  // namespace flockxr::drone
