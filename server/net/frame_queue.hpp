#pragma once

#include "protocol/messages.hpp"

#include <cstddef>
#include <deque>
#include <optional>

namespace flockxr::server {

/// Send priority of a frame: control replies and status go before state, state before map.
enum class FrameClass {
  kControl,  ///< welcome, errors, control status, pong: never dropped, always first
  kState,    ///< team state and plans: only the newest of each kind is kept
  kMap,      ///< snapshots and deltas: in order, never merged
};

/// One client's outgoing frames, bounded in bytes. Pure (no Beast): the connection pops the
/// next frame whenever its previous write finished.
class FrameQueue {
 public:
  explicit FrameQueue(std::size_t max_bytes = 8u << 20) : max_bytes_(max_bytes) {}

  /// Queues `frame`; a state frame replaces a pending one of the same `kind` (the message
  /// type). Returns false when the queue is over its byte limit (the client is too slow).
  bool push(FrameClass cls, int kind, protocol::Frame frame);
  /// The next frame to write, by class priority; none when empty.
  std::optional<protocol::Frame> pop();

  std::size_t bytes() const { return bytes_; }
  bool empty() const { return control_.empty() && state_.empty() && map_.empty(); }

 private:
  struct Entry {
    int kind;
    protocol::Frame frame;
  };
  std::size_t max_bytes_;
  std::size_t bytes_ = 0;
  std::deque<Entry> control_, state_, map_;
};

}  // namespace flockxr::server
