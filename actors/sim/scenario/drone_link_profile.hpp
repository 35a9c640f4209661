#pragma once

// How a `link: dds` drone speaks on the wire: its profile (the message set and conventions of
// its stack), its topic names, the frames it reports in and the transforms of its cameras.
// Read from the scenario's drone entry (drone_entry.cpp); the server's DDS link and
// flockxr-dronesim both follow it.

#include <Eigen/Geometry>

#include <cstdint>
#include <string>
#include <vector>

namespace flockxr::sim {

/// The drone's stack.
enum class LinkProfile : std::uint8_t {
  kRos2,    ///< ROS 2 messages on <ns>/odom, <ns>/cloud, <ns>/cmd (rmw_cyclonedds, any ROS 2 drone)
  kMavros,  ///< MAVROS' names: <ns>/mavros/local_position/odom, <ns>/mavros/setpoint_trajectory/local
  kPx4,     ///< PX4 over uXRCE-DDS: px4_msgs on <ns>/fmu/out/vehicle_odometry, <ns>/fmu/in/trajectory_setpoint, ... (NED/FRD)
};
/// "ros2", "mavros", "px4".
const char* to_string(LinkProfile p);

/// A frame the drone's clouds may arrive in and where it sits on the body.
struct CloudFrame {
  std::string frame_id;                                      ///< header.frame_id of its clouds
  Eigen::Isometry3d to_body = Eigen::Isometry3d::Identity(); ///< p_body = to_body * p_frame [m]
};

/// The drone's link. Topic names are ROS 2 names (absolute, without DDS's "rt/" prefix).
struct DdsDroneLink {
  LinkProfile profile = LinkProfile::kRos2;
  std::string ns;           ///< the drone's namespace ("/<id>" unless the entry says; "" none)
  std::string odom_topic;   ///< nav_msgs/Odometry (ros2, mavros) or px4_msgs/VehicleOdometry (px4)
  std::string cloud_topic;  ///< sensor_msgs/PointCloud2
  std::string cmd_topic;    ///< trajectory_msgs/MultiDOFJointTrajectory or px4_msgs/TrajectorySetpoint
  /// header.frame_id odometry must carry (ENU, REP 105) and its child_frame_id (the body,
  /// FLU); other odometry is refused. PX4's VehicleOdometry carries no frame ids: its
  /// pose_frame must be NED or FRD instead.
  std::string odom_frame = "map";
  std::string body_frame;
  /// Frames other than the body that clouds may arrive in (a camera's optical frame); a cloud
  /// in any other frame is refused.
  std::vector<CloudFrame> cloud_frames;
  std::uint8_t px4_system_id = 1;  ///< PX4: the vehicle's MAV_SYS_ID (VehicleCommand.target_system)

  /// A PX4 topic of the drone: <ns>/fmu/<leaf> (leaf "in/offboard_control_mode", ...).
  std::string px4_topic(const std::string& leaf) const { return ns + "/fmu/" + leaf; }
};

}  // namespace flockxr::sim
