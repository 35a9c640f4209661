#pragma once

// The official .msg texts (ROS 2 interface definitions) of the drone link's messages and their
// dependencies, exactly as their packages install them; ros2_definitions.hpp composes them
// into rosbag2's schemas.

#include <optional>
#include <span>
#include <string_view>

namespace flockxr::dds {

/// The .msg file of `type` in the "pkg/Type" form .msg files refer to each other by
/// ("geometry_msgs/Pose"); none for a type the link does not use.
std::optional<std::string_view> msg_text(std::string_view type);

/// Every type msg_text() knows, sorted ("builtin_interfaces/Duration", ...).
std::span<const std::string_view> msg_types();

}  // namespace flockxr::dds
