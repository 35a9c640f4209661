#pragma once

#include "net/tls_context.hpp"

#include <caf/all.hpp>

#include <cstddef>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <variant>

namespace flockxr::server {

/// The network edge's settings.
struct NetConfig {
  std::string address = "127.0.0.1";  ///< bind address (loopback by default)
  unsigned short port = 8080;          ///< 0: any free port (see WsServer::start)
  std::size_t max_frame_bytes = 64 * 1024;        ///< larger client frames are refused with a reason
  std::size_t max_queue_bytes = 8u << 20;         ///< a client whose queue grows past this is dropped
  double rate_limit_per_s = 200.0;                ///< client frames per second (token bucket) ...
  double rate_burst = 400.0;                      ///< ... and the burst it allows
  std::size_t abuse_limit = 100;                  ///< refusals before the connection is closed
  std::size_t max_refused_hellos = 5;             ///< refused hellos (token, role, session) before the close
  TlsConfig tls;                                  ///< https and wss instead of http and ws
  std::filesystem::path web_root;                 ///< the built web client (webxr/dist); empty: a status page
};

/// HTTP and WebSocket on one port with Boost.Beast: GET /healthz, /api/sessions, the web client's
/// files from `web_root` (see http_routes.hpp),
/// GET /ws upgraded to the binary flatbuffers protocol. One io thread serialises all network
/// work; each connection has a connection actor that talks to the session actor. Every
/// refused frame gets an Error frame with its reason; a client that keeps abusing, or whose
/// send queue stalls past max_queue_bytes, is closed with the reason.
class WsServer {
 public:
  /// `sessions`: the session actors by name; a client names one in its Hello.
  WsServer(caf::actor_system& system, std::map<std::string, caf::actor> sessions, NetConfig config);
  ~WsServer();
  WsServer(const WsServer&) = delete;
  WsServer& operator=(const WsServer&) = delete;

  /// Binds, listens and starts the io thread. Returns the bound port, or why it failed.
  std::variant<unsigned short, std::string> start();

  /// Tells every client why (ServerShutdown), closes them, stops the io thread. Idempotent.
  void stop(const std::string& reason);

  std::size_t connections() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace flockxr::server
