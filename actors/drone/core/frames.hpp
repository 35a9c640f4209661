#pragma once

// The frames one drone reports in, as the link checks them: the frame ids its odometry must
// carry and the frames its clouds may arrive in, each with its static transform to the body.
// A pure core.

#include <Eigen/Geometry>

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace flockxr::drone {

struct FrameRules {
  /// header.frame_id and child_frame_id odometry must carry; "" skips that check (PX4's
  /// odometry has no frame ids: its frame codes are checked instead).
  std::string odom_frame;
  std::string odom_child_frame;
  /// The body frame: clouds in it are taken as they are. "" takes a cloud in any frame as in
  /// the body (no check).
  std::string body_frame;
  struct CloudFrame {
    std::string frame_id;
    Eigen::Isometry3f to_body = Eigen::Isometry3f::Identity();  ///< p_body = to_body * p_frame [m]
  };
  std::vector<CloudFrame> cloud_frames;  ///< other frames clouds may arrive in

  /// The transform of a cloud in `frame_id` into the body; none when the frame is unknown.
  std::optional<Eigen::Isometry3f> cloud_to_body(std::string_view frame_id) const;
  /// True when odometry with these frame ids is in the expected frames.
  bool odometry_frames_match(std::string_view frame_id, std::string_view child_frame_id) const;
};

/// Moves `points` [m] by `transform` in place.
void transform_points(std::span<Eigen::Vector3f> points, const Eigen::Isometry3f& transform);

}  // namespace flockxr::drone
