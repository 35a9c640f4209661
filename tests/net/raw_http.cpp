#include "raw_http.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>

namespace flockxr::test {

RawSocket::RawSocket(unsigned short port, const char* source) {
  fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd_ < 0) return;
  sockaddr_in from{};
  from.sin_family = AF_INET;
  ::inet_pton(AF_INET, source, &from.sin_addr);
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_port = htons(port);
  ::inet_pton(AF_INET, "127.0.0.1", &to.sin_addr);
  if (::bind(fd_, reinterpret_cast<sockaddr*>(&from), sizeof from) != 0 ||
      ::connect(fd_, reinterpret_cast<sockaddr*>(&to), sizeof to) != 0)
    close();
}

RawSocket::~RawSocket() { close(); }

void RawSocket::close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

bool RawSocket::send(const std::string& bytes) {
  std::size_t sent = 0;
  while (fd_ >= 0 && sent < bytes.size()) {
    const auto n = ::send(fd_, bytes.data() + sent, bytes.size() - sent, MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    sent += static_cast<std::size_t>(n);
  }
  return fd_ >= 0;
}

bool RawSocket::poll(std::chrono::milliseconds timeout) {
  if (fd_ < 0 || eof_) return true;
  pollfd p{fd_, POLLIN, 0};
  if (::poll(&p, 1, static_cast<int>(timeout.count())) <= 0) return false;
  char buffer[4096];
  const auto n = ::recv(fd_, buffer, sizeof buffer, 0);
  if (n <= 0) {
    eof_ = true;  // closed or reset
    return true;
  }
  received_.append(buffer, static_cast<std::size_t>(n));
  return false;
}

bool RawSocket::await_text(const std::string& needle, std::chrono::milliseconds timeout) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (received_.find(needle) == std::string::npos && !eof_ && std::chrono::steady_clock::now() < end)
    poll(std::chrono::milliseconds(20));
  return received_.find(needle) != std::string::npos;
}

std::string upgrade_request(unsigned short port, const std::string& extra) {
  return "GET /ws HTTP/1.1\r\nHost: 127.0.0.1:" + std::to_string(port) +
         "\r\nUpgrade: websocket\r\nConnection: Upgrade\r\nSec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\n"
         "Sec-WebSocket-Version: 13\r\n" + extra + "\r\n";
}

std::optional<int> status_of(const std::string& response) {
  if (response.size() < 12 || response.compare(0, 9, "HTTP/1.1 ") != 0) return std::nullopt;
  return std::stoi(response.substr(9, 3));
}

std::string client_frame(std::uint8_t opcode, const std::string& payload) {
  std::string out;
  out.push_back(static_cast<char>(0x80 | opcode));
  if (payload.size() < 126) {
    out.push_back(static_cast<char>(0x80 | payload.size()));
  } else {
    out.push_back(static_cast<char>(0x80 | 126));
    out.push_back(static_cast<char>(payload.size() >> 8));
    out.push_back(static_cast<char>(payload.size() & 0xff));
  }
  const char mask[4] = {0x11, 0x22, 0x33, 0x44};
  out.append(mask, 4);
  for (std::size_t i = 0; i < payload.size(); ++i) out.push_back(static_cast<char>(payload[i] ^ mask[i % 4]));
  return out;
}

std::vector<ServerFrame> server_frames(const std::string& received) {
  std::vector<ServerFrame> frames;
  const auto body = received.find("\r\n\r\n");
  if (body == std::string::npos) return frames;
  // Walk the server's (unmasked) frames after the handshake.
  std::size_t at = body + 4;
  while (at + 2 <= received.size()) {
    const auto opcode = static_cast<std::uint8_t>(static_cast<std::uint8_t>(received[at]) & 0x0f);
    std::size_t length = static_cast<std::uint8_t>(received[at + 1]) & 0x7f;
    std::size_t header = 2;
    if (length == 126) {
      if (at + 4 > received.size()) break;
      length = (static_cast<std::uint8_t>(received[at + 2]) << 8) | static_cast<std::uint8_t>(received[at + 3]);
      header = 4;
    } else if (length == 127) {
      if (at + 10 > received.size()) break;
      length = 0;
      for (std::size_t i = 0; i < 8; ++i) length = (length << 8) | static_cast<std::uint8_t>(received[at + 2 + i]);
      header = 10;
    }
    if (at + header + length > received.size()) break;
    frames.push_back({opcode, received.substr(at + header, length)});
    at += header + length;
  }
  return frames;
}

bool has_close_frame(const std::string& received) {
  for (const auto& f : server_frames(received))
    if (f.opcode == 0x8) return true;
  return false;
}

}  // namespace flockxr::test
