#pragma once

#include "common/core/result.hpp"
#include "protocol/messages.hpp"

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace flockxr::client {

/// A blocking WebSocket client of the FlockXR protocol (Boost.Beast), for the headless client
/// and the integration tests. Not thread-safe: one thread uses it.
class WsClient {
 public:
  WsClient();
  ~WsClient();
  WsClient(const WsClient&) = delete;
  WsClient& operator=(const WsClient&) = delete;

  /// Connects to ws://host:port/path (wss:// with `tls`; the server's certificate is not
  /// verified: the server's own self-signed one is the usual case), or says why it failed (kIo).
  /// Without `tls`, a handshake that got no HTTP answer (a reset, an end of
  /// stream, bytes that are not HTTP) says that the server may speak TLS and that --tls exists.
  Result<void> connect(const std::string& host, unsigned short port, const std::string& path = "/ws", bool tls = false);
  /// Sends one binary frame (raw bytes: tests send malformed ones too).
  std::string send(const std::vector<std::uint8_t>& bytes);
  std::string send(const protocol::ClientMessage& message);
  /// The next frame within `timeout`; none on timeout or when the connection closed.
  std::optional<std::vector<std::uint8_t>> receive(std::chrono::milliseconds timeout);
  /// True once the server closed the connection.
  bool closed() const;
  void close();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace flockxr::client
