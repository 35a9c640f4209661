#pragma once

// The drone link's samples reduced to what FlockXR reads, and their validation. A pure core:
// it knows neither DDS nor CAF; the DDS layer copies the ROS 2 messages (schema/drone_link.idl)
// into these views and back. Every refusal has a reason that the caller counts.

#include "sim/core/drone_dynamics.hpp"

#include <Eigen/Geometry>

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

namespace flockxr::drone {

/// Why a sample was refused.
enum class Refusal : std::uint8_t {
  kNonFinite,       ///< NaN or infinite position, orientation, velocity or set-point
  kOutOfRange,      ///< a position or speed beyond the limits (a corrupted or wrong-unit sample)
  kBadQuaternion,   ///< orientation norm far from 1
  kBadLayout,       ///< cloud without x, y, z float32 fields inside point_step, or big-endian
  kSizeMismatch,    ///< cloud data size is not row_step x height, or row_step < width x point_step
  kTooManyPoints,   ///< cloud larger than LinkLimits::max_cloud_points
  kNoPose,          ///< cloud whose stamp has no odometry within max_pose_gap_s
  kEmptyCommand,    ///< command without a point or a transform
  kUnknownFrame,    ///< odometry or a cloud in a frame the drone's link does not know
  kCount
};
inline constexpr std::size_t kRefusalKinds = static_cast<std::size_t>(Refusal::kCount);
/// A short name for logs ("non_finite", ...).
const char* to_string(Refusal r);

/// Limits on what the link accepts.
struct LinkLimits {
  std::size_t max_cloud_points = 200'000;  ///< larger clouds are refused (D455 downsampled: 19,200)
  double max_abs_position_m = 1.0e4;       ///< |p| on any axis [m]
  double max_speed_mps = 100.0;            ///< |v| [m/s]
  double quaternion_tolerance = 0.1;       ///< | |q| - 1 | allowed before refusing
  double max_pose_gap_s = 0.25;            ///< a cloud takes the pose of the odometry nearest in stamp
  double lost_after_s = 0.5;               ///< a drone without odometry this long is lost [s]
};

/// nav_msgs/Odometry as read: pose in the inertial frame, twist in the body frame (REP 105).
struct OdometryView {
  double stamp_s = 0.0;                                 ///< header.stamp [s], the drone's clock
  std::string_view frame_id;                            ///< header.frame_id (borrowed from the sample)
  std::string_view child_frame_id;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();   ///< [m], frame I
  Eigen::Vector4d orientation_xyzw{0.0, 0.0, 0.0, 1.0}; ///< body to inertial
  Eigen::Vector3d linear_body = Eigen::Vector3d::Zero();///< [m/s], frame B
};

/// The drone state in frame I (velocity rotated out of the body), or the reason it is refused.
struct OdometryResult {
  std::optional<sim::DroneState> state;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  ///< body to inertial
  Refusal refusal = Refusal::kNonFinite;
};
OdometryResult decode_odometry(const OdometryView& odom, const LinkLimits& limits);

/// The odometry a drone sends for `state` (yaw only: the team flies level).
OdometryView encode_odometry(const sim::DroneState& state, double stamp_s);

/// One sensor_msgs/PointField.
struct PointFieldView {
  std::string_view name;
  std::uint32_t offset = 0;
  std::uint8_t datatype = 0;  ///< 7: FLOAT32
  std::uint32_t count = 1;
};
inline constexpr std::uint8_t kFloat32 = 7;

/// sensor_msgs/PointCloud2 as read; `data` borrows the sample's buffer.
struct PointCloudView {
  std::uint32_t height = 1;
  std::uint32_t width = 0;
  std::span<const PointFieldView> fields;
  bool is_bigendian = false;
  std::uint32_t point_step = 0;  ///< [bytes]
  std::uint32_t row_step = 0;    ///< [bytes]
  std::span<const std::uint8_t> data;
};

/// The cloud's points in the body frame [m]; non-finite points (ROS' "invalid") are dropped
/// and counted, a malformed cloud is refused.
struct CloudResult {
  std::optional<std::vector<Eigen::Vector3f>> points;
  std::size_t dropped_non_finite = 0;
  Refusal refusal = Refusal::kBadLayout;
};
CloudResult decode_cloud(const PointCloudView& cloud, const LinkLimits& limits);

/// The x, y, z float32 fields the drones send, and their packed data (point_step 12, height 1).
std::array<PointFieldView, 3> xyz_fields();
inline constexpr std::uint32_t kXyzPointStep = 12;
std::vector<std::uint8_t> encode_cloud_data(std::span<const Eigen::Vector3f> points);

/// The rotation about z by `yaw_rad` [rad] as a quaternion (x, y, z, w).
Eigen::Vector4d yaw_quaternion(double yaw_rad);
/// The heading of the body x axis in the horizontal plane [rad, (-pi, pi]] of the rotation
/// `q_xyzw` (its ZYX yaw; for a rotation about z alone, its angle). `q_xyzw` need not be unit.
double yaw_of(const Eigen::Vector4d& q_xyzw);

/// trajectory_msgs/MultiDOFJointTrajectory's first point as read: the first transform's
/// translation and rotation (the heading: MAVROS takes the set-point's yaw from it), and the
/// first velocity and acceleration when present (else zero).
struct CommandView {
  double stamp_s = 0.0;  ///< header.stamp [s], the sender's clock
  std::size_t points = 0;
  std::size_t transforms = 0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector4d rotation_xyzw{0.0, 0.0, 0.0, 1.0};  ///< transforms[0].rotation
  std::optional<Eigen::Vector3d> velocity;
  std::optional<Eigen::Vector3d> acceleration;
};
/// The command with its heading (yaw_rad always set, from the rotation), or the reason it is refused.
struct CommandResult {
  std::optional<sim::DroneCommand> command;
  Refusal refusal = Refusal::kEmptyCommand;
};
CommandResult decode_command(const CommandView& command, const LinkLimits& limits);

/// The stamp of a remote sample moved onto this machine's steady clock [s]: `now_steady_s`
/// minus the sample's age by the wall clocks (0 when the sender's clock runs ahead).
double to_steady_clock(double stamp_wall_s, double now_wall_s, double now_steady_s);

}  // namespace flockxr::drone
