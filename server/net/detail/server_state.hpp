#pragma once

// What the listener, the HTTP sessions and the WebSocket connections share: the stream types,
// the io_context, the open connections and the settings. Beast-heavy: included only by
// net/ws_server.cpp (through the other detail headers), the transport's one Beast translation
// unit (DEPENDENCIES.md: 35-45 s and about 1 GB each).

#include "net/connection_limits.hpp"
#include "net/http_routes.hpp"
#include "net/log.hpp"
#include "net/member_link.hpp"
#include "net/observed_stream.hpp"
#include "net/ws_server.hpp"
#include "protocol/messages.hpp"

#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/ssl.hpp>
#include <boost/beast/websocket.hpp>

#include <atomic>
#include <chrono>
#include <memory>
#include <mutex>
#include <set>
#include <string>

namespace flockxr::server::detail {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
using tcp = asio::ip::tcp;
/// Every socket reads through an ObservedStream (under TLS: record by record), and the
/// WebSocket through another (frame by frame), so a frame's deadline starts at its first byte.
using PlainStream = ObservedStream<beast::tcp_stream>;
using TlsStream = beast::ssl_stream<PlainStream>;

/// The socket's own layer under `s`.
inline PlainStream& raw_layer(PlainStream& s) { return s; }
inline PlainStream& raw_layer(TlsStream& s) { return s.next_layer(); }

inline std::chrono::steady_clock::duration seconds(double s) {
  return std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(s));
}

/// A transport error with the peer and where it happened; the ordinary ends of a connection
/// (the peer closed or reset it, our own close) only at debug level.
inline void log_transport(const std::string& peer, const char* where, beast::error_code ec) {
  const bool expected = ec == websocket::error::closed || ec == asio::error::eof || ec == http::error::end_of_stream ||
                        ec == asio::error::operation_aborted || ec == asio::error::connection_reset ||
                        ec == asio::error::broken_pipe || ec == asio::ssl::error::stream_truncated;
  const LogLevel level = expected ? LogLevel::kDebug : LogLevel::kInfo;
  if (!log_enabled(level)) return;
  log_line(level, peer + " " + where + ": " + ec.message());
}

/// What the server and a connection's ClientSocket know of a WebSocket connection, plain or TLS.
class Connection {
 public:
  virtual ~Connection() = default;
  /// Queues a frame for this client (io thread only).
  virtual void send(const protocol::Frame& frame) = 0;
  /// Says why and closes (io thread only).
  virtual void close_with(protocol::ErrorCode code, const std::string& reason) = 0;
  /// The member joined its session: the hello deadline is off (io thread only).
  virtual void joined() = 0;
  /// After the io thread stopped: tells the member link that the connection is gone.
  virtual void abandon() = 0;
};

/// The io_context, with the shutdown of its services in reach (execution_context keeps it
/// protected): the handlers still queued when the io thread stops hold their connections, the
/// connections hold Shared and Shared holds the io_context, so only shutting its services down
/// destroys those handlers and lets the connections go.
class IoContext : public asio::io_context {
 public:
  using asio::io_context::shutdown;
};

/// Shared by the io thread and the connections' ClientSockets.
struct Shared {
  IoContext ioc;
  NetConfig config;
  MemberLinkFactory links;
  WebContent web;
  std::mutex mutex;
  std::set<std::shared_ptr<Connection>> connections;
  ConnectionLimits limits{0, 0};  ///< WebSocket connections by remote address (io thread)
  std::shared_ptr<asio::ssl::context> tls;
  std::atomic<bool> stopping{false};
};

}  // namespace flockxr::server::detail
