#include "drone/core/link_codec.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace flockxr::drone {

const char* to_string(Refusal r) {
  switch (r) {
    case Refusal::kNonFinite: return "non_finite";
    case Refusal::kOutOfRange: return "out_of_range";
    case Refusal::kBadQuaternion: return "bad_quaternion";
    case Refusal::kBadLayout: return "bad_layout";
    case Refusal::kSizeMismatch: return "size_mismatch";
    case Refusal::kTooManyPoints: return "too_many_points";
    case Refusal::kNoPose: return "no_pose";
    case Refusal::kEmptyCommand: return "empty_command";
    case Refusal::kUnknownFrame: return "unknown_frame";
    case Refusal::kCount: break;
  }
  return "unknown";
}

OdometryResult decode_odometry(const OdometryView& odom, const LinkLimits& limits) {
  OdometryResult out;
  if (!std::isfinite(odom.stamp_s) || !odom.position.allFinite() || !odom.orientation_xyzw.allFinite() ||
      !odom.linear_body.allFinite()) {
    out.refusal = Refusal::kNonFinite;
    return out;
  }
  if (std::abs(odom.orientation_xyzw.norm() - 1.0) > limits.quaternion_tolerance) {
    out.refusal = Refusal::kBadQuaternion;
    return out;
  }
  if (odom.position.cwiseAbs().maxCoeff() > limits.max_abs_position_m || odom.linear_body.norm() > limits.max_speed_mps) {
    out.refusal = Refusal::kOutOfRange;
    return out;
  }
  const Eigen::Quaterniond q = Eigen::Quaterniond(odom.orientation_xyzw.w(), odom.orientation_xyzw.x(),
                                                  odom.orientation_xyzw.y(), odom.orientation_xyzw.z())
                                   .normalized();
  sim::DroneState s;
  s.p = odom.position;
  s.v = q * odom.linear_body;
  // Heading of the body x axis in the horizontal plane (ZYX yaw).
  const Eigen::Vector3d x_axis = q * Eigen::Vector3d::UnitX();
  s.yaw_rad = std::atan2(x_axis.y(), x_axis.x());
  out.pose = Eigen::Isometry3d::Identity();
  out.pose.translate(s.p);
  out.pose.rotate(q);
  out.state = s;
  return out;
}

OdometryView encode_odometry(const sim::DroneState& state, double stamp_s) {
  const Eigen::Quaterniond q(Eigen::AngleAxisd(state.yaw_rad, Eigen::Vector3d::UnitZ()));
  OdometryView o;
  o.stamp_s = stamp_s;
  o.position = state.p;
  o.orientation_xyzw = yaw_quaternion(state.yaw_rad);
  o.linear_body = q.conjugate() * state.v;
  return o;
}

CloudResult decode_cloud(const PointCloudView& cloud, const LinkLimits& limits) {
  CloudResult out;
  const std::uint64_t n = static_cast<std::uint64_t>(cloud.width) * cloud.height;
  if (n > limits.max_cloud_points) {
    out.refusal = Refusal::kTooManyPoints;
    return out;
  }
  if (cloud.is_bigendian) {
    out.refusal = Refusal::kBadLayout;
    return out;
  }
  std::array<std::optional<std::uint32_t>, 3> offset;
  for (const auto& f : cloud.fields) {
    const int axis = f.name == "x" ? 0 : f.name == "y" ? 1 : f.name == "z" ? 2 : -1;
    if (axis < 0) continue;
    if (f.datatype != kFloat32 || f.count != 1 || std::uint64_t{f.offset} + 4 > cloud.point_step) {
      out.refusal = Refusal::kBadLayout;
      return out;
    }
    offset[static_cast<std::size_t>(axis)] = f.offset;
  }
  if (!offset[0] || !offset[1] || !offset[2]) {
    out.refusal = Refusal::kBadLayout;
    return out;
  }
  if (std::uint64_t{cloud.row_step} < std::uint64_t{cloud.width} * cloud.point_step ||
      cloud.data.size() != std::uint64_t{cloud.row_step} * cloud.height) {
    out.refusal = Refusal::kSizeMismatch;
    return out;
  }
  std::vector<Eigen::Vector3f> points;
  points.reserve(static_cast<std::size_t>(n));
  // Rows without points hold nothing to read: never walk them (height may be 2^32 - 1).
  const std::uint32_t rows = cloud.width == 0 ? 0 : cloud.height;
  for (std::uint32_t r = 0; r < rows; ++r) {
    const std::uint8_t* row = cloud.data.data() + std::size_t{r} * cloud.row_step;
    for (std::uint32_t c = 0; c < cloud.width; ++c) {
      const std::uint8_t* point = row + std::size_t{c} * cloud.point_step;
      Eigen::Vector3f p;
      for (int k = 0; k < 3; ++k) std::memcpy(&p[k], point + *offset[static_cast<std::size_t>(k)], sizeof(float));
      if (p.allFinite()) points.push_back(p);
      else ++out.dropped_non_finite;
    }
  }
  out.points = std::move(points);
  return out;
}

std::array<PointFieldView, 3> xyz_fields() { return {{{"x", 0, kFloat32, 1}, {"y", 4, kFloat32, 1}, {"z", 8, kFloat32, 1}}}; }

std::vector<std::uint8_t> encode_cloud_data(std::span<const Eigen::Vector3f> points) {
  std::vector<std::uint8_t> data(points.size() * kXyzPointStep);
  for (std::size_t i = 0; i < points.size(); ++i) std::memcpy(data.data() + i * kXyzPointStep, points[i].data(), kXyzPointStep);
  return data;
}

CommandResult decode_command(const CommandView& c, const LinkLimits& limits) {
  CommandResult out;
  if (c.points == 0 || c.transforms == 0) {
    out.refusal = Refusal::kEmptyCommand;
    return out;
  }
  const Eigen::Vector3d v = c.velocity.value_or(Eigen::Vector3d::Zero());
  const Eigen::Vector3d a = c.acceleration.value_or(Eigen::Vector3d::Zero());
  if (!c.position.allFinite() || !v.allFinite() || !a.allFinite() || !c.rotation_xyzw.allFinite()) {
    out.refusal = Refusal::kNonFinite;
    return out;
  }
  if (std::abs(c.rotation_xyzw.norm() - 1.0) > limits.quaternion_tolerance) {
    out.refusal = Refusal::kBadQuaternion;
    return out;
  }
  if (c.position.cwiseAbs().maxCoeff() > limits.max_abs_position_m || v.norm() > limits.max_speed_mps) {
    out.refusal = Refusal::kOutOfRange;
    return out;
  }
  out.command = sim::DroneCommand{c.position, v, a, yaw_of(c.rotation_xyzw)};
  return out;
}

Eigen::Vector4d yaw_quaternion(double yaw_rad) {
  return {0.0, 0.0, std::sin(0.5 * yaw_rad), std::cos(0.5 * yaw_rad)};
}

double yaw_of(const Eigen::Vector4d& q) {
  const double x = q.x(), y = q.y(), z = q.z(), w = q.w();
  // Heading of R(q) e_x: atan2(R10, R00), scale-free in |q|.
  return std::atan2(2.0 * (w * z + x * y), w * w + x * x - y * y - z * z);
}

double to_steady_clock(double stamp_wall_s, double now_wall_s, double now_steady_s) {
  return now_steady_s - std::max(0.0, now_wall_s - stamp_wall_s);
}

}  // namespace flockxr::drone
