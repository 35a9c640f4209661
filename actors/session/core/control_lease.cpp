#include "session/core/control_lease.hpp"

namespace flockxr::session {

const char* to_string(Role role) {
  switch (role) {
    case Role::kSpectator: return "spectator";
    case Role::kOperator: return "operator";
    case Role::kAdmin: return "admin";
  }
  return "unknown";
}

const char* to_string(LeaseError e) {
  switch (e) {
    case LeaseError::kNone: return "ok";
    case LeaseError::kSpectator: return "spectators cannot take control";
    case LeaseError::kHeldByOther: return "control is held by another member; request a takeover";
    case LeaseError::kNotHolder: return "only the member holding control may do that";
    case LeaseError::kStaleEpoch: return "the command carries an old lease epoch";
    case LeaseError::kNoRequest: return "that member has no pending takeover request";
    case LeaseError::kNotAdmin: return "only an admin may force a take";
  }
  return "unknown";
}

void ControlLease::hand_to(MemberId member, double now_s) {
  holder_ = member;
  requester_.reset();
  ++epoch_;
  last_keep_alive_s_ = now_s;
  held_since_s_ = now_s;
}

void ControlLease::vacate(double now_s) {
  if (requester_ && now_s < request_lapses_at_s()) return hand_to(*requester_, now_s);
  holder_.reset();
  requester_.reset();
  ++epoch_;  // commands of the last holder are now stale
}

LeaseExpiry ControlLease::expire(double now_s) {
  LeaseExpiry out;
  if (requester_ && now_s >= request_lapses_at_s()) {
    out.request_timed_out = requester_;
    requester_.reset();
  }
  if (holder_ && now_s >= stale_at_s()) {
    out.holder_expired = true;
    vacate(now_s);
  }
  return out;
}

std::optional<double> ControlLease::next_deadline_s() const {
  std::optional<double> next;
  if (holder_) next = stale_at_s();
  if (requester_ && (!next || request_lapses_at_s() < *next)) next = request_lapses_at_s();
  return next;
}

LeaseResult ControlLease::acquire(MemberId member, Role role, double now_s) {
  expire(now_s);
  if (role == Role::kSpectator) return {LeaseError::kSpectator, epoch_};
  if (holder_ && *holder_ == member) {
    last_keep_alive_s_ = now_s;
    return {LeaseError::kNone, epoch_};
  }
  if (holder_) return {LeaseError::kHeldByOther, epoch_};
  hand_to(member, now_s);
  return {LeaseError::kNone, epoch_};
}

LeaseResult ControlLease::keep_alive(MemberId member, std::uint64_t epoch, double now_s) {
  const LeaseResult check = check_command(member, epoch, now_s);
  if (!check.ok()) return check;
  last_keep_alive_s_ = now_s;
  return {LeaseError::kNone, epoch_};
}

LeaseResult ControlLease::release(MemberId member, std::uint64_t epoch, double now_s) {
  const LeaseResult check = check_command(member, epoch, now_s);
  if (!check.ok()) return check;
  vacate(now_s);
  return {LeaseError::kNone, epoch_};
}

LeaseResult ControlLease::request_takeover(MemberId member, Role role, double now_s) {
  expire(now_s);
  if (role == Role::kSpectator) return {LeaseError::kSpectator, epoch_};
  if (!holder_ || *holder_ == member) return acquire(member, role, now_s);
  requester_ = member;
  requested_at_s_ = now_s;
  return {LeaseError::kNone, epoch_};
}

LeaseResult ControlLease::grant_takeover(MemberId holder, std::uint64_t epoch, MemberId to, double now_s) {
  const LeaseResult check = check_command(holder, epoch, now_s);
  if (!check.ok()) return check;
  if (!requester_ || *requester_ != to || now_s >= request_lapses_at_s()) return {LeaseError::kNoRequest, epoch_};
  hand_to(to, now_s);
  return {LeaseError::kNone, epoch_};
}

LeaseResult ControlLease::deny_takeover(MemberId holder, std::uint64_t epoch) {
  if (!holder_ || *holder_ != holder) return {LeaseError::kNotHolder, epoch_};
  if (epoch != epoch_) return {LeaseError::kStaleEpoch, epoch_};
  if (!requester_) return {LeaseError::kNoRequest, epoch_};
  requester_.reset();
  return {LeaseError::kNone, epoch_};
}

LeaseResult ControlLease::force_take(MemberId admin, Role role, double now_s) {
  if (role != Role::kAdmin) return {LeaseError::kNotAdmin, epoch_};
  if (holder_ && *holder_ == admin) return acquire(admin, role, now_s);
  hand_to(admin, now_s);
  return {LeaseError::kNone, epoch_};
}

bool ControlLease::disconnect(MemberId member, double now_s) {
  if (requester_ && *requester_ == member) requester_.reset();
  if (!holder_ || *holder_ != member) return false;
  vacate(now_s);
  return true;
}

LeaseResult ControlLease::check_command(MemberId member, std::uint64_t epoch, double now_s) const {
  if (!holder_ || *holder_ != member || now_s >= stale_at_s()) return {LeaseError::kNotHolder, epoch_};
  if (epoch != epoch_) return {LeaseError::kStaleEpoch, epoch_};
  return {LeaseError::kNone, epoch_};
}

LeaseStatus ControlLease::status() const { return {holder_, epoch_, requester_, held_since_s_}; }

}  // namespace flockxr::session
