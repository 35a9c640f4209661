#include "session/session_actor.hpp"

#include "protocol/codec.hpp"
#include "session/core/admission.hpp"
#include "session/core/display_name.hpp"

#include <caf/actor_system.hpp>
#include <caf/stateful_actor.hpp>
#include <caf/typed_event_based_actor.hpp>

#include <chrono>
#include <cmath>
#include <memory>

namespace flockxr::actors {
namespace {

/// (lease_due, at [s]): a lease deadline (staleness or a takeover timeout) may be reached.
using lease_due_atom = caf::atom_constant<caf::atom("leasedue")>;
/// (observer_snapshot): time for the observer's next map snapshot.
using observer_snapshot_atom = caf::atom_constant<caf::atom("obsnap")>;
/// (members_due): time for the Members frame that member changes scheduled.
using members_due_atom = caf::atom_constant<caf::atom("membersdue")>;
/// (status_due): time for the periodic ControlStatus broadcast.
using status_due_atom = caf::atom_constant<caf::atom("statusdue")>;

/// The session actor as it is spawned: its interface and its own timers.
using session_impl = live_session_actor::extend<caf::reacts_to<lease_due_atom, double>, caf::reacts_to<observer_snapshot_atom>,
                                                caf::reacts_to<members_due_atom>, caf::reacts_to<status_due_atom>>;

struct Member {
  member_actor handle;
  session::Role role;
  std::string name;
  protocol::MemberPose pose;
  /// Until its map snapshot arrives a member gets no deltas: the snapshot holds them.
  bool awaiting_snapshot = false;
};

struct SessionState {
  SessionConfig config;
  team_actor team;
  map_actor map;  ///< may be invalid: no map snapshots
  session::ControlLease lease;
  std::map<session::MemberId, Member> members;
  session::MemberId next_id = 1;
  std::chrono::steady_clock::time_point start;
  /// The goal frame a joining member gets (the last one set, or the configured one).
  protocol::Frame goal;
  /// Members changed since the last Members frame, and whether one is already scheduled.
  bool members_dirty = false;
  bool members_scheduled = false;
  /// The deadline [s] the earliest pending lease timer was armed for; none: no timer pending.
  std::optional<double> lease_timer_at_s;
};

using session_pointer = session_impl::stateful_pointer<SessionState>;

double seconds_since(session_pointer self, const SessionState& s) {
  return std::chrono::duration<double>(self->clock().now() - s.start).count();
}

void send_error(session_pointer self, const member_actor& to, protocol::ErrorCode code, std::string reason) {
  self->send(to, deliver_atom::value, WireFrame{protocol::encode_error({code, std::move(reason)})});
}

void broadcast(session_pointer self, const SessionState& s, const protocol::Frame& frame) {
  if (s.config.observer) s.config.observer->broadcast(frame);
  const bool delta = protocol::server_message_of(frame) == protocol::ServerMessage::kDelta;
  for (const auto& [id, m] : s.members)
    if (!(delta && m.awaiting_snapshot)) self->send(m.handle, deliver_atom::value, WireFrame{frame});
}

void broadcast_status(session_pointer self, const SessionState& s) {
  const auto status = s.lease.status();
  std::string holder_name;
  if (status.holder)
    if (const auto it = s.members.find(*status.holder); it != s.members.end()) holder_name = it->second.name;
  broadcast(self, s, protocol::encode_control_status({status, holder_name}));
}

/// Marks the member list changed; one Members frame goes out within members_period_s.
void members_changed(session_pointer self, SessionState& s) {
  s.members_dirty = true;
  if (s.members_scheduled) return;
  s.members_scheduled = true;
  self->delayed_send(self, std::chrono::milliseconds(static_cast<long>(s.config.members_period_s * 1000.0)), members_due_atom::value);
}

void broadcast_members(session_pointer self, SessionState& s) {
  std::vector<protocol::MemberInfo> list;
  list.reserve(s.members.size());
  for (const auto& [id, m] : s.members) list.push_back({id, m.name, m.role, m.pose});
  broadcast(self, s, protocol::encode_members(list));
  s.members_dirty = false;
}

/// Arms a timer for the lease's next deadline unless one fires at or before it already.
void arm_lease_timer(session_pointer self, SessionState& s) {
  const auto due = s.lease.next_deadline_s();
  if (!due || (s.lease_timer_at_s && *s.lease_timer_at_s <= *due)) return;
  s.lease_timer_at_s = *due;
  // At least 1 us: a deadline that the clock's rounding leaves a hair ahead is checked again
  // just after, never in a loop at the same instant.
  const double delay_us = std::max(1.0, std::ceil((*due - seconds_since(self, s)) * 1e6));
  self->delayed_send(self, std::chrono::microseconds(static_cast<long long>(delay_us)), lease_due_atom::value, *due);
}

/// After the lease changed: a team whose holder is gone (freed, or handed to a member who has
/// not commanded yet) holds position; every member sees the new status; the timer follows
/// the new deadlines.
void lease_changed(session_pointer self, SessionState& s, const session::LeaseStatus& before) {
  const auto after = s.lease.status();
  if (after.holder != before.holder || after.epoch != before.epoch || after.takeover_requester != before.takeover_requester) {
    if (before.holder && after.holder != before.holder) self->send(s.team, hold_atom::value);
    broadcast_status(self, s);
  }
  arm_lease_timer(self, s);
}

/// "10 s", "4.5 s": a duration [s] for a person, to 0.1 s.
std::string seconds_text(double s) {
  const double tenths = std::round(s * 10.0);
  const auto whole = static_cast<long long>(tenths / 10.0);
  const auto tenth = static_cast<long long>(tenths) % 10;
  return std::to_string(whole) + (tenth != 0 ? "." + std::to_string(tenth) : std::string()) + " s";
}

/// Applies the lease deadlines reached now; a requester whose request lapsed is told.
void apply_lease_deadlines(session_pointer self, SessionState& s) {
  const auto before = s.lease.status();
  const auto expiry = s.lease.expire(seconds_since(self, s));
  if (expiry.request_timed_out)
    if (const auto it = s.members.find(*expiry.request_timed_out); it != s.members.end())
      send_error(self, it->second.handle, protocol::ErrorCode::kTakeoverTimedOut,
                 "the holder did not answer the takeover request within " + seconds_text(s.config.takeover_timeout_s));
  lease_changed(self, s, before);
}

/// The name member `id` shows: `wanted` cleaned of control characters and bounded, or
/// "member <id>" when nothing is left, made unique among the session's other members.
std::string display_name(const SessionState& s, session::MemberId id, const std::string& wanted) {
  std::string name = session::clean_name(wanted);
  if (name.empty()) name = "member " + std::to_string(id);
  std::vector<std::string> taken;
  taken.reserve(s.members.size());
  for (const auto& [other, m] : s.members)
    if (other != id) taken.push_back(m.name);
  return session::unique_name(name, taken);
}

/// Empty when `p` lies inside the session's geofence, otherwise the reason.
std::string outside_fence(const SessionConfig& c, const Eigen::Vector3d& p, const char* what) {
  if (!c.geofence) return {};
  const auto& [lo, hi] = *c.geofence;
  if ((p.array() >= lo.array()).all() && (p.array() <= hi.array()).all()) return {};
  return std::string(what) + " is outside the session's geofence";
}

protocol::ErrorCode code_of(session::LeaseError e) {
  switch (e) {
    case session::LeaseError::kStaleEpoch: return protocol::ErrorCode::kStaleEpoch;
    case session::LeaseError::kSpectator:
    case session::LeaseError::kNotAdmin: return protocol::ErrorCode::kUnauthorized;
    default: return protocol::ErrorCode::kNotHolder;
  }
}

std::chrono::milliseconds period(const SessionConfig& c) {
  return std::chrono::milliseconds(static_cast<long>(c.status_period_s * 1000.0));
}

/// Empty when member `id` may command the team with `epoch` and the position lies inside the
/// geofence; otherwise the member gets an Error frame naming the cause, which is returned.
std::string refuse_command(session_pointer self, const SessionState& s, session::MemberId id, std::uint64_t epoch,
                           const Eigen::Vector3d& position, const char* what) {
  const auto member = s.members.find(id);
  if (member == s.members.end()) return "not a member";
  const auto check = s.lease.check_command(id, epoch, seconds_since(self, s));
  if (!check.ok()) {
    std::string why = std::string(what) + " refused: " + session::to_string(check.error);
    send_error(self, member->second.handle, code_of(check.error), why);
    return why;
  }
  if (auto why = outside_fence(s.config, position, what); !why.empty()) {
    send_error(self, member->second.handle, protocol::ErrorCode::kOutOfGeofence, why);
    return why;
  }
  return {};
}

/// Tells the observer (if any) of member `id`'s command and what became of it (`refusal`
/// empty: carried out).
void observe_command(const SessionState& s, session::MemberId id, protocol::ClientMessage command, std::string refusal) {
  if (!s.config.observer) return;
  const auto member = s.members.find(id);
  if (member == s.members.end()) return;
  const bool accepted = refusal.empty();
  s.config.observer->command(
      {id, member->second.role, member->second.name, accepted, std::move(refusal), std::move(command)});
}

/// The next map snapshot for the observer.
void arm_observer_snapshot(session_pointer self, const SessionState& s) {
  const auto period = std::chrono::milliseconds(static_cast<long>(s.config.observer_snapshot_period_s * 1000.0));
  self->delayed_send(self, period, observer_snapshot_atom::value);
}

session_impl::behavior_type session_fn(session_pointer self, SessionConfig config, team_actor team, map_actor map) {
  auto& st = self->state;
  st.config = std::move(config);
  st.team = std::move(team);
  st.map = std::move(map);
  st.lease = session::ControlLease(st.config.lease_stale_after_s, st.config.takeover_timeout_s);
  st.start = self->clock().now();
  if (st.config.goal) st.goal = protocol::encode_final_goal({0, *st.config.goal});
  if (st.config.status_period_s > 0.0) self->delayed_send(self, period(st.config), status_due_atom::value);
  if (st.config.observer && st.map) self->send(self, observer_snapshot_atom::value);

  return {
      [self](join_atom, const member_actor& member, const protocol::Hello& hello) -> caf::result<session::MemberId> {
        auto& s = self->state;
        if (const auto understood = protocol::check_version(hello.protocol_version); !understood)
          return make_error(join_refusal::version_mismatch, understood.error().reason);
        if (hello.session != s.config.name)
          return make_error(join_refusal::no_such_session, "no session named '" + hello.session + "'");
        if (const auto admitted = session::admit_join({s.config.tokens, s.config.open_roles}, hello.role, hello.token); !admitted)
          return make_error(join_refusal::unauthorized, admitted.error().reason);
        const session::MemberId id = s.next_id++;
        s.members[id] = Member{member, hello.role, display_name(s, id, hello.name), {}, static_cast<bool>(s.map)};
        self->send(member, deliver_atom::value,
                   WireFrame{protocol::encode_welcome({s.config.name, hello.role, id, seconds_since(self, s)})});
        if (s.goal) self->send(member, deliver_atom::value, WireFrame{s.goal});
        members_changed(self, s);
        // The map sends its deltas and this answer in order: deltas before it are in the snapshot.
        if (s.map)
          self->request(s.map, caf::infinite, snapshot_atom::value).then([self, id, member](const WireFrame& snapshot) {
            const auto joined = self->state.members.find(id);
            if (joined == self->state.members.end()) return;
            joined->second.awaiting_snapshot = false;
            self->send(member, deliver_atom::value, snapshot);
          });
        broadcast_status(self, s);
        return id;
      },
      [self](leave_atom, session::MemberId id) {
        auto& s = self->state;
        apply_lease_deadlines(self, s);
        const auto before = s.lease.status();
        s.lease.disconnect(id, seconds_since(self, s));
        if (s.members.erase(id) > 0) members_changed(self, s);
        lease_changed(self, s, before);
      },
      [self](session::MemberId id, const protocol::TakeControl& m) {
        auto& s = self->state;
        const auto member = s.members.find(id);
        if (member == s.members.end()) return;
        apply_lease_deadlines(self, s);  // a lapsed request is told before anything else happens
        const double now = seconds_since(self, s);
        const session::Role role = member->second.role;
        const auto before = s.lease.status();
        session::LeaseResult r;
        switch (m.action) {
          case protocol::ControlAction::kAcquire: r = s.lease.acquire(id, role, now); break;
          case protocol::ControlAction::kKeepAlive: r = s.lease.keep_alive(id, m.epoch, now); break;
          case protocol::ControlAction::kRelease: r = s.lease.release(id, m.epoch, now); break;
          case protocol::ControlAction::kRequestTakeover: r = s.lease.request_takeover(id, role, now); break;
          case protocol::ControlAction::kGrantTakeover: r = s.lease.grant_takeover(id, m.epoch, m.target_member, now); break;
          case protocol::ControlAction::kDenyTakeover: r = s.lease.deny_takeover(id, m.epoch); break;
          case protocol::ControlAction::kForceTake: r = s.lease.force_take(id, role, now); break;
        }
        if (!r.ok()) send_error(self, member->second.handle, code_of(r.error), session::to_string(r.error));
        observe_command(s, id, m, r.ok() ? std::string() : std::string(session::to_string(r.error)));
        lease_changed(self, s, before);
      },
      [self](session::MemberId id, const protocol::UserTarget& m) {
        auto& s = self->state;
        auto refusal = refuse_command(self, s, id, m.epoch, m.position, "user_target");
        if (refusal.empty()) self->send(s.team, marker_atom::value, team::Marker{m.position, m.velocity});
        observe_command(s, id, m, std::move(refusal));
      },
      [self](session::MemberId id, const protocol::FinalGoal& m) {
        auto& s = self->state;
        auto refusal = refuse_command(self, s, id, m.epoch, m.position, "final_goal");
        observe_command(s, id, m, refusal);
        if (!refusal.empty()) return;
        self->send(s.team, goal_atom::value, m.position);
        s.goal = protocol::encode_final_goal(m);
        broadcast(self, s, s.goal);
      },
      [self](session::MemberId id, const protocol::DroneAction& m) {
        auto& s = self->state;
        const auto member = s.members.find(id);
        if (member == s.members.end()) return;
        if (member->second.role != session::Role::kAdmin) {
          const std::string why = "only an admin may arm a drone or switch its mode";
          send_error(self, member->second.handle, protocol::ErrorCode::kUnauthorized, why);
          return observe_command(s, id, m, why);
        }
        const std::string why = s.config.drone_action ? s.config.drone_action(m) : "this session has no drone autopilot link";
        if (!why.empty()) send_error(self, member->second.handle, protocol::ErrorCode::kInvalidValue, why);
        observe_command(s, id, m, why);
      },
      [self](session::MemberId id, const protocol::ReplayControl&) {
        auto& s = self->state;
        if (const auto member = s.members.find(id); member != s.members.end())
          send_error(self, member->second.handle, protocol::ErrorCode::kUnknownType,
                     "replay_control: session '" + s.config.name + "' is live, not a replay");
      },
      [self](session::MemberId id, const protocol::MemberPose& pose) {
        auto& s = self->state;
        const auto member = s.members.find(id);
        if (member == s.members.end()) return;
        member->second.pose = pose;
        members_changed(self, s);
      },
      [self](broadcast_atom, const WireFrame& frame) { broadcast(self, self->state, frame.bytes); },
      [self](notice_atom, const std::string& text) {
        for (const auto& [id, m] : self->state.members)
          if (m.role == session::Role::kAdmin) send_error(self, m.handle, protocol::ErrorCode::kInternal, text);
      },
      [self](observer_snapshot_atom) {
        self->request(self->state.map, caf::infinite, snapshot_atom::value).then([self](const WireFrame& snapshot) {
          self->state.config.observer->map_snapshot(snapshot.bytes);
        });
        arm_observer_snapshot(self, self->state);
      },
      [self](members_due_atom) {
        auto& s = self->state;
        s.members_scheduled = false;
        if (s.members_dirty) broadcast_members(self, s);
      },
      [self](lease_due_atom, double at) {
        auto& s = self->state;
        if (s.lease_timer_at_s == at) s.lease_timer_at_s.reset();
        apply_lease_deadlines(self, s);
      },
      [self](status_due_atom) {
        auto& s = self->state;
        apply_lease_deadlines(self, s);
        broadcast_status(self, s);
        if (s.config.status_period_s > 0.0) self->delayed_send(self, period(s.config), status_due_atom::value);
      },
  };
}

}  // namespace

live_session_actor spawn_session(caf::actor_system& system, SessionConfig config, team_actor team, map_actor map) {
  return system.spawn(session_fn, std::move(config), std::move(team), std::move(map));
}

}  // namespace flockxr::actors
