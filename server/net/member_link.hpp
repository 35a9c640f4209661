#pragma once

// The narrow seam between the transport (WsServer) and what speaks for a browser in the
// session (actors/session/member_gateway.hpp): no actor, no socket type on either side.

#include "protocol/messages.hpp"

#include <functional>
#include <memory>
#include <string>

namespace flockxr::server {

/// One browser's connection as the session side sees it. Every call is thread-safe: it posts to
/// the transport's io thread and holds the connection weakly, so a call after the close does nothing.
class ClientSocket {
 public:
  virtual ~ClientSocket() = default;
  /// Queues a frame for this client (dropped past its queue limit: the client is then closed).
  virtual void send(protocol::Frame frame) = 0;
  /// Sends an Error frame with `code` and `reason`, then closes the connection.
  virtual void close_with(protocol::ErrorCode code, std::string reason) = 0;
  /// The member joined its session: the hello deadline (NetConfig::hello_timeout_s) is off.
  virtual void joined() = 0;
};

/// What the transport hands one connection's decoded client messages to. Called on the io
/// thread only, in the order the frames arrived; must not block.
class MemberLink {
 public:
  virtual ~MemberLink() = default;
  /// A client frame that passed the edge's checks (size, rate, decoding).
  virtual void on_message(protocol::ClientMessage message) = 0;
  /// The connection is gone (closed by either side, or the server stopped); called once, last.
  virtual void on_closed() = 0;
};

/// Makes the link for a new WebSocket connection, given the socket it writes to (io thread).
using MemberLinkFactory = std::function<std::unique_ptr<MemberLink>(std::shared_ptr<ClientSocket> socket)>;

}  // namespace flockxr::server
