#pragma once
// What the tests over real sockets do with the blocking protocol client: wait for a frame of
// one type, and say hello to the paper session.

#include "protocol/messages.hpp"
#include "protocol/server_frames.hpp"
#include "ws_client.hpp"

#include "flockxr_generated.h"

#include <chrono>
#include <string>
#include <vector>

namespace flockxr::test {

/// The next frame of `type` within `timeout` (its bytes kept in `keep`, which the returned
/// envelope points into), or null when the time passes, the server closes the connection or
/// sends a frame that decode_server_frame refuses (a server bug: no test reads such bytes).
inline const wire::Envelope* await(client::WsClient& c, wire::Message type, std::vector<std::uint8_t>& keep,
                                   std::chrono::milliseconds timeout = std::chrono::milliseconds(3000)) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < end) {
    auto f = c.receive(std::chrono::milliseconds(100));
    if (!f) {
      if (c.closed()) return nullptr;
      continue;
    }
    keep = std::move(*f);
    if (!protocol::decode_server_frame(keep).ok()) return nullptr;
    const auto* e = wire::GetEnvelope(keep.data());
    if (e->message_type() == type) return e;
  }
  return nullptr;
}

/// A hello to the session "paper" as `role` with `token`, named "test".
inline protocol::Hello hello(session::Role role, const std::string& token) {
  protocol::Hello h;
  h.session = "paper";
  h.role = role;
  h.token = token;
  h.name = "test";
  return h;
}

}  // namespace flockxr::test
