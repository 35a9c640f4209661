#pragma once

#include "common/core/result.hpp"
#include "session/core/control_lease.hpp"

#include <map>
#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace flockxr::session {

/// Who may join a session in which role.
///
/// - a role with a token admits only members presenting it;
/// - when no role has a token, every role is open (the demo default);
/// - when any role has a token, a role without one is closed unless listed in `open`: a
///   forgotten token never opens a role wider than the ones that are protected.
struct RoleAccess {
  std::map<Role, std::string> tokens;  ///< an empty or absent token: the role has none
  std::set<Role> open;                 ///< roles that admit anyone although other roles have tokens
};

/// True when at least one role has a token.
bool any_token(const RoleAccess& access);

/// Success when a member presenting `token` may join in `role`; otherwise the reason (kRefused).
Result<void> admit_join(const RoleAccess& access, Role role, std::string_view token);

/// The roles that admit anyone, without a token, in the order spectator, operator, admin.
std::vector<Role> open_roles(const RoleAccess& access);

}  // namespace flockxr::session
