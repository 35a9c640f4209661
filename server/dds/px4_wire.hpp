#pragma once

// Copies between px4_msgs (schema/px4_msgs.idl, idlc's C structs) and the px4 core's views
// (drone/core/px4_frames.hpp), and PX4's constants the link uses. No logic here.

#include "drone/core/px4_frames.hpp"
#include "px4_msgs.h"

#include <cstdint>

namespace flockxr::dds::px4 {

using OdometryMsg = px4_msgs_msg_dds__VehicleOdometry_;
using SetpointMsg = px4_msgs_msg_dds__TrajectorySetpoint_;
using OffboardModeMsg = px4_msgs_msg_dds__OffboardControlMode_;
using VehicleCommandMsg = px4_msgs_msg_dds__VehicleCommand_;
using CommandAckMsg = px4_msgs_msg_dds__VehicleCommandAck_;
using StatusMsg = px4_msgs_msg_dds__VehicleStatus_;

inline const dds_topic_descriptor_t& odometry_type() { return px4_msgs_msg_dds__VehicleOdometry__desc; }
inline const dds_topic_descriptor_t& setpoint_type() { return px4_msgs_msg_dds__TrajectorySetpoint__desc; }
inline const dds_topic_descriptor_t& offboard_mode_type() { return px4_msgs_msg_dds__OffboardControlMode__desc; }
inline const dds_topic_descriptor_t& vehicle_command_type() { return px4_msgs_msg_dds__VehicleCommand__desc; }
inline const dds_topic_descriptor_t& command_ack_type() { return px4_msgs_msg_dds__VehicleCommandAck__desc; }
inline const dds_topic_descriptor_t& status_type() { return px4_msgs_msg_dds__VehicleStatus__desc; }

/// VehicleCommand codes (MAVLink MAV_CMD) and their parameters.
inline constexpr std::uint32_t kCmdComponentArmDisarm = 400;  ///< param1: 1 arm, 0 disarm
inline constexpr std::uint32_t kCmdDoSetMode = 176;           ///< param1: 1 (custom mode), param2: main mode
inline constexpr float kCustomMainModeOffboard = 6.0f;        ///< PX4_CUSTOM_MAIN_MODE_OFFBOARD
/// VehicleStatus codes.
inline constexpr std::uint8_t kArmingStateArmed = 2;
inline constexpr std::uint8_t kNavStateOffboard = 14;
inline constexpr std::uint8_t kNavStateAutoLoiter = 4;

/// The microseconds PX4's messages are stamped in: the sender's clock, as px4_ros_com's
/// examples stamp (PX4 keeps its own boot clock for what it publishes).
std::uint64_t micros(double seconds);

drone::px4::OdometryView view(const OdometryMsg& m);
OdometryMsg message(const drone::px4::OdometryView& o, double stamp_s);
drone::px4::SetpointView view(const SetpointMsg& m);
SetpointMsg message(const drone::px4::SetpointView& s, double stamp_s);
/// The offboard heartbeat for position, velocity and acceleration set-points.
OffboardModeMsg offboard_heartbeat(double stamp_s);
/// A command from FlockXR (source system 255, a ground station's id) to `target_system`.
VehicleCommandMsg vehicle_command(std::uint32_t command, float param1, float param2, std::uint8_t target_system,
                                  double stamp_s);

}  // namespace flockxr::dds::px4
