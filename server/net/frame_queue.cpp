#include "net/frame_queue.hpp"

namespace flockxr::server {

bool FrameQueue::push(FrameClass cls, int kind, protocol::Frame frame) {
  if (!frame) return true;
  const std::size_t size = frame->size();
  if (cls == FrameClass::kState) {
    for (auto& e : state_) {
      if (e.kind != kind) continue;
      bytes_ = bytes_ - e.frame->size() + size;
      e.frame = std::move(frame);
      return bytes_ <= max_bytes_;
    }
  }
  auto& q = cls == FrameClass::kControl ? control_ : (cls == FrameClass::kState ? state_ : map_);
  q.push_back({kind, std::move(frame)});
  bytes_ += size;
  return bytes_ <= max_bytes_;
}

std::optional<protocol::Frame> FrameQueue::pop() {
  for (auto* q : {&control_, &state_, &map_}) {
    if (q->empty()) continue;
    protocol::Frame f = std::move(q->front().frame);
    q->pop_front();
    bytes_ -= f->size();
    return f;
  }
  return std::nullopt;
}

}  // namespace flockxr::server
