#pragma once

#include "protocol/messages.hpp"

#include <cstddef>
#include <cstdint>
#include <span>

namespace flockxr::protocol {

/// Limits applied to every client frame before anything else reads it.
struct DecodeLimits {
  std::size_t max_frame_bytes = 64 * 1024;  ///< larger frames are refused (kOversized)
  std::size_t max_string_bytes = 256;       ///< session, token and name
  double max_abs_coordinate_m = 1000.0;     ///< positions and velocities beyond are kInvalidValue
};

/// Verifies (flatbuffers Verifier: size, identifier, depth, tables) and decodes one client
/// frame. Refuses, with the reason: oversized frames, corrupt or truncated buffers, another
/// protocol version, message types clients may not send, non-finite or absurd numbers,
/// unknown enum values and over-long strings.
DecodedFrame decode_client_frame(std::span<const std::uint8_t> bytes, const DecodeLimits& limits = {});

/// Which server message a frame holds (for send priorities), from its envelope.
enum class ServerMessage {
  kWelcome, kTeamState, kSnapshot, kDelta, kFinalGoal, kPlan, kControlStatus, kError, kPong, kMembers, kDroneReport,
  kReplayStatus, kOther
};
ServerMessage server_message_of(const Frame& frame);

// Server -> client encoders: each returns one frame, ready to share.
Frame encode_welcome(const Welcome& message);
Frame encode_team_state(const TeamState& message);
Frame encode_snapshot(std::uint64_t version, double resolution_m, const std::vector<map::VoxelKey>& voxels);
Frame encode_delta(const map::MapDelta& delta, double resolution_m);
Frame encode_plan(const PlanPath& message);
Frame encode_control_status(const ControlStatus& message);
Frame encode_final_goal(const FinalGoal& message);
Frame encode_error(const ProtocolError& error);
Frame encode_pong(const Pong& message);
Frame encode_members(const std::vector<MemberInfo>& members);
Frame encode_drone_report(const DroneReport& report);
Frame encode_replay_status(const ReplayStatus& status);

/// A recorded command: a RecordedCommand table as the buffer's root (no envelope, no file
/// identifier), the schema name flockxr.wire.RecordedCommand in a recording.
std::vector<std::uint8_t> encode_recorded_command(const RecordedCommand& command);

// Client -> server encoders, for the headless client and the tests.
Frame encode_client(const ClientMessage& message);

}  // namespace flockxr::protocol
