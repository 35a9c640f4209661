#pragma once
// Plain POSIX sockets for the transport tests: requests and frames built by hand (malformed,
// oversized, dribbled), from a chosen loopback source address.

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace flockxr::test {

/// One TCP connection to 127.0.0.1:port from `source` (any 127.x.y.z), closed on destruction.
class RawSocket {
 public:
  RawSocket(unsigned short port, const char* source = "127.0.0.1");
  ~RawSocket();
  RawSocket(RawSocket&& other) noexcept : fd_(other.fd_), received_(std::move(other.received_)), eof_(other.eof_) { other.fd_ = -1; }
  RawSocket(const RawSocket&) = delete;
  RawSocket& operator=(const RawSocket&) = delete;

  bool connected() const { return fd_ >= 0; }
  /// Sends all of `bytes`; false when the connection is gone.
  bool send(const std::string& bytes);
  /// Reads what is there within `timeout`, appending to received(); true when the peer closed.
  bool poll(std::chrono::milliseconds timeout);
  /// Reads until `needle` is in received(), the peer closes, or `timeout` passes.
  bool await_text(const std::string& needle, std::chrono::milliseconds timeout);
  const std::string& received() const { return received_; }
  bool eof() const { return eof_; }
  void close();

 private:
  int fd_ = -1;
  std::string received_;
  bool eof_ = false;
};

/// A GET /ws upgrade request for Host 127.0.0.1:port with `extra` header lines ("Name: value\r\n").
std::string upgrade_request(unsigned short port, const std::string& extra = "");
/// The status code of the HTTP response at the start of `response`; none if there is none yet.
std::optional<int> status_of(const std::string& response);
/// A client WebSocket frame (masked) with `opcode` and `payload`.
std::string client_frame(std::uint8_t opcode, const std::string& payload);
/// One complete WebSocket frame from the server.
struct ServerFrame {
  std::uint8_t opcode = 0;
  std::string payload;
};
/// The complete server frames in `received` after the HTTP response, in order.
std::vector<ServerFrame> server_frames(const std::string& received);
/// Whether `received` (after the HTTP response) holds a WebSocket close frame from the server.
bool has_close_frame(const std::string& received);

}  // namespace flockxr::test
