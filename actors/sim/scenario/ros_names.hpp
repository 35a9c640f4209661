#pragma once

// ROS 2's name rules, as rcl_validate_topic_name / rmw_validate_full_topic_name and
// rmw_validate_node_name apply them (and the design article's reserved "__"), for the names
// the drone link puts on the wire: drone ids, namespaces, topic names and frame ids.

#include "common/core/result.hpp"

#include <string>
#include <string_view>

namespace flockxr::sim {

/// Success when `token` is one part of a ROS 2 name (a drone id is one: it names the drone's
/// namespace /<id>), otherwise why not (kInvalidInput): not empty, only letters, digits and '_', not
/// starting with a digit, no "__", at most 64 characters (ours: the id is also in every
/// topic and frame name, which DDS caps at 256 with the "rt/" prefix).
Result<void> validate_ros_name_token(std::string_view token);

/// Success when `name` is an absolute ROS 2 topic name (rmw_validate_full_topic_name), otherwise why not:
/// starts with '/', does not end with one, no "//", every part a valid token as above (the
/// 64-character cap aside), at most 247 characters.
Result<void> validate_ros_topic_name(std::string_view name);

/// A namespace: "" (none) or an absolute topic name.
Result<void> validate_ros_namespace(std::string_view ns);

}  // namespace flockxr::sim
