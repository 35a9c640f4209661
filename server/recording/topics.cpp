#include "recording/topics.hpp"

namespace flockxr::recording {

std::string_view topic_of(protocol::ServerMessage kind) {
  using protocol::ServerMessage;
  switch (kind) {
    case ServerMessage::kTeamState: return topic::kTeamState;
    case ServerMessage::kSnapshot: return topic::kMapSnapshot;
    case ServerMessage::kDelta: return topic::kMapDelta;
    case ServerMessage::kPlan: return topic::kPlan;
    case ServerMessage::kControlStatus: return topic::kControlStatus;
    case ServerMessage::kMembers: return topic::kMembers;
    case ServerMessage::kFinalGoal: return topic::kGoal;
    case ServerMessage::kDroneReport: return topic::kDroneReport;
    case ServerMessage::kError: return topic::kNotice;
    default: return {};
  }
}

}  // namespace flockxr::recording
