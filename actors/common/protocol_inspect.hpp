#pragma once

// CAF's view of the protocol's member messages (server/protocol/messages.hpp): inspect()
// overloads (serialization, printing) and operator== (test expectations), in the protocol's
// namespace so that argument-dependent lookup finds them, while the protocol library itself
// stays free of CAF. These are what a member's edge sends its session (join, commands) and may
// cross a process boundary: every one is registered in add_message_types().
// Eigen members serialize as their coefficients; an optional as a presence flag and its value.

#include "protocol/messages.hpp"

#include <caf/meta/load_callback.hpp>
#include <caf/meta/type_name.hpp>

#include <optional>
#include <type_traits>

namespace flockxr::protocol {

inline bool operator==(const Hello& a, const Hello& b) {
  return a.protocol_version == b.protocol_version && a.session == b.session && a.role == b.role && a.token == b.token &&
         a.name == b.name;
}
inline bool operator==(const TakeControl& a, const TakeControl& b) {
  return a.action == b.action && a.epoch == b.epoch && a.target_member == b.target_member;
}
inline bool operator==(const UserTarget& a, const UserTarget& b) {
  return a.epoch == b.epoch && a.position == b.position && a.velocity == b.velocity;
}
inline bool operator==(const FinalGoal& a, const FinalGoal& b) { return a.epoch == b.epoch && a.position == b.position; }
inline bool operator==(const HeadPose& a, const HeadPose& b) {
  return a.position == b.position && a.orientation == b.orientation;
}
inline bool operator==(const MemberPose& a, const MemberPose& b) { return a.head == b.head && a.marker == b.marker; }
inline bool operator==(const DroneAction& a, const DroneAction& b) {
  return a.drone_id == b.drone_id && a.action == b.action;
}
inline bool operator==(const ReplayControl& a, const ReplayControl& b) {
  return a.action == b.action && a.position_s == b.position_s && a.speed == b.speed;
}

template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, Hello& x) {
  return f(caf::meta::type_name("Hello"), x.protocol_version, x.session, x.role, x.token, x.name);
}

template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, TakeControl& x) {
  return f(caf::meta::type_name("TakeControl"), x.action, x.epoch, x.target_member);
}

template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, UserTarget& x) {
  return f(caf::meta::type_name("UserTarget"), x.epoch, x.position.x(), x.position.y(), x.position.z(), x.velocity.x(),
           x.velocity.y(), x.velocity.z());
}

template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, FinalGoal& x) {
  return f(caf::meta::type_name("FinalGoal"), x.epoch, x.position.x(), x.position.y(), x.position.z());
}

/// Saving a MemberPose: for the head and the marker, whether present, then the coefficients.
template <class Inspector>
std::enable_if_t<Inspector::reads_state, typename Inspector::result_type> inspect(Inspector& f, MemberPose& x) {
  bool has_head = x.head.has_value();
  bool has_marker = x.marker.has_value();
  HeadPose head = x.head.value_or(HeadPose{});
  Eigen::Vector3d marker = x.marker.value_or(Eigen::Vector3d::Zero());
  return f(caf::meta::type_name("MemberPose"), has_head, head.position.x(), head.position.y(), head.position.z(),
           head.orientation.x(), head.orientation.y(), head.orientation.z(), head.orientation.w(), has_marker, marker.x(),
           marker.y(), marker.z());
}

/// Loading a MemberPose (the same layout); an absent part stays empty.
template <class Inspector>
std::enable_if_t<Inspector::writes_state, typename Inspector::result_type> inspect(Inspector& f, MemberPose& x) {
  bool has_head = false;
  bool has_marker = false;
  HeadPose head;
  Eigen::Vector3d marker = Eigen::Vector3d::Zero();
  auto assign = [&]() -> decltype(f()) {
    x.head = has_head ? std::optional<HeadPose>(head) : std::nullopt;
    x.marker = has_marker ? std::optional<Eigen::Vector3d>(marker) : std::nullopt;
    return {};
  };
  return f(caf::meta::type_name("MemberPose"), has_head, head.position.x(), head.position.y(), head.position.z(),
           head.orientation.x(), head.orientation.y(), head.orientation.z(), head.orientation.w(), has_marker, marker.x(),
           marker.y(), marker.z(), caf::meta::load_callback(assign));
}

template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, DroneAction& x) {
  return f(caf::meta::type_name("DroneAction"), x.drone_id, x.action);
}

template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, ReplayControl& x) {
  return f(caf::meta::type_name("ReplayControl"), x.action, x.position_s, x.speed);
}

}  // namespace flockxr::protocol
