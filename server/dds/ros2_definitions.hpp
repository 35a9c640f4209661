#pragma once

// ROS 2 names and message definitions of the drone link's types, as rosbag2 records them:
// MCAP schemas of encoding `ros2msg` named by the ROS 2 type ("nav_msgs/msg/Odometry").

#include <optional>
#include <string>
#include <string_view>

namespace flockxr::dds {

/// The `ros2msg` schema text rosbag2 writes for `type` ("pkg/msg/Type"; "pkg/Type" is
/// accepted too): the type's .msg text, then for each type it depends on, first seen
/// depth-first with each type's dependencies in sorted order, "\n", a line of 80 '=', a line
/// "MSG: pkg/Type" and that type's .msg text. None for a type the link does not use. Types:
/// nav_msgs/msg/Odometry, sensor_msgs/msg/PointCloud2,
/// trajectory_msgs/msg/MultiDOFJointTrajectory, px4_msgs/msg/{VehicleOdometry,
/// TrajectorySetpoint, OffboardControlMode, VehicleCommand, VehicleCommandAck, VehicleStatus}
/// and what they depend on (ros2_msg_texts.hpp). The view lives as long as the program.
std::optional<std::string_view> ros2msg_definition(std::string_view type);

/// ROS 2's name of a DDS type as rosidl names it on the wire: "nav_msgs::msg::dds_::Odometry_"
/// -> "nav_msgs/msg/Odometry". Any other name comes back with "::" turned into "/".
std::string ros2_type_name(std::string_view dds_type_name);

}  // namespace flockxr::dds
