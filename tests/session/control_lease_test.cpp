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
  CHECK(lease.expire(2.5));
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

TEST_CASE("an admin may force a take; an operator may not") {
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
  CHECK_FALSE(lease.disconnect(2));  // the requester left: nothing freed
  CHECK_FALSE(lease.status().takeover_requester.has_value());
  CHECK(lease.disconnect(1));
  CHECK_FALSE(lease.held());
  CHECK(lease.acquire(3, Role::kOperator, 0.2).ok());
}
