#include "dds/profile.hpp"

namespace flockxr::dds {

std::string dds_topic(const std::string& ros_name) { return "rt" + ros_name; }

drone::FrameRules frame_rules(const sim::DdsDroneLink& link) {
  drone::FrameRules r;
  if (link.profile != sim::LinkProfile::kPx4) {
    r.odom_frame = link.odom_frame;
    r.odom_child_frame = link.body_frame;
  }
  r.body_frame = link.body_frame;
  for (const auto& f : link.cloud_frames) r.cloud_frames.push_back({f.frame_id, f.to_body.cast<float>()});
  return r;
}

}  // namespace flockxr::dds
