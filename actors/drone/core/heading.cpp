#include "drone/core/heading.hpp"

#include <cmath>

namespace flockxr::drone {

void HeadingRule::on_odometry(double yaw_rad) {
  if (!commanded_ && std::isfinite(yaw_rad)) held_rad_ = std::remainder(yaw_rad, 2.0 * M_PI);
}

double HeadingRule::heading(const sim::DroneCommand& command) {
  if (command.yaw_rad && std::isfinite(*command.yaw_rad)) {
    held_rad_ = std::remainder(*command.yaw_rad, 2.0 * M_PI);
    commanded_ = true;
  } else if (const Eigen::Vector2d v = command.v.head<2>(); v.allFinite() && v.norm() > min_speed_mps_) {
    held_rad_ = std::atan2(v.y(), v.x());
    commanded_ = true;
  }
  return held_rad_;
}

}  // namespace flockxr::drone
