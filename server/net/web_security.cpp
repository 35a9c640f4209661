#include "net/web_security.hpp"

#include <algorithm>
#include <cctype>

namespace flockxr::server {
namespace {

std::string lower(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

std::string without_trailing_slash(std::string s) {
  while (!s.empty() && s.back() == '/') s.pop_back();
  return s;
}

/// "host" of "host:port", "[v6]" of "[v6]:port".
std::string_view host_name_of(std::string_view authority) {
  if (!authority.empty() && authority.front() == '[') return authority.substr(0, authority.find(']') + 1);
  return authority.substr(0, authority.find(':'));
}

}  // namespace

std::optional<std::string> refuse_origin(std::optional<std::string_view> origin, std::string_view host,
                                         const std::vector<std::string>& allowed) {
  if (!origin) return std::nullopt;
  const std::string given = without_trailing_slash(lower(*origin));
  for (const auto& entry : allowed)
    if (given == without_trailing_slash(lower(entry))) return std::nullopt;
  const auto refusal = [&](std::string why) {
    return "the origin '" + std::string(*origin) + "' may not open /ws: " + why;
  };
  std::string_view authority = given;
  std::string_view default_port;
  if (authority.starts_with("http://")) {
    authority.remove_prefix(7);
    default_port = "80";
  } else if (authority.starts_with("https://")) {
    authority.remove_prefix(8);
    default_port = "443";
  } else {
    return refusal("not an http or https origin");
  }
  if (authority.empty() || authority.find_first_of("/?#@") != std::string_view::npos) return refusal("not an origin");
  const std::string_view name = host_name_of(authority);
  if (name == "localhost" || name == "127.0.0.1" || name == "[::1]") return std::nullopt;
  const std::string own = lower(host);
  if (!own.empty() && (authority == own || std::string(authority) + ":" + std::string(default_port) == own))
    return std::nullopt;
  return refusal("neither this server (Host '" + std::string(host) + "') nor in web.allowed_origins");
}

const std::vector<std::pair<std::string_view, std::string_view>>& security_headers() {
  static const std::vector<std::pair<std::string_view, std::string_view>> headers = {
      {"X-Content-Type-Options", "nosniff"},
      {"X-Frame-Options", "DENY"},
      {"Content-Security-Policy",
       "default-src 'self'; script-src 'self'; style-src 'self'; img-src 'self' data: blob:; "
       "connect-src 'self' ws: wss:; worker-src 'self' blob:; object-src 'none'; base-uri 'none'; "
       "form-action 'none'; frame-ancestors 'none'"},
  };
  return headers;
}

}  // namespace flockxr::server
