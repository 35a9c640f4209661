#include "session/core/control_lease.hpp"

#include <doctest/doctest.h>

using namespace flockxr::session;

TEST_CASE("the lease is acquired only when free and kept by keep-alives") {
  ControlLease lease(2.0);
  const auto a = lease.acquire(1, Role::kOperator, 0.0);
  REQUIRE(a.ok());
  CHECK(lease.status().holder == MemberId{1});
  const auto b = lease.acquire(2, Role::kOperator, 0.5);
  CHECK(b.error == LeaseError::kHeldByOther);
  CHECK(lease.keep_alive(1, a.epoch, 1.5).ok());
  CHECK(lease.keep_alive(1, a.epoch, 3.0).ok());  // 1.5 s after the last one: still fresh
  CHECK(lease.check_command(1, a.epoch, 4.0).ok());
  CHECK(lease.check_command(2, a.epoch, 4.0).error == LeaseError::kNotHolder);
}

TEST_CASE("a lease without keep-alives goes stale and the next member can take it") {
  ControlLease lease(2.0);
  const auto a = lease.acquire(1, Role::kOperator, 0.0);
  CHECK(lease.check_command(1, a.epoch, 2.5).error == LeaseError::kNotHolder);  // stale
  CHECK(lease.expire(2.5).holder_expired);
  CHECK_FALSE(lease.held());
  const auto b = lease.acquire(2, Role::kOperator, 2.6);
  REQUIRE(b.ok());
  CHECK(b.epoch > a.epoch);
  CHECK(lease.check_command(1, a.epoch, 2.7).error == LeaseError::kNotHolder);
}

TEST_CASE("commands with an old epoch are refused") {
  ControlLease lease;
  const auto first = lease.acquire(1, Role::kOperator, 0.0);
  REQUIRE(lease.release(1, first.epoch, 0.1).ok());
  const auto second = lease.acquire(1, Role::kOperator, 0.2);
  CHECK(lease.check_command(1, first.epoch, 0.3).error == LeaseError::kStaleEpoch);
  CHECK(lease.check_command(1, second.epoch, 0.3).ok());
  CHECK(std::string(to_string(LeaseError::kStaleEpoch)).find("old lease epoch") != std::string::npos);
}

TEST_CASE("spectators cannot take control") {
  ControlLease lease;
  CHECK(lease.acquire(5, Role::kSpectator, 0.0).error == LeaseError::kSpectator);
  CHECK(lease.request_takeover(5, Role::kSpectator, 0.0).error == LeaseError::kSpectator);
  CHECK_FALSE(lease.held());
}

TEST_CASE("a takeover request is shown to the holder, who may grant or deny it") {
  ControlLease lease;
  const auto a = lease.acquire(1, Role::kOperator, 0.0);
  REQUIRE(lease.request_takeover(2, Role::kOperator, 0.5).ok());
  CHECK(lease.status().takeover_requester == MemberId{2});
  CHECK(lease.deny_takeover(1, a.epoch).ok());
  CHECK_FALSE(lease.status().takeover_requester.has_value());
  CHECK(lease.grant_takeover(1, a.epoch, 2, 0.6).error == LeaseError::kNoRequest);
  REQUIRE(lease.request_takeover(2, Role::kOperator, 0.7).ok());
  CHECK(lease.grant_takeover(2, a.epoch, 2, 0.8).error == LeaseError::kNotHolder);  // not the holder's call
  const auto handed = lease.grant_takeover(1, a.epoch, 2, 0.9);
  REQUIRE(handed.ok());
  CHECK(lease.status().holder == MemberId{2});
  CHECK(lease.check_command(1, a.epoch, 1.0).error == LeaseError::kNotHolder);
  CHECK(lease.check_command(2, handed.epoch, 1.0).ok());
}

TEST_CASE("an admin may force a take, and an operator may not") {
  ControlLease lease;
  lease.acquire(1, Role::kOperator, 0.0);
  CHECK(lease.force_take(2, Role::kOperator, 0.1).error == LeaseError::kNotAdmin);
  const auto taken = lease.force_take(9, Role::kAdmin, 0.2);
  REQUIRE(taken.ok());
  CHECK(lease.status().holder == MemberId{9});
}

TEST_CASE("the holder's disconnect frees the lease and drops its requests") {
  ControlLease lease;
  lease.acquire(1, Role::kOperator, 0.0);
  lease.request_takeover(2, Role::kOperator, 0.1);
  CHECK_FALSE(lease.disconnect(2, 0.15));  // the requester left: nothing freed
  CHECK_FALSE(lease.status().takeover_requester.has_value());
  CHECK(lease.disconnect(1, 0.15));
  CHECK_FALSE(lease.held());
  CHECK(lease.acquire(3, Role::kOperator, 0.2).ok());
}

TEST_CASE("the lease is stale at exactly the stale setting, and the next deadline says when") {
  ControlLease lease(2.0);
  CHECK_FALSE(lease.next_deadline_s().has_value());
  const auto a = lease.acquire(1, Role::kOperator, 10.0);
  REQUIRE(lease.next_deadline_s().has_value());
  CHECK(*lease.next_deadline_s() == doctest::Approx(12.0));
  CHECK(lease.check_command(1, a.epoch, 11.99).ok());
  CHECK_FALSE(lease.expire(11.99).changed());
  CHECK(lease.check_command(1, a.epoch, 12.0).error == LeaseError::kNotHolder);
  CHECK(lease.expire(12.0).holder_expired);
  CHECK_FALSE(lease.held());
  CHECK_FALSE(lease.next_deadline_s().has_value());
}

TEST_CASE("a takeover request the holder never answers lapses after the timeout") {
  ControlLease lease(2.0, 10.0);
  const auto a = lease.acquire(1, Role::kOperator, 0.0);
  REQUIRE(lease.request_takeover(2, Role::kOperator, 1.0).ok());
  // The holder keeps the lease alive but never answers.
  for (double t = 1.5; t < 11.0; t += 1.0) {
    REQUIRE(lease.keep_alive(1, a.epoch, t).ok());
    CHECK_FALSE(lease.expire(t).changed());
  }
  CHECK(*lease.next_deadline_s() == doctest::Approx(11.0));
  const auto lapsed = lease.expire(11.0);
  CHECK(lapsed.request_timed_out == MemberId{2});
  CHECK_FALSE(lapsed.holder_expired);
  CHECK_FALSE(lease.status().takeover_requester.has_value());
  CHECK(lease.status().holder == MemberId{1});
  CHECK(lease.grant_takeover(1, a.epoch, 2, 11.1).error == LeaseError::kNoRequest);  // too late to grant
}

TEST_CASE("a lease that goes stale while a request is pending goes to the requester") {
  ControlLease lease(2.0, 10.0);
  const auto a = lease.acquire(1, Role::kOperator, 0.0);
  REQUIRE(lease.request_takeover(2, Role::kOperator, 0.5).ok());
  CHECK(*lease.next_deadline_s() == doctest::Approx(2.0));  // the holder's staleness comes first
  const auto e = lease.expire(2.0);
  CHECK(e.holder_expired);
  CHECK_FALSE(e.request_timed_out.has_value());
  CHECK(lease.status().holder == MemberId{2});
  CHECK_FALSE(lease.status().takeover_requester.has_value());
  CHECK(lease.status().epoch > a.epoch);
  CHECK(lease.check_command(2, lease.status().epoch, 2.1).ok());  // the new holder's keep-alive clock starts now
  CHECK(*lease.next_deadline_s() == doctest::Approx(4.0));
}

TEST_CASE("a lease released or dropped while a request is pending goes to the requester") {
  ControlLease lease(2.0, 10.0);
  const auto a = lease.acquire(1, Role::kOperator, 0.0);
  REQUIRE(lease.request_takeover(2, Role::kOperator, 0.5).ok());
  const auto released = lease.release(1, a.epoch, 1.0);
  REQUIRE(released.ok());
  CHECK(lease.status().holder == MemberId{2});
  CHECK(released.epoch > a.epoch);

  REQUIRE(lease.request_takeover(3, Role::kAdmin, 1.5).ok());
  CHECK(lease.disconnect(2, 1.6));
  CHECK(lease.status().holder == MemberId{3});
}

TEST_CASE("a lapsed request is not handed the lease when the holder leaves later") {
  ControlLease lease(100.0, 10.0);
  lease.acquire(1, Role::kOperator, 0.0);
  REQUIRE(lease.request_takeover(2, Role::kOperator, 0.0).ok());
  CHECK(lease.disconnect(1, 10.5));  // the request lapsed at 10 s and nobody called expire
  CHECK_FALSE(lease.held());
  CHECK_FALSE(lease.status().takeover_requester.has_value());
}
