#pragma once

#include "common/frame_sink_interface.hpp"
#include "common/local_payloads.hpp"
#include "map/core/distance_field.hpp"

#include <caf/allowed_unsafe_message_type.hpp>
#include <caf/atom.hpp>
#include <caf/replies_to.hpp>
#include <caf/typed_actor.hpp>

#include <memory>
#include <vector>

namespace flockxr::actors {

/// A distance-field window of the map (local: common/local_payloads.hpp).
using Field = std::shared_ptr<const map::DistanceField>;
/// Occupied voxel centres near a point [m] (local).
using Voxels = std::shared_ptr<const std::vector<Eigen::Vector3d>>;

/// (cloud, Cloud, Isometry3d): a depth cloud in the body frame [m] and the body's pose in I.
using cloud_atom = caf::atom_constant<caf::atom("cloud")>;
/// (window, lo, hi, unknown_free) -> Field: the distance field of the box [lo, hi] [m]; unknown
/// space counts as free when unknown_free, else as occupied.
using window_atom = caf::atom_constant<caf::atom("window")>;
/// (voxels, center, radius [m]) -> Voxels: the occupied voxel centres within radius of center.
using voxels_atom = caf::atom_constant<caf::atom("voxels")>;
/// (snapshot) -> WireFrame: the whole map as an OccupancySnapshot frame (for a joining member).
using snapshot_atom = caf::atom_constant<caf::atom("snapshot")>;

/// The map: the team's fused occupancy map. Drones insert clouds; the planner asks for windows,
/// the team for voxels near it; subscribers (subscribe_atom) get its changes as delta frames.
using map_actor = caf::typed_actor<
    caf::reacts_to<cloud_atom, Cloud, Eigen::Isometry3d>,
    caf::replies_to<window_atom, Eigen::Vector3d, Eigen::Vector3d, bool>::with<Field>,
    caf::replies_to<voxels_atom, Eigen::Vector3d, double>::with<Voxels>,
    caf::reacts_to<subscribe_atom, frame_sink_actor>,
    caf::replies_to<snapshot_atom>::with<WireFrame>>;

}  // namespace flockxr::actors

CAF_ALLOW_UNSAFE_MESSAGE_TYPE(flockxr::actors::Field)
CAF_ALLOW_UNSAFE_MESSAGE_TYPE(flockxr::actors::Voxels)
