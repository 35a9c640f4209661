#pragma once

// Copies between the ROS 2 messages of schema/drone_link.idl (idlc's C structs) and the link
// core's views. No logic here: the core validates.

#include "drone/core/link_codec.hpp"
#include "drone_link.h"

#include <string>
#include <string_view>
#include <vector>

namespace flockxr::dds {

using OdometryMsg = nav_msgs_msg_dds__Odometry_;
using CloudMsg = sensor_msgs_msg_dds__PointCloud2_;
using CommandMsg = trajectory_msgs_msg_dds__MultiDOFJointTrajectory_;

inline const dds_topic_descriptor_t& odometry_type() { return nav_msgs_msg_dds__Odometry__desc; }
inline const dds_topic_descriptor_t& cloud_type() { return sensor_msgs_msg_dds__PointCloud2__desc; }
inline const dds_topic_descriptor_t& command_type() { return trajectory_msgs_msg_dds__MultiDOFJointTrajectory__desc; }

/// builtin_interfaces/Time <-> seconds.
double seconds(const builtin_interfaces_msg_dds__Time_& t);
builtin_interfaces_msg_dds__Time_ stamp(double seconds);

drone::OdometryView view(const OdometryMsg& m);
/// The cloud's view; `fields` holds the field views it points into.
drone::PointCloudView view(const CloudMsg& m, std::vector<drone::PointFieldView>& fields);
drone::CommandView view(const CommandMsg& m);
/// The cloud's header.frame_id ("" when unset).
std::string_view frame_id(const CloudMsg& m);

/// A message to write that owns what its C struct points to (strings, sequences); set()
/// refreshes every pointer, so copies stay valid.
struct OdometryOut {
  OdometryOut(std::string frame_id, std::string child_frame_id);
  /// Fills the message from `o`; valid until the next call.
  const OdometryMsg& set(const drone::OdometryView& o);
  OdometryMsg msg{};
  std::string frame, child;
};
struct CloudOut {
  explicit CloudOut(std::string frame_id);
  /// An xyz float32 cloud (height 1) of `points` stamped `stamp_s`.
  const CloudMsg& set(std::span<const Eigen::Vector3f> points, double stamp_s);
  CloudMsg msg{};
  std::string frame;
  std::vector<std::uint8_t> data;
  std::vector<sensor_msgs_msg_dds__PointField_> fields;
};
struct CommandOut {
  /// Commands to `drone_id` (the joint name) in `frame_id` (the map frame the drone's odometry is in).
  CommandOut(std::string drone_id, std::string frame_id);
  /// One point: transforms[0] = position and heading (rotation about z by c.yaw_rad, none:
  /// identity), velocities[0], accelerations[0].
  const CommandMsg& set(const sim::DroneCommand& c, double stamp_s);
  CommandMsg msg{};
  std::string joint, frame;
  char* joint_ptr = nullptr;
  trajectory_msgs_msg_dds__MultiDOFJointTrajectoryPoint_ point{};
  geometry_msgs_msg_dds__Transform_ transform{};
  geometry_msgs_msg_dds__Twist_ velocity{}, acceleration{};
};

}  // namespace flockxr::dds
