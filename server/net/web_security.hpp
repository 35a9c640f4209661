#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace flockxr::server {

/// Whether a WebSocket upgrade may proceed, judged by its Origin header (against cross-site
/// WebSocket hijacking: a page elsewhere opening /ws from a visitor's browser). Accepted: no
/// Origin at all (programs, not browsers: flockxr-client); the server's own origin, http or
/// https at the request's `host` (the Host header); localhost, 127.0.0.1 and [::1] on any port;
/// an entry of `allowed` (web.allowed_origins, e.g. "https://lab.example.org:8443"), compared
/// without case and without a trailing slash. Returns none when accepted, else the reason.
std::optional<std::string> refuse_origin(std::optional<std::string_view> origin, std::string_view host,
                                         const std::vector<std::string>& allowed);

/// The headers every HTTP answer carries: X-Content-Type-Options nosniff, X-Frame-Options
/// DENY, and a Content-Security-Policy that lets a page load only this server's own scripts,
/// styles and images, fetch from it, open ws:/wss: anywhere (the web client's ?ws= parameter
/// may name another server) and be framed by nobody.
const std::vector<std::pair<std::string_view, std::string_view>>& security_headers();

}  // namespace flockxr::server
