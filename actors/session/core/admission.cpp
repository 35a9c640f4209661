#include "session/core/admission.hpp"

#include <algorithm>

namespace flockxr::session {
namespace {

const std::string* token_of(const RoleAccess& access, Role role) {
  const auto it = access.tokens.find(role);
  return it == access.tokens.end() || it->second.empty() ? nullptr : &it->second;
}

/// Compares in time independent of where the strings differ (no timing oracle for guesses).
bool same_secret(std::string_view a, std::string_view b) {
  unsigned char diff = a.size() == b.size() ? 0 : 1;
  const std::size_t n = std::max(a.size(), b.size());
  for (std::size_t i = 0; i < n; ++i) {
    const auto x = static_cast<unsigned char>(i < a.size() ? a[i] : 0);
    const auto y = static_cast<unsigned char>(i < b.size() ? b[i] : 0);
    diff |= static_cast<unsigned char>(x ^ y);
  }
  return diff == 0;
}

}  // namespace

bool any_token(const RoleAccess& access) {
  for (const auto& [role, token] : access.tokens)
    if (!token.empty()) return true;
  return false;
}

Result<void> admit_join(const RoleAccess& access, Role role, std::string_view token) {
  if (const auto* expected = token_of(access, role)) {
    if (same_secret(*expected, token)) return {};
    return Error{ErrorKind::kRefused, std::string("wrong or missing token for the ") + to_string(role) + " role"};
  }
  if (!any_token(access) || access.open.contains(role)) return {};
  return Error{ErrorKind::kRefused, std::string("the ") + to_string(role) +
                                        " role is closed: this session asks tokens and does not list the role as open"};
}

std::vector<Role> open_roles(const RoleAccess& access) {
  std::vector<Role> out;
  for (const Role role : {Role::kSpectator, Role::kOperator, Role::kAdmin})
    if (token_of(access, role) == nullptr && (!any_token(access) || access.open.contains(role))) out.push_back(role);
  return out;
}

}  // namespace flockxr::session
