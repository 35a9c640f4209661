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

/// What ControlLease::expire changed.
struct LeaseExpiry {
  bool holder_expired = false;                ///< the holder's keep-alives stopped: freed or handed on
  std::optional<MemberId> request_timed_out;  ///< this member's takeover request went unanswered
  bool changed() const { return holder_expired || request_timed_out.has_value(); }
};

/// The control lease of one session (take_control). Pure: time is passed in [s] by the
/// caller, so that every transition is deterministic and testable.
///
/// - acquire works only when free; the holder keeps it with keep-alives and returns it;
/// - it goes stale `stale_after_s` after the last keep-alive (at that instant: a command at
///   exactly `last + stale_after_s` is refused), or at the holder's disconnect;
/// - a takeover request is shown to the holder, who may grant or deny it within
///   `takeover_timeout_s`; unanswered, it lapses. While it is pending, a lease that goes stale,
///   is released or whose holder disconnects goes to the requester; otherwise a freed lease is
///   free and the team holds position;
/// - an admin may force a take;
/// - every change of holder increments the epoch, and commands must carry the current one.
class ControlLease {
 public:
  /// `stale_after_s` > 0 [s]; `takeover_timeout_s` > 0 [s] (MAVLink's operator control: 10 s).
  explicit ControlLease(double stale_after_s = 2.0, double takeover_timeout_s = 10.0)
      : stale_after_s_(stale_after_s), takeover_timeout_s_(takeover_timeout_s) {}

  LeaseResult acquire(MemberId member, Role role, double now_s);
  LeaseResult keep_alive(MemberId member, std::uint64_t epoch, double now_s);
  /// Returns the lease: to the pending requester if there is one, else free.
  LeaseResult release(MemberId member, std::uint64_t epoch, double now_s);
  /// Asks the holder to hand over (replacing an older request); with no holder, it is an acquire.
  LeaseResult request_takeover(MemberId member, Role role, double now_s);
  /// The holder hands the lease to the member whose request is pending.
  LeaseResult grant_takeover(MemberId holder, std::uint64_t epoch, MemberId to, double now_s);
  /// The holder refuses the pending request.
  LeaseResult deny_takeover(MemberId holder, std::uint64_t epoch);
  /// An admin takes control whoever holds it.
  LeaseResult force_take(MemberId admin, Role role, double now_s);
  /// The member left: drops its request; if it held the lease, the lease goes to the pending
  /// requester or is freed. Returns true when the holder changed.
  bool disconnect(MemberId member, double now_s);
  /// Applies the deadlines reached at `now_s`: an unanswered request lapses, then a holder
  /// without keep-alives loses the lease (to the requester, if one is still pending).
  LeaseExpiry expire(double now_s);
  /// The next instant [s] at which expire() would change something (a holder's staleness or
  /// a request's timeout); none when nothing is pending.
  std::optional<double> next_deadline_s() const;

  /// May `member` command the team with `epoch` at `now_s`? (stale leases refuse)
  LeaseResult check_command(MemberId member, std::uint64_t epoch, double now_s) const;

  LeaseStatus status() const;
  bool held() const { return holder_.has_value(); }

 private:
  void hand_to(MemberId member, double now_s);
  /// The holder is gone: the pending requester gets the lease, or it is free.
  void vacate(double now_s);
  double stale_at_s() const { return last_keep_alive_s_ + stale_after_s_; }
  double request_lapses_at_s() const { return requested_at_s_ + takeover_timeout_s_; }

  double stale_after_s_;
  double takeover_timeout_s_;
  std::optional<MemberId> holder_;
  std::optional<MemberId> requester_;
  std::uint64_t epoch_ = 0;
  double last_keep_alive_s_ = 0.0;
  double held_since_s_ = 0.0;
  double requested_at_s_ = 0.0;
};

}  // namespace flockxr::session
