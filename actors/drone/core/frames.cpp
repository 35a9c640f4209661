#include "drone/core/frames.hpp"

namespace flockxr::drone {

std::optional<Eigen::Isometry3f> FrameRules::cloud_to_body(std::string_view frame_id) const {
  if (body_frame.empty() || frame_id == body_frame) return Eigen::Isometry3f::Identity();
  for (const auto& f : cloud_frames)
    if (frame_id == f.frame_id) return f.to_body;
  return std::nullopt;
}

bool FrameRules::odometry_frames_match(std::string_view frame_id, std::string_view child_frame_id) const {
  return (odom_frame.empty() || frame_id == odom_frame) && (odom_child_frame.empty() || child_frame_id == odom_child_frame);
}

void transform_points(std::span<Eigen::Vector3f> points, const Eigen::Isometry3f& transform) {
  if (transform.matrix().isIdentity(0.0f)) return;
  for (auto& p : points) p = transform * p;
}

}  // namespace flockxr::drone
