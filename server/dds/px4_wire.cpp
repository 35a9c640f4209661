#include "dds/px4_wire.hpp"

#include <cmath>

namespace flockxr::dds::px4 {
namespace {

Eigen::Vector3d vec(const float (&v)[3]) { return {v[0], v[1], v[2]}; }
void put(float (&out)[3], const Eigen::Vector3d& v) {
  for (int i = 0; i < 3; ++i) out[i] = static_cast<float>(v[i]);
}

}  // namespace

std::uint64_t micros(double seconds) { return seconds > 0.0 ? static_cast<std::uint64_t>(std::llround(seconds * 1e6)) : 0; }

drone::px4::OdometryView view(const OdometryMsg& m) {
  drone::px4::OdometryView o;
  o.pose_frame = m.pose_frame;
  o.position = vec(m.position);
  o.q_wxyz = {m.q[0], m.q[1], m.q[2], m.q[3]};
  o.velocity_frame = m.velocity_frame;
  o.velocity = vec(m.velocity);
  return o;
}

OdometryMsg message(const drone::px4::OdometryView& o, double stamp_s) {
  OdometryMsg m{};
  m.timestamp = m.timestamp_sample = micros(stamp_s);
  m.pose_frame = o.pose_frame;
  put(m.position, o.position);
  for (int i = 0; i < 4; ++i) m.q[i] = static_cast<float>(o.q_wxyz[i]);
  m.velocity_frame = o.velocity_frame;
  put(m.velocity, o.velocity);
  for (float& w : m.angular_velocity) w = 0.0f;
  m.quality = 100;
  return m;
}

drone::px4::SetpointView view(const SetpointMsg& m) {
  return {vec(m.position), vec(m.velocity), vec(m.acceleration), m.yaw};
}

SetpointMsg message(const drone::px4::SetpointView& s, double stamp_s) {
  SetpointMsg m{};
  m.timestamp = micros(stamp_s);
  put(m.position, s.position);
  put(m.velocity, s.velocity);
  put(m.acceleration, s.acceleration);
  for (float& j : m.jerk) j = NAN;
  m.yaw = static_cast<float>(s.yaw_rad);
  m.yawspeed = NAN;
  return m;
}

OffboardModeMsg offboard_heartbeat(double stamp_s) {
  OffboardModeMsg m{};
  m.timestamp = micros(stamp_s);
  m.position = m.velocity = m.acceleration = true;
  return m;
}

VehicleCommandMsg vehicle_command(std::uint32_t command, float param1, float param2, std::uint8_t target_system,
                                  double stamp_s) {
  VehicleCommandMsg m{};
  m.timestamp = micros(stamp_s);
  m.command = command;
  m.param1 = param1;
  m.param2 = param2;
  m.target_system = target_system;
  m.target_component = 1;
  m.source_system = 255;
  m.source_component = 1;
  m.from_external = true;
  return m;
}

}  // namespace flockxr::dds::px4
