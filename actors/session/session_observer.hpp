#pragma once

#include "protocol/messages.hpp"

namespace flockxr::actors {

/// What a session shows to an observer beside its members (a recorder): every frame it sends
/// to all members, the map snapshots it takes for the observer, and every command a member sent
/// that changes the session, with what became of it. Called on the session actor's thread, in
/// the order the session acted: an observer must return at once (queue, never block, never
/// write a file there).
class SessionObserver {
 public:
  virtual ~SessionObserver() = default;
  /// A frame the session sends to every member (team state, plans, map deltas, control
  /// status, members, goal, drone reports).
  virtual void broadcast(const protocol::Frame& frame) = 0;
  /// A snapshot of the whole map, taken every SessionConfig::observer_snapshot_period_s.
  virtual void map_snapshot(const protocol::Frame& frame) = 0;
  /// A command a member sent (take_control, user_target, final_goal, drone_action) and
  /// whether the session carried it out.
  virtual void command(const protocol::RecordedCommand& command) = 0;
};

}  // namespace flockxr::actors
