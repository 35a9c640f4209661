#include "drone/core/drone_inbox.hpp"

#include <cmath>

namespace flockxr::drone {
namespace {
constexpr std::size_t kPoseHistory = 64;  // > 1 s of odometry at 50 Hz
}

std::uint64_t LinkCounters::refused_total() const {
  std::uint64_t n = 0;
  for (auto r : refused) n += r;
  return n;
}

LinkCounters& LinkCounters::operator+=(const LinkCounters& o) {
  odometry += o.odometry;
  clouds += o.clouds;
  commands += o.commands;
  dropped_points += o.dropped_points;
  for (std::size_t i = 0; i < refused.size(); ++i) refused[i] += o.refused[i];
  return *this;
}

DroneInbox::DroneInbox(const LinkLimits& limits, FrameRules frames) : limits_(limits), frames_(std::move(frames)) {}

void DroneInbox::refuse(Refusal r) {
  ++counters_.refused[static_cast<std::size_t>(r)];
  last_refusal_ = r;
}

std::optional<DroneInbox::Odometry> DroneInbox::on_odometry(const OdometryView& odom, double now_steady_s,
                                                            double now_wall_s) {
  if (!frames_.odometry_frames_match(odom.frame_id, odom.child_frame_id)) {
    refuse(Refusal::kUnknownFrame);
    return std::nullopt;
  }
  const auto decoded = decode_odometry(odom, limits_);
  if (!decoded.state) {
    refuse(decoded.refusal);
    return std::nullopt;
  }
  ++counters_.odometry;
  Odometry out;
  out.state = *decoded.state;
  out.stamp_steady_s = to_steady_clock(odom.stamp_s, now_wall_s, now_steady_s);
  out.presence = !seen_ ? Presence::kJoined : lost_ ? Presence::kRejoined : Presence::kUnchanged;
  seen_ = true;
  lost_ = false;
  last_odom_steady_s_ = now_steady_s;
  if (!poses_.empty() && odom.stamp_s < poses_.back().stamp_s) poses_.clear();  // the drone restarted its clock
  poses_.push_back({odom.stamp_s, decoded.pose});
  if (poses_.size() > kPoseHistory) poses_.pop_front();
  return out;
}

std::optional<DroneInbox::Cloud> DroneInbox::on_cloud(const PointCloudView& cloud, double stamp_s,
                                                      std::string_view frame_id) {
  const auto to_body = frames_.cloud_to_body(frame_id);
  if (!to_body) {
    refuse(Refusal::kUnknownFrame);
    return std::nullopt;
  }
  auto decoded = decode_cloud(cloud, limits_);
  if (!decoded.points) {
    refuse(decoded.refusal);
    return std::nullopt;
  }
  const StampedPose* nearest = nullptr;
  for (const auto& p : poses_)
    if (!nearest || std::abs(p.stamp_s - stamp_s) < std::abs(nearest->stamp_s - stamp_s)) nearest = &p;
  if (!nearest || !std::isfinite(stamp_s) || std::abs(nearest->stamp_s - stamp_s) > limits_.max_pose_gap_s) {
    refuse(Refusal::kNoPose);
    return std::nullopt;
  }
  ++counters_.clouds;
  counters_.dropped_points += decoded.dropped_non_finite;
  transform_points(*decoded.points, *to_body);
  return Cloud{std::move(*decoded.points), nearest->pose};
}

Presence DroneInbox::check(double now_steady_s) {
  if (!seen_ || lost_ || now_steady_s - last_odom_steady_s_ <= limits_.lost_after_s) return Presence::kUnchanged;
  lost_ = true;
  poses_.clear();
  return Presence::kLost;
}

}  // namespace flockxr::drone
