#include "session/core/admission.hpp"

#include <doctest/doctest.h>

using namespace flockxr::session;

TEST_CASE("without any token every role is open (the demo default)") {
  RoleAccess access;
  CHECK_FALSE(any_token(access));
  for (const Role role : {Role::kSpectator, Role::kOperator, Role::kAdmin}) CHECK(admit_join(access, role, "").ok());
  access.tokens[Role::kOperator] = "";  // an empty token is no token
  CHECK(open_roles(access) == std::vector<Role>{Role::kSpectator, Role::kOperator, Role::kAdmin});
}

TEST_CASE("a token on one role closes every role without one (no admin by omission)") {
  RoleAccess access;
  access.tokens[Role::kOperator] = "op";
  CHECK(admit_join(access, Role::kOperator, "op").ok());
  const auto wrong = admit_join(access, Role::kOperator, "guess");
  REQUIRE_FALSE(wrong.ok());
  CHECK(wrong.error().reason == "wrong or missing token for the operator role");
  const auto admin = admit_join(access, Role::kAdmin, "");
  REQUIRE_FALSE(admin.ok());
  CHECK(admin.error().reason == "the admin role is closed: this session asks tokens and does not list the role as open");
  CHECK_FALSE(admit_join(access, Role::kSpectator, "").ok());
  CHECK_FALSE(admit_join(access, Role::kAdmin, "op").ok());  // the operator's token opens no other role
  CHECK(open_roles(access).empty());
}

TEST_CASE("a role listed as open admits anyone while the others keep their tokens") {
  RoleAccess access;
  access.tokens[Role::kOperator] = "op";
  access.tokens[Role::kAdmin] = "root";
  access.open = {Role::kSpectator};
  CHECK(admit_join(access, Role::kSpectator, "").ok());
  CHECK(admit_join(access, Role::kSpectator, "anything").ok());
  CHECK_FALSE(admit_join(access, Role::kAdmin, "").ok());
  CHECK(admit_join(access, Role::kAdmin, "root").ok());
  CHECK_FALSE(admit_join(access, Role::kAdmin, "roo").ok());
  CHECK_FALSE(admit_join(access, Role::kAdmin, "rootx").ok());
  CHECK(open_roles(access) == std::vector<Role>{Role::kSpectator});
}
