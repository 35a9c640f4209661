#include "recorded_command.hpp"

#include "flockxr_generated.h"

namespace flockxr::experiment {

namespace fb = flockxr::wire;

Result<std::optional<RecordedUserTarget>> decode_recorded_user_target(std::span<const std::uint8_t> bytes) {
  flatbuffers::Verifier verifier(bytes.data(), bytes.size());
  if (!verifier.VerifyBuffer<fb::RecordedCommand>(nullptr))
    return invalid_input("a recorded command the flatbuffers Verifier rejects (" + std::to_string(bytes.size()) + " bytes)");
  const auto* c = flatbuffers::GetRoot<fb::RecordedCommand>(bytes.data());
  const auto* envelope = c->command();
  if (!envelope) return invalid_input("a recorded command without its envelope");
  if (envelope->message_type() != fb::Message::UserTarget) return std::optional<RecordedUserTarget>{};
  const auto* target = envelope->message_as_UserTarget();
  if (!target || !target->position()) return invalid_input("a recorded user_target without its position");
  const auto* p = target->position();
  RecordedUserTarget out{c->member_id(), c->accepted(), Eigen::Vector3d(p->x(), p->y(), p->z())};
  if (!out.position.allFinite()) return invalid_input("a recorded user_target at a position that is not finite");
  return std::optional<RecordedUserTarget>{out};
}

}  // namespace flockxr::experiment
