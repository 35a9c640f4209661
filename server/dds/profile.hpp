#pragma once

// A drone's link profile (the scenario's sim::DdsDroneLink) as the DDS layer applies it: DDS
// topic names and the frames its inbox checks. Shared by the server and flockxr-dronesim.

#include "drone/core/frames.hpp"
#include "sim/scenario/drone_link_profile.hpp"

#include <string>

namespace flockxr::dds {

/// The DDS topic of an absolute ROS 2 topic name, as rmw adds its prefix:
/// "/drone0/odom" -> "rt/drone0/odom".
std::string dds_topic(const std::string& ros_name);

/// The frames the server's inbox checks for this drone: odometry in link.odom_frame with
/// child link.body_frame (not for px4, whose frame codes are checked), clouds in the body or
/// in one of link.cloud_frames.
drone::FrameRules frame_rules(const sim::DdsDroneLink& link);

}  // namespace flockxr::dds
