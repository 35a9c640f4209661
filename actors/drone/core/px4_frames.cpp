#include "drone/core/px4_frames.hpp"

#include <cmath>
#include <limits>

namespace flockxr::drone::px4 {
namespace {

/// NED to ENU (and back: it is its own inverse), a rotation by pi about (1, 1, 0) / sqrt(2).
const Eigen::Quaterniond& q_enu_ned() {
  static const Eigen::Quaterniond q(Eigen::AngleAxisd(M_PI, Eigen::Vector3d(1.0, 1.0, 0.0).normalized()));
  return q;
}
/// FLU to FRD (and back), a rotation by pi about x.
const Eigen::Quaterniond& q_frd_flu() {
  static const Eigen::Quaterniond q(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()));
  return q;
}

}  // namespace

Eigen::Vector3d ned_to_enu(const Eigen::Vector3d& v) { return {v.y(), v.x(), -v.z()}; }
Eigen::Vector3d enu_to_ned(const Eigen::Vector3d& v) { return {v.y(), v.x(), -v.z()}; }

Eigen::Quaterniond ned_frd_to_enu_flu(const Eigen::Quaterniond& q_ned_frd) {
  return (q_enu_ned() * q_ned_frd * q_frd_flu()).normalized();
}
Eigen::Quaterniond enu_flu_to_ned_frd(const Eigen::Quaterniond& q_enu_flu) {
  return (q_enu_ned().conjugate() * q_enu_flu * q_frd_flu().conjugate()).normalized();
}

double ned_yaw_to_enu(double yaw_ned_rad) { return std::remainder(M_PI / 2.0 - yaw_ned_rad, 2.0 * M_PI); }
double enu_yaw_to_ned(double yaw_enu_rad) { return std::remainder(M_PI / 2.0 - yaw_enu_rad, 2.0 * M_PI); }

OdometryResult to_enu(const OdometryView& in, double stamp_s) {
  OdometryResult out;
  if (in.pose_frame != kPoseFrameNed && in.pose_frame != kPoseFrameFrd) return out;
  if (in.velocity_frame != kVelocityFrameNed && in.velocity_frame != kVelocityFrameFrd &&
      in.velocity_frame != kVelocityFrameBodyFrd)
    return out;
  if (!in.position.allFinite() || !in.q_wxyz.allFinite() || !in.velocity.allFinite()) {
    out.refusal = Refusal::kNonFinite;
    return out;
  }
  if (in.q_wxyz.norm() < 0.5) {  // a zero quaternion cannot be normalised: decode_odometry refuses it by its norm
    out.refusal = Refusal::kBadQuaternion;
    return out;
  }
  const Eigen::Quaterniond q_ned_frd(in.q_wxyz[0], in.q_wxyz[1], in.q_wxyz[2], in.q_wxyz[3]);
  const Eigen::Quaterniond q = ned_frd_to_enu_flu(q_ned_frd.normalized());
  drone::OdometryView o;
  o.stamp_s = stamp_s;
  o.position = ned_to_enu(in.position);
  // Keep the sample's norm so that the link's quaternion check still sees a corrupted one.
  const double norm = in.q_wxyz.norm();
  o.orientation_xyzw = Eigen::Vector4d(q.x(), q.y(), q.z(), q.w()) * norm;
  if (in.velocity_frame == kVelocityFrameBodyFrd) o.linear_body = q_frd_flu() * in.velocity;
  else o.linear_body = q.conjugate() * ned_to_enu(in.velocity);
  out.odometry = o;
  return out;
}

OdometryView from_state(const sim::DroneState& state) {
  const Eigen::Quaterniond q_enu_flu(Eigen::AngleAxisd(state.yaw_rad, Eigen::Vector3d::UnitZ()));
  const Eigen::Quaterniond q = enu_flu_to_ned_frd(q_enu_flu);
  OdometryView o;
  o.pose_frame = kPoseFrameNed;
  o.position = enu_to_ned(state.p);
  o.q_wxyz = {q.w(), q.x(), q.y(), q.z()};
  o.velocity_frame = kVelocityFrameNed;
  o.velocity = enu_to_ned(state.v);
  return o;
}

SetpointView to_setpoint(const sim::DroneCommand& c) {
  SetpointView s;
  s.position = enu_to_ned(c.p);
  s.velocity = enu_to_ned(c.v);
  s.acceleration = enu_to_ned(c.a);
  s.yaw_rad = c.yaw_rad ? enu_yaw_to_ned(*c.yaw_rad) : std::numeric_limits<double>::quiet_NaN();
  return s;
}

CommandResult from_setpoint(const SetpointView& s, const LinkLimits& limits) {
  CommandResult out;
  if (!s.position.allFinite() || !s.velocity.allFinite() || !s.acceleration.allFinite()) {
    out.refusal = Refusal::kNonFinite;
    return out;
  }
  if (s.position.cwiseAbs().maxCoeff() > limits.max_abs_position_m || s.velocity.norm() > limits.max_speed_mps) {
    out.refusal = Refusal::kOutOfRange;
    return out;
  }
  sim::DroneCommand c{ned_to_enu(s.position), ned_to_enu(s.velocity), ned_to_enu(s.acceleration), std::nullopt};
  if (std::isfinite(s.yaw_rad)) c.yaw_rad = ned_yaw_to_enu(s.yaw_rad);
  out.command = c;
  return out;
}

}  // namespace flockxr::drone::px4
