#pragma once

#include "protocol/codec.hpp"

#include <string_view>

namespace flockxr::recording {

/// The MCAP topics of a recording (flatbuffers, schema flockxr.wire.Envelope unless said).
namespace topic {
inline constexpr std::string_view kTeamState = "/flockxr/team_state";
inline constexpr std::string_view kMapSnapshot = "/flockxr/map/snapshot";
inline constexpr std::string_view kMapDelta = "/flockxr/map/delta";
inline constexpr std::string_view kPlan = "/flockxr/plan";
inline constexpr std::string_view kControlStatus = "/flockxr/control_status";
inline constexpr std::string_view kMembers = "/flockxr/members";
inline constexpr std::string_view kGoal = "/flockxr/goal";
inline constexpr std::string_view kDroneReport = "/flockxr/drone_report";
/// Broadcast Error frames (the server stopping, ...).
inline constexpr std::string_view kNotice = "/flockxr/notice";
/// Members' commands, schema flockxr.wire.RecordedCommand.
inline constexpr std::string_view kCommands = "/flockxr/commands";
}  // namespace topic

/// The topic a broadcast frame of this kind goes to; empty for frames never broadcast
/// (welcome, pong, replay status).
std::string_view topic_of(protocol::ServerMessage kind);

/// Every flatbuffers topic of a recording, in the order their channels are made.
inline constexpr std::string_view kEnvelopeTopics[] = {topic::kTeamState, topic::kMapSnapshot, topic::kMapDelta,
                                                       topic::kPlan,      topic::kControlStatus, topic::kMembers,
                                                       topic::kGoal,      topic::kDroneReport, topic::kNotice};

}  // namespace flockxr::recording
