#pragma once

#include "common/core/result.hpp"
#include "net/member_link.hpp"
#include "net/tls_context.hpp"

#include <cstddef>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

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
  std::size_t max_refused_hellos = 5;             ///< refused hellos (token, role, session) before the close (the member gateway counts)
  double hello_timeout_s = 5.0;                   ///< [s] after the upgrade: closed unless joined by then
  double frame_timeout_s = 5.0;                   ///< [s] a frame (message) must arrive whole within this of its first bytes
  double request_timeout_s = 10.0;                ///< [s] for the TLS handshake and the HTTP request (header and body)
  std::size_t max_connections = 512;              ///< WebSocket connections in all; more get 503 (0: no cap)
  std::size_t max_connections_per_address = 128;  ///< ... from one remote address (0: no cap)
  std::size_t max_request_header_bytes = 8192;    ///< a larger HTTP request header gets 431
  std::size_t max_request_body_bytes = 16384;     ///< a larger HTTP request body gets 413
  std::vector<std::string> allowed_origins;       ///< Origins besides the server's own and localhost that may open /ws
  TlsConfig tls;                                  ///< https and wss instead of http and ws
  std::filesystem::path web_root;                 ///< the built web client (webxr/dist); empty: a status page
};

/// HTTP and WebSocket on one port with Boost.Beast: GET /healthz, /api/sessions, the web client's
/// files from `web_root` (see http_routes.hpp),
/// GET /ws upgraded to the binary flatbuffers protocol. One io thread serialises all network
/// work; each connection gets a MemberLink (net/member_link.hpp) from the factory, which is given
/// the decoded client messages and writes back through the connection's ClientSocket. Every
/// refused frame gets an Error frame with its reason; a client that keeps abusing, or whose
/// send queue stalls past max_queue_bytes, is closed with the reason. Refused before the upgrade:
/// a foreign Origin (403), the connection caps (503), oversized requests (431, 413). Deadlines:
/// the request, the hello, every frame. Transport errors are logged (net/log.hpp).
class WsServer {
 public:
  /// `sessions`: the names /api/sessions and the status page list; `links`: makes each
  /// connection's MemberLink (must not return null).
  WsServer(std::vector<std::string> sessions, MemberLinkFactory links, NetConfig config);
  ~WsServer();
  WsServer(const WsServer&) = delete;
  WsServer& operator=(const WsServer&) = delete;

  /// Binds, listens and starts the io thread. Returns the bound port, or why it failed
  /// (kInvalidInput: the address; kIo: the TLS files, or the port cannot be bound).
  Result<unsigned short> start();

  /// Tells every client why (ServerShutdown), closes them, stops the io thread. Idempotent.
  void stop(const std::string& reason);

  std::size_t connections() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace flockxr::server
