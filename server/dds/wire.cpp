#include "dds/wire.hpp"

#include <cmath>

namespace flockxr::dds {
namespace {

Eigen::Vector3d vec(const geometry_msgs_msg_dds__Vector3_& v) { return {v.x, v.y, v.z}; }
geometry_msgs_msg_dds__Vector3_ vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
char* c_str(std::string& s) { return s.data(); }

/// The usable length of an idlc sequence: a sample whose buffer is null holds nothing, whatever
/// its _length says (a hand-made or corrupted sample must not be read through a null pointer).
template <class Sequence>
std::uint32_t length(const Sequence& s) {
  return s._buffer != nullptr ? s._length : 0;
}

}  // namespace

double seconds(const builtin_interfaces_msg_dds__Time_& t) { return static_cast<double>(t.sec) + 1e-9 * t.nanosec; }

builtin_interfaces_msg_dds__Time_ stamp(double s) {
  const double whole = std::floor(s);
  auto nanos = static_cast<std::uint32_t>(std::lround((s - whole) * 1e9));
  auto sec = static_cast<std::int32_t>(whole);
  if (nanos >= 1'000'000'000u) nanos -= 1'000'000'000u, ++sec;
  return {sec, nanos};
}

drone::OdometryView view(const OdometryMsg& m) {
  drone::OdometryView o;
  o.stamp_s = seconds(m.header.stamp);
  o.frame_id = m.header.frame_id ? std::string_view(m.header.frame_id) : std::string_view();
  o.child_frame_id = m.child_frame_id ? std::string_view(m.child_frame_id) : std::string_view();
  const auto& p = m.pose.pose.position;
  const auto& q = m.pose.pose.orientation;
  o.position = {p.x, p.y, p.z};
  o.orientation_xyzw = {q.x, q.y, q.z, q.w};
  o.linear_body = vec(m.twist.twist.linear);
  return o;
}

drone::PointCloudView view(const CloudMsg& m, std::vector<drone::PointFieldView>& fields) {
  fields.clear();
  for (std::uint32_t i = 0; i < length(m.fields); ++i) {
    const auto& f = m.fields._buffer[i];
    fields.push_back({f.name ? std::string_view(f.name) : std::string_view(), f.offset, f.datatype, f.count});
  }
  drone::PointCloudView v;
  v.height = m.height;
  v.width = m.width;
  v.fields = fields;
  v.is_bigendian = m.is_bigendian;
  v.point_step = m.point_step;
  v.row_step = m.row_step;
  v.data = std::span<const std::uint8_t>(m.data._buffer, length(m.data));
  return v;
}

drone::CommandView view(const CommandMsg& m) {
  drone::CommandView c;
  c.stamp_s = seconds(m.header.stamp);
  c.points = length(m.points);
  if (c.points == 0) return c;
  const auto& p = m.points._buffer[0];
  c.transforms = length(p.transforms);
  if (c.transforms > 0) {
    const auto& t = p.transforms._buffer[0];
    c.position = vec(t.translation);
    c.rotation_xyzw = {t.rotation.x, t.rotation.y, t.rotation.z, t.rotation.w};
  }
  if (length(p.velocities) > 0) c.velocity = vec(p.velocities._buffer[0].linear);
  if (length(p.accelerations) > 0) c.acceleration = vec(p.accelerations._buffer[0].linear);
  return c;
}

OdometryOut::OdometryOut(std::string frame_id, std::string child_frame_id)
    : frame(std::move(frame_id)), child(std::move(child_frame_id)) {}

const OdometryMsg& OdometryOut::set(const drone::OdometryView& o) {
  msg.header.stamp = stamp(o.stamp_s);
  msg.header.frame_id = c_str(frame);
  msg.child_frame_id = c_str(child);
  msg.pose.pose.position = {o.position.x(), o.position.y(), o.position.z()};
  msg.pose.pose.orientation = {o.orientation_xyzw.x(), o.orientation_xyzw.y(), o.orientation_xyzw.z(), o.orientation_xyzw.w()};
  msg.twist.twist.linear = vec(o.linear_body);
  msg.twist.twist.angular = {0.0, 0.0, 0.0};
  return msg;
}

CloudOut::CloudOut(std::string frame_id) : frame(std::move(frame_id)) {
  static char kNames[3][2] = {"x", "y", "z"};
  for (const auto& f : drone::xyz_fields())
    fields.push_back({kNames[fields.size()], f.offset, f.datatype, f.count});
}

const CloudMsg& CloudOut::set(std::span<const Eigen::Vector3f> points, double stamp_s) {
  data = drone::encode_cloud_data(points);
  msg.header.stamp = stamp(stamp_s);
  msg.header.frame_id = c_str(frame);
  msg.height = 1;
  msg.width = static_cast<std::uint32_t>(points.size());
  msg.fields = {static_cast<std::uint32_t>(fields.size()), static_cast<std::uint32_t>(fields.size()), fields.data(), false};
  msg.is_bigendian = false;
  msg.point_step = drone::kXyzPointStep;
  msg.row_step = drone::kXyzPointStep * msg.width;
  msg.data = {static_cast<std::uint32_t>(data.size()), static_cast<std::uint32_t>(data.size()), data.data(), false};
  msg.is_dense = true;
  return msg;
}

std::string_view frame_id(const CloudMsg& m) {
  return m.header.frame_id ? std::string_view(m.header.frame_id) : std::string_view();
}

CommandOut::CommandOut(std::string drone_id, std::string frame_id) : joint(std::move(drone_id)), frame(std::move(frame_id)) {}

const CommandMsg& CommandOut::set(const sim::DroneCommand& c, double stamp_s) {
  msg.header.stamp = stamp(stamp_s);
  msg.header.frame_id = c_str(frame);
  joint_ptr = c_str(joint);
  msg.joint_names = {1, 1, &joint_ptr, false};
  transform.translation = vec(c.p);
  const Eigen::Vector4d q = drone::yaw_quaternion(c.yaw_rad.value_or(0.0));
  transform.rotation = {q.x(), q.y(), q.z(), q.w()};
  velocity.linear = vec(c.v);
  acceleration.linear = vec(c.a);
  point.transforms = {1, 1, &transform, false};
  point.velocities = {1, 1, &velocity, false};
  point.accelerations = {1, 1, &acceleration, false};
  point.time_from_start = {0, 0};
  msg.points = {1, 1, &point, false};
  return msg;
}

}  // namespace flockxr::dds
