#pragma once

// The one decoder of what the server sends (the C++ twin of webxr/src/protocol/wire.ts): every
// server frame, verified and read into the plain values of protocol/messages.hpp. For the
// headless client, the tests, replays and the analysis of recordings.

#include "common/core/result.hpp"
#include "map/core/voxel_key.hpp"
#include "protocol/messages.hpp"

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <variant>
#include <vector>

namespace flockxr::protocol {

/// static_occupancy: the whole map, on join.
struct OccupancySnapshot {
  std::uint64_t version = 0;          ///< the map's version
  double resolution_m = 0.0;          ///< voxel edge [m] (a float on the wire)
  std::vector<map::VoxelKey> voxels;  ///< every occupied voxel
};

/// What changed in the map between two versions.
struct OccupancyDelta {
  std::uint64_t from = 0;  ///< the version it applies to
  std::uint64_t to = 0;    ///< the version it makes
  double resolution_m = 0.0;  ///< voxel edge [m] (a float on the wire)
  std::vector<map::VoxelKey> added;
  std::vector<map::VoxelKey> removed;
};

/// The session's members and their latest poses.
struct Members {
  std::vector<MemberInfo> members;
};

/// Any frame the server sends, decoded. Vectors on the wire are floats: positions [m],
/// velocities [m/s] and forces [N] come back with float precision.
using ServerFrame = std::variant<Welcome, TeamState, OccupancySnapshot, OccupancyDelta, FinalGoal, PlanPath, ControlStatus,
                                 ProtocolError, Pong, Members, DroneReport, ReplayStatus>;

/// Verifies and decodes one server frame. Refused, with a reason a person can read: frames too
/// short for an envelope or without the FXR1 identifier, buffers the flatbuffers Verifier
/// rejects (truncated, corrupt), another protocol version, an envelope without a message or
/// whose union names a type and holds no table, client-only message types, and unknown roles.
/// Absent strings and vectors read as empty, absent vectors as zero, absent poses as absent
/// (as wire.ts reads them). Never throws, never reads outside `bytes`.
Result<ServerFrame> decode_server_frame(std::span<const std::uint8_t> bytes);

/// The schema's name of an error code ("Unauthorized"), or "code N" for one this build does
/// not know.
std::string error_code_name(ErrorCode code);

}  // namespace flockxr::protocol
