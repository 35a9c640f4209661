#pragma once

// ROS 2's name rules, as rcl_validate_topic_name / rmw_validate_full_topic_name and
// rmw_validate_node_name apply them (and the design article's reserved "__"), for the names
// the drone link puts on the wire: drone ids, namespaces, topic names and frame ids.

#include <optional>
#include <string>
#include <string_view>

namespace flockxr::sim {

/// Why `token` is not one part of a ROS 2 name (a drone id is one: it names the drone's
/// namespace /<id>), or none when it is: not empty, only letters, digits and '_', not
/// starting with a digit, no "__", at most 64 characters (ours: the id is also in every
/// topic and frame name, which DDS caps at 256 with the "rt/" prefix).
std::optional<std::string> ros_name_token_error(std::string_view token);

/// Why `name` is not an absolute ROS 2 topic name (rmw_validate_full_topic_name), or none:
/// starts with '/', does not end with one, no "//", every part a valid token as above (the
/// 64-character cap aside), at most 247 characters.
std::optional<std::string> ros_topic_name_error(std::string_view name);

/// A namespace: "" (none) or an absolute topic name.
std::optional<std::string> ros_namespace_error(std::string_view ns);

}  // namespace flockxr::sim
