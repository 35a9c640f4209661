#pragma once

#include <caf/actor_system_config.hpp>

namespace flockxr::actors {

/// Announces every message type that may cross a process boundary (the members' messages to
/// their session and its frames to them: session/session_interface.hpp), the actor handles
/// they carry, and the join_refusal error category with its renderer. Every actor system of
/// FlockXR calls it (the server, the tests' fixtures, the benchmarks).
void add_message_types(caf::actor_system_config& config);

/// An actor_system_config with FlockXR's message types announced.
class ActorSystemConfig : public caf::actor_system_config {
 public:
  ActorSystemConfig() { ::flockxr::actors::add_message_types(*this); }
};

}  // namespace flockxr::actors
