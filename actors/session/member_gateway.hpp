#pragma once

// The actor that speaks for a browser: one per WebSocket connection, between the transport
// (net/member_link.hpp) and the session actor it joins.

#include "net/member_link.hpp"

#include <caf/all.hpp>

#include <cstddef>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace flockxr::actors {

/// What every member gateway of a server knows.
struct GatewayConfig {
  std::map<std::string, caf::actor> sessions;  ///< the session (or replay) actors by name; a Hello names one
  std::size_t max_refused_hellos = 5;          ///< refused hellos (token, role, session) before the close
};

/// The member gateway of one connection. Joins the session its Hello names (later frames wait
/// for the join's answer), then forwards the member's commands with its member id; answers Ping
/// with Pong; refuses commands before the join. Every frame the session sends goes to `socket`.
/// At `max_refused_hellos` refused hellos it closes the connection; when the connection closes it
/// leaves the session and quits. Messages: (inbound, ClientMessage) and (closed) from its link,
/// (frame, Frame) from the session.
caf::behavior member_gateway(caf::event_based_actor* self, std::shared_ptr<server::ClientSocket> socket,
                             std::shared_ptr<const GatewayConfig> config);

/// The transport's link factory (WsServer): each connection gets a member gateway spawned in
/// `system`, which its link feeds.
server::MemberLinkFactory member_gateways(caf::actor_system& system, GatewayConfig config);

/// The names of `sessions` in order, for the transport's /api/sessions and status page.
std::vector<std::string> session_names(const std::map<std::string, caf::actor>& sessions);

}  // namespace flockxr::actors
