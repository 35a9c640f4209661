#pragma once

#include "replay/replay_timeline.hpp"

#include <caf/all.hpp>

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

/// Serves one recording to viewers with the session's protocol (actors/common/messages.hpp):
/// (join, member, Hello) answers a member id, every viewer a spectator, whatever role it asked;
/// (leave, id); (replay, id, ReplayControl) plays, pauses, seeks and sets the speed of that
/// viewer's own playback. A viewer starts at the beginning, playing at 1x; a seek sends the
/// state at that moment (the map rebuilt, the last team state, plan, ...) and goes on from
/// there. Commands that would change a session (take_control, user_target, final_goal,
/// drone_action) are refused with the reason. Reads the file: spawn it detached.
caf::behavior replay_actor(caf::event_based_actor* self, ReplayConfig config, std::shared_ptr<ReplayTimeline> timeline);

}  // namespace flockxr::replay
