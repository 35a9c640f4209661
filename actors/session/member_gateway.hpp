#pragma once

// The actor that speaks for a browser: one per WebSocket connection, between the transport
// (net/member_link.hpp) and the session actor it joins.

#include "net/member_link.hpp"
#include "session/session_interface.hpp"

#include <caf/fwd.hpp>

#include <cstddef>
#include <map>
#include <string>
#include <vector>

namespace flockxr::actors {

/// What every member gateway of a server knows.
struct GatewayConfig {
  std::map<std::string, session_actor> sessions;  ///< the session (or replay) actors by name; a Hello names one
  std::size_t max_refused_hellos = 5;             ///< refused hellos (token, role, session) before the close
};

/// The transport's link factory (WsServer): each connection gets a member gateway (a
/// member_actor) spawned in `system`, which its link feeds. The gateway joins the session its
/// Hello names (later frames wait for the join's answer; a refusal becomes an Error frame with
/// the refusal's code and reason), then forwards the member's commands with its member id;
/// answers Ping with Pong; refuses commands before the join. Every (deliver, frame) the session
/// sends goes to the connection's socket. At `max_refused_hellos` refused hellos it closes the
/// connection; when the connection closes it leaves the session and quits.
server::MemberLinkFactory member_gateways(caf::actor_system& system, GatewayConfig config);

/// The names of `sessions` in order, for the transport's /api/sessions and status page.
std::vector<std::string> session_names(const std::map<std::string, session_actor>& sessions);

}  // namespace flockxr::actors
