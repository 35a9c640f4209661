#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace flockxr::session {

/// A member's identity within a session (assigned by the session when it joins).
using MemberId = std::uint64_t;

/// What a member may do (paper: take_control; design: Spot-like leases).
enum class Role { kSpectator, kOperator, kAdmin };
const char* to_string(Role role);

/// Why a lease request or a command was refused.
enum class LeaseError {
  kNone,
  kSpectator,        ///< spectators never hold control
  kHeldByOther,      ///< someone else holds it (ask for a takeover)
  kNotHolder,        ///< only the holder may do that
  kStaleEpoch,       ///< the command carries an old epoch
  kNoRequest,        ///< no takeover request from that member to grant
  kNotAdmin,         ///< only an admin may force a take
};
const char* to_string(LeaseError error);

/// The outcome of a lease operation.
struct LeaseResult {
  LeaseError error = LeaseError::kNone;
  std::uint64_t epoch = 0;  ///< the lease's epoch after the operation
  bool ok() const { return error == LeaseError::kNone; }
};

/// Who holds control now, for the status every member sees.
struct LeaseStatus {
  std::optional<MemberId> holder;
  std::uint64_t epoch = 0;                     ///< grows with every change of holder
  std::optional<MemberId> takeover_requester;  ///< a pending request, shown to the holder
  double held_since_s = 0.0;
};

/// The control lease of one session (take_control). Pure: time is passed in [s] by the
/// caller, so that every transition is deterministic and testable.
///
/// - acquire works only when free; the holder keeps it with keep-alives and returns it;
/// - it goes stale `stale_after_s` after the last keep-alive, or at the holder's disconnect;
///   then it is free and the team holds position;
/// - a takeover request is shown to the holder, who may grant it; an admin may force a take;
/// - every change of holder increments the epoch, and commands must carry the current one.
class ControlLease {
 public:
  explicit ControlLease(double stale_after_s = 2.0) : stale_after_s_(stale_after_s) {}

  LeaseResult acquire(MemberId member, Role role, double now_s);
  LeaseResult keep_alive(MemberId member, std::uint64_t epoch, double now_s);
  LeaseResult release(MemberId member, std::uint64_t epoch, double now_s);
  /// Asks the holder to hand over; with no holder, it is an acquire.
  LeaseResult request_takeover(MemberId member, Role role, double now_s);
  /// The holder hands the lease to the member whose request is pending.
  LeaseResult grant_takeover(MemberId holder, std::uint64_t epoch, MemberId to, double now_s);
  /// The holder refuses the pending request.
  LeaseResult deny_takeover(MemberId holder, std::uint64_t epoch);
  /// An admin takes control whoever holds it.
  LeaseResult force_take(MemberId admin, Role role, double now_s);
  /// The member left: frees the lease if it held it, drops its request.
  /// Returns true when the lease was freed.
  bool disconnect(MemberId member);
  /// Frees a lease whose keep-alives stopped; returns true when it expired now.
  bool expire(double now_s);

  /// May `member` command the team with `epoch` at `now_s`? (stale leases refuse)
  LeaseResult check_command(MemberId member, std::uint64_t epoch, double now_s) const;

  LeaseStatus status() const;
  bool held() const { return holder_.has_value(); }

 private:
  void hand_to(MemberId member, double now_s);
  void free();

  double stale_after_s_;
  std::optional<MemberId> holder_;
  std::optional<MemberId> requester_;
  std::uint64_t epoch_ = 0;
  double last_keep_alive_s_ = 0.0;
  double held_since_s_ = 0.0;
};

}  // namespace flockxr::session
