#include "session/core/admission.hpp"

#include <doctest/doctest.h>

using namespace flockxr::session;

TEST_CASE("without any token every role is open (the demo default)") {
  RoleAccess access;
  CHECK_FALSE(any_token(access));
  for (const Role role : {Role::kSpectator, Role::kOperator, Role::kAdmin}) CHECK_FALSE(join_refusal(access, role, "").has_value());
  access.tokens[Role::kOperator] = "";  // an empty token is no token
  CHECK(open_roles(access) == std::vector<Role>{Role::kSpectator, Role::kOperator, Role::kAdmin});
}

TEST_CASE("a token on one role closes every role without one (no admin by omission)") {
  RoleAccess access;
  access.tokens[Role::kOperator] = "op";
  CHECK_FALSE(join_refusal(access, Role::kOperator, "op").has_value());
  const auto wrong = join_refusal(access, Role::kOperator, "guess");
  REQUIRE(wrong.has_value());
  CHECK(*wrong == "wrong or missing token for the operator role");
  const auto admin = join_refusal(access, Role::kAdmin, "");
  REQUIRE(admin.has_value());
  CHECK(*admin == "the admin role is closed: this session asks tokens and does not list the role as open");
  CHECK(join_refusal(access, Role::kSpectator, "").has_value());
  CHECK(join_refusal(access, Role::kAdmin, "op").has_value());  // the operator's token opens no other role
  CHECK(open_roles(access).empty());
}

TEST_CASE("a role listed as open admits anyone while the others keep their tokens") {
  RoleAccess access;
  access.tokens[Role::kOperator] = "op";
  access.tokens[Role::kAdmin] = "root";
  access.open = {Role::kSpectator};
  CHECK_FALSE(join_refusal(access, Role::kSpectator, "").has_value());
  CHECK_FALSE(join_refusal(access, Role::kSpectator, "anything").has_value());
  CHECK(join_refusal(access, Role::kAdmin, "").has_value());
  CHECK_FALSE(join_refusal(access, Role::kAdmin, "root").has_value());
  CHECK(join_refusal(access, Role::kAdmin, "roo").has_value());
  CHECK(join_refusal(access, Role::kAdmin, "rootx").has_value());
  CHECK(open_roles(access) == std::vector<Role>{Role::kSpectator});
}
