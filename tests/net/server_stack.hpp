#pragma once
// The embedded paper session behind the WebSocket server on a free port of 127.0.0.1, for the
// tests over real sockets; stopped and joined at the end of the test.

#include "common/message_types.hpp"
#include "embedded/embedded_session.hpp"
#include "net/ws_server.hpp"
#include "session/member_gateway.hpp"
#include "sim/scenario/scenario.hpp"

#include <doctest/doctest.h>

#include <memory>

namespace flockxr::test {

struct ServerStack {
  actors::ActorSystemConfig cfg;
  caf::actor_system system{cfg};
  server::EmbeddedSession actors;
  std::unique_ptr<server::WsServer> web;
  unsigned short port = 0;

  /// The operator's token is "op", spectators are open; `net.port` is ignored (a free port is picked).
  explicit ServerStack(server::NetConfig net = {}) {
    const auto loaded = sim::load_scenario(FLOCKXR_SOURCE_DIR "/deploy/scenarios/paper.yaml");
    REQUIRE(loaded.ok());
    actors::SessionConfig session;
    session.name = "paper";
    session.tokens[session::Role::kOperator] = "op";
    session.open_roles = {session::Role::kSpectator};
    actors = server::spawn_embedded_session(system, *loaded, session);
    net.port = 0;
    const std::map<std::string, actors::session_actor> sessions{{"paper", actors.session}};
    web = std::make_unique<server::WsServer>(actors::session_names(sessions),
                                             actors::member_gateways(system, {sessions, net.max_refused_hellos}), net);
    const auto started = web->start();
    REQUIRE_MESSAGE(started.ok(), started.error().reason);
    port = *started;
  }
  ~ServerStack() {
    web->stop("test over");
    server::stop(actors);
  }
};

}  // namespace flockxr::test
