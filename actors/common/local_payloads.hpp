#pragma once

// Message elements that stay within one process. A session lives on one node with its team,
// drones, map and planner (issue 18 moves only the members' edges to other nodes), so what
// those actors exchange never crosses a process boundary: bulky payloads travel as
// shared_ptr<const T> (a message never copies a cloud, a distance field or a plan), small ones
// as the cores' own types. CAF_ALLOW_UNSAFE_MESSAGE_TYPE: never serialized, never registered.
// Each interface header declares the local types only it uses; the shared ones are here.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <caf/allowed_unsafe_message_type.hpp>

#include <memory>
#include <vector>

namespace flockxr::actors {

/// A drone's point cloud in its body frame [m] (drone -> map).
using Cloud = std::shared_ptr<const std::vector<Eigen::Vector3f>>;

}  // namespace flockxr::actors

/// A point or a goal [m] in the inertial frame I (team, map queries).
CAF_ALLOW_UNSAFE_MESSAGE_TYPE(Eigen::Vector3d)
/// A body pose in frame I [m, rad] (a cloud's sensor pose).
CAF_ALLOW_UNSAFE_MESSAGE_TYPE(Eigen::Isometry3d)
CAF_ALLOW_UNSAFE_MESSAGE_TYPE(flockxr::actors::Cloud)
