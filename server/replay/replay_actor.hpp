#pragma once

#include "replay/replay_timeline.hpp"

#include "session/session_interface.hpp"

#include <caf/fwd.hpp>

#include <memory>
#include <string>

namespace flockxr::replay {

/// A replay's settings.
struct ReplayConfig {
  std::string name;            ///< the name viewers join (Hello.session)
  std::string recording;       ///< the file name shown on the timeline
  double tick_period_s = 0.02; ///< how often playing viewers get the frames due [s]
  double status_period_s = 0.25;  ///< ReplayStatus while playing [s]
};

/// Spawns the actor that serves one recording to viewers as a session (session_actor): a join
/// answers a member id, every viewer a spectator, whatever role it asked (a hello of another
/// protocol version is refused with join_refusal::version_mismatch); (leave, id); (id,
/// ReplayControl) plays, pauses, seeks and sets the speed of that viewer's own playback. A
/// viewer starts at the beginning, playing at 1x; a seek sends the state at that moment (the map
/// rebuilt, the last team state, plan, ...) and goes on from there. Commands that would change a
/// session (take_control, user_target, final_goal, drone_action) are refused with the reason.
/// Reads the file: spawned detached.
actors::session_actor spawn_replay(caf::actor_system& system, ReplayConfig config, std::shared_ptr<ReplayTimeline> timeline);

}  // namespace flockxr::replay
