#include "session/join_refusal.hpp"

#include <caf/message.hpp>

namespace flockxr::actors {

const char* to_string(join_refusal refusal) {
  switch (refusal) {
    case join_refusal::version_mismatch: return "version_mismatch";
    case join_refusal::no_such_session: return "no_such_session";
    case join_refusal::unauthorized: return "unauthorized";
  }
  return "unknown join refusal";
}

protocol::ErrorCode error_code_of(join_refusal refusal) {
  return refusal == join_refusal::version_mismatch ? protocol::ErrorCode::kVersionMismatch
                                                   : protocol::ErrorCode::kUnauthorized;
}

std::optional<JoinRefused> join_refused(const caf::error& error) {
  if (!error || error.category() != kJoinRefusalCategory) return std::nullopt;
  JoinRefused out{static_cast<join_refusal>(error.code()), {}};
  const auto& context = error.context();
  if (context.size() == 1 && context.match_element<std::string>(0)) out.reason = context.get_as<std::string>(0);
  return out;
}

}  // namespace flockxr::actors
