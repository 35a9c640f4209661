#pragma once

// PX4's frames and FlockXR's: PX4 reports and takes poses in NED (x north, y east, z down)
// with an FRD body (x forward, y right, z down); the map is ENU (x east, y north, z up) with
// an FLU body (REP 103/105). A pure core: the px4 profile's wire copies px4_msgs into these
// views and back (server/dds/px4_wire.hpp).

#include "drone/core/link_codec.hpp"

#include <Eigen/Geometry>

#include <cstdint>
#include <optional>

namespace flockxr::drone::px4 {

/// VehicleOdometry's frame codes (pose_frame, velocity_frame).
inline constexpr std::uint8_t kPoseFrameNed = 1, kPoseFrameFrd = 2;
inline constexpr std::uint8_t kVelocityFrameNed = 1, kVelocityFrameFrd = 2, kVelocityFrameBodyFrd = 3;

/// A point or vector between NED and ENU (the same swap both ways: (x, y, z) -> (y, x, -z)).
Eigen::Vector3d ned_to_enu(const Eigen::Vector3d& v);
Eigen::Vector3d enu_to_ned(const Eigen::Vector3d& v);
/// Body orientations: q_ned_frd (FRD body to NED) <-> q_enu_flu (FLU body to ENU).
Eigen::Quaterniond ned_frd_to_enu_flu(const Eigen::Quaterniond& q_ned_frd);
Eigen::Quaterniond enu_flu_to_ned_frd(const Eigen::Quaterniond& q_enu_flu);
/// Headings: PX4's yaw (from north toward east) <-> the map's (from east toward north) [rad, (-pi, pi]].
double ned_yaw_to_enu(double yaw_ned_rad);
double enu_yaw_to_ned(double yaw_enu_rad);

/// px4_msgs/VehicleOdometry as read (floats widened).
struct OdometryView {
  std::uint8_t pose_frame = 0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();   ///< [m] in pose_frame
  Eigen::Vector4d q_wxyz{1.0, 0.0, 0.0, 0.0};           ///< FRD body to pose_frame, (w, x, y, z) as PX4 orders it
  std::uint8_t velocity_frame = 0;
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();   ///< [m/s] in velocity_frame
};

/// The odometry in the map's conventions (ENU pose, FLU body twist) stamped `stamp_s`, or why
/// it is refused: a pose or velocity frame other than NED / FRD (kUnknownFrame), NaN (PX4's
/// "invalid", kNonFinite). An FRD world frame (arbitrary heading) is taken as NED: the map is
/// the drone's own local frame.
struct OdometryResult {
  std::optional<drone::OdometryView> odometry;
  Refusal refusal = Refusal::kUnknownFrame;
};
OdometryResult to_enu(const OdometryView& px4, double stamp_s);

/// The VehicleOdometry a PX4 drone in `state` reports (NED pose, NED velocity).
OdometryView from_state(const sim::DroneState& state);

/// px4_msgs/TrajectorySetpoint (NED) as read or written; NaN: not controlled.
struct SetpointView {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();      ///< [m]
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();      ///< [m/s]
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();  ///< [m/s^2]
  double yaw_rad = 0.0;                                    ///< NED heading
};
/// The set-point PX4 gets for `command` (the heading from command.yaw_rad, none: hold, NaN).
SetpointView to_setpoint(const sim::DroneCommand& command);
/// The command a set-point asks for in the map's frame, or why it is refused (non-finite
/// position, velocity or acceleration, out of range). A NaN yaw leaves the heading free.
CommandResult from_setpoint(const SetpointView& setpoint, const LinkLimits& limits);

}  // namespace flockxr::drone::px4
