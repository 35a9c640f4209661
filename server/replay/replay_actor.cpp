#include "replay/replay_actor.hpp"

#include "protocol/codec.hpp"

#include <caf/actor_system.hpp>
#include <caf/stateful_actor.hpp>
#include <caf/typed_event_based_actor.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>

namespace flockxr::replay {
namespace {

/// (replay_tick): time to hand the playing viewers what is due.
using replay_tick_atom = caf::atom_constant<caf::atom("rtick")>;

/// The replay actor as it is spawned: a session's interface and its own timer.
using replay_impl = actors::session_actor::extend<caf::reacts_to<replay_tick_atom>>;

using Clock = std::chrono::steady_clock;

/// One viewer's own playback.
struct Viewer {
  actors::member_actor handle;
  double position_ns = 0.0;  ///< where it stands [ns since 1970]
  bool playing = true;
  double speed = 1.0;
  std::uint64_t map_version = 0;
  Clock::time_point last_status{};
};

struct ReplayState {
  ReplayConfig config;
  std::shared_ptr<ReplayTimeline> timeline;
  std::map<session::MemberId, Viewer> viewers;
  /// Viewers' ids start far above any recorded member's, so that no viewer takes a recorded
  /// ControlStatus or Members entry for its own.
  session::MemberId next_id = session::MemberId{1} << 40;
  Clock::time_point last_tick = Clock::now();
  bool ticking = false;
};

using replay_pointer = replay_impl::stateful_pointer<ReplayState>;

protocol::ReplayStatus status_of(ReplayState& s, const Viewer& v) {
  auto& t = *s.timeline;
  const auto at = static_cast<std::uint64_t>(v.position_ns);
  return {s.config.recording,
          static_cast<double>(t.start_ns()) * 1e-9,
          static_cast<double>(t.end_ns() - t.start_ns()) * 1e-9,
          (v.position_ns - static_cast<double>(t.start_ns())) * 1e-9,
          t.session_time_at(at),
          v.playing,
          v.speed};
}

void send_error(replay_pointer self, const actors::member_actor& to, protocol::ErrorCode code, std::string reason) {
  self->send(to, actors::deliver_atom::value, actors::WireFrame{protocol::encode_error({code, std::move(reason)})});
}

void send_status(replay_pointer self, ReplayState& s, Viewer& v) {
  self->send(v.handle, actors::deliver_atom::value, actors::WireFrame{protocol::encode_replay_status(status_of(s, v))});
  v.last_status = Clock::now();
}

/// Puts viewer `v` at `unix_ns`: the state there, then its status.
void seek(replay_pointer self, ReplayState& s, Viewer& v, double unix_ns) {
  const auto& t = *s.timeline;
  v.position_ns = std::clamp(unix_ns, static_cast<double>(t.start_ns()), static_cast<double>(t.end_ns()));
  auto frames = s.timeline->state_at(static_cast<std::uint64_t>(v.position_ns), v.map_version);
  if (!frames) return send_error(self, v.handle, protocol::ErrorCode::kInternal, "replay: " + frames.error().reason);
  for (auto& f : *frames) self->send(v.handle, actors::deliver_atom::value, actors::WireFrame{std::move(f)});
  send_status(self, s, v);
}

/// Arms the next tick unless one is pending; playback's clock starts now when it was idle.
void arm_tick(replay_pointer self, ReplayState& s, bool from_idle = true) {
  if (s.ticking) return;
  s.ticking = true;
  if (from_idle) s.last_tick = Clock::now();
  self->delayed_send(self, std::chrono::microseconds(static_cast<long>(s.config.tick_period_s * 1e6)), replay_tick_atom::value);
}

replay_impl::behavior_type replay_fn(replay_pointer self, ReplayConfig config, std::shared_ptr<ReplayTimeline> timeline) {
  auto state = &self->state;
  state->config = std::move(config);
  state->timeline = std::move(timeline);
  const auto refuse_in_replay = [=](session::MemberId id, const char* what) {
    if (const auto v = state->viewers.find(id); v != state->viewers.end())
      send_error(self, v->second.handle, protocol::ErrorCode::kUnauthorized,
                 std::string(what) + " refused: '" + state->config.name + "' is a replay; every viewer is a spectator");
  };
  return {
      [=](actors::join_atom, const actors::member_actor& member, const protocol::Hello& hello) -> caf::result<session::MemberId> {
        auto& s = *state;
        if (const auto understood = protocol::check_version(hello.protocol_version); !understood)
          return actors::make_error(actors::join_refusal::version_mismatch, understood.error().reason);
        const session::MemberId id = s.next_id++;
        self->send(member, actors::deliver_atom::value,
                   actors::WireFrame{protocol::encode_welcome({s.config.name, session::Role::kSpectator, id, 0.0})});
        auto& v = s.viewers[id];
        v.handle = member;
        seek(self, s, v, static_cast<double>(s.timeline->start_ns()));
        arm_tick(self, s);
        return id;
      },
      [=](actors::leave_atom, session::MemberId id) { state->viewers.erase(id); },
      [=](session::MemberId id, const protocol::ReplayControl& m) {
        auto& s = *state;
        const auto found = s.viewers.find(id);
        if (found == s.viewers.end()) return;
        auto& v = found->second;
        switch (m.action) {
          case protocol::ReplayAction::kPlay:
            if (v.position_ns >= static_cast<double>(s.timeline->end_ns())) seek(self, s, v, static_cast<double>(s.timeline->start_ns()));
            v.playing = true;
            arm_tick(self, s);
            break;
          case protocol::ReplayAction::kPause: v.playing = false; break;
          case protocol::ReplayAction::kSeek:
            seek(self, s, v, static_cast<double>(s.timeline->start_ns()) + m.position_s * 1e9);
            return;  // seek sent the status
          case protocol::ReplayAction::kSetSpeed: v.speed = m.speed; break;
        }
        send_status(self, s, v);
      },
      [=](replay_tick_atom) {
        auto& s = *state;
        s.ticking = false;
        const auto now = Clock::now();
        const double elapsed_ns = std::chrono::duration<double, std::nano>(now - s.last_tick).count();
        s.last_tick = now;
        const auto end = static_cast<double>(s.timeline->end_ns());
        bool any_playing = false;
        for (auto& [id, v] : s.viewers) {
          if (!v.playing) continue;
          const double next = std::min(end, v.position_ns + elapsed_ns * v.speed);
          auto frames = s.timeline->frames_between(static_cast<std::uint64_t>(v.position_ns), static_cast<std::uint64_t>(next),
                                                   v.map_version);
          v.position_ns = next;
          if (!frames) {
            v.playing = false;
            send_error(self, v.handle, protocol::ErrorCode::kInternal, "replay: " + frames.error().reason);
            send_status(self, s, v);
            continue;
          }
          for (auto& f : *frames) self->send(v.handle, actors::deliver_atom::value, actors::WireFrame{std::move(f.frame)});
          if (next >= end) {
            v.playing = false;  // the end: paused there
            send_status(self, s, v);
            continue;
          }
          any_playing = true;
          if (now - v.last_status >= std::chrono::duration<double>(s.config.status_period_s)) send_status(self, s, v);
        }
        if (any_playing) arm_tick(self, s, false);
      },
      [=](session::MemberId id, const protocol::TakeControl&) { refuse_in_replay(id, "take_control"); },
      [=](session::MemberId id, const protocol::UserTarget&) { refuse_in_replay(id, "user_target"); },
      [=](session::MemberId id, const protocol::FinalGoal&) { refuse_in_replay(id, "final_goal"); },
      [=](session::MemberId id, const protocol::DroneAction&) { refuse_in_replay(id, "drone_action"); },
      [=](session::MemberId, const protocol::MemberPose&) {},  // nobody to show it to
  };
}

}  // namespace

actors::session_actor spawn_replay(caf::actor_system& system, ReplayConfig config, std::shared_ptr<ReplayTimeline> timeline) {
  return system.spawn<caf::detached>(replay_fn, std::move(config), std::move(timeline));
}

}  // namespace flockxr::replay
