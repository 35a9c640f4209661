#include "net/frame_queue.hpp"

#include <doctest/doctest.h>

using flockxr::protocol::Frame;
using flockxr::server::FrameClass;
using flockxr::server::FrameQueue;

namespace {
Frame frame(std::uint8_t tag, std::size_t size = 10) {
  return std::make_shared<const std::vector<std::uint8_t>>(size, tag);
}
}  // namespace

TEST_CASE("control frames go first, then state, then map frames in order") {
  FrameQueue q;
  q.push(FrameClass::kMap, 5, frame(1));
  q.push(FrameClass::kState, 1, frame(2));
  q.push(FrameClass::kMap, 6, frame(3));
  q.push(FrameClass::kControl, 9, frame(4));
  CHECK((*q.pop())->front() == 4);
  CHECK((*q.pop())->front() == 2);
  CHECK((*q.pop())->front() == 1);
  CHECK((*q.pop())->front() == 3);
  CHECK_FALSE(q.pop().has_value());
  CHECK(q.bytes() == 0);
}

TEST_CASE("only the newest state frame of a kind waits") {
  FrameQueue q;
  for (std::uint8_t i = 0; i < 100; ++i) q.push(FrameClass::kState, 1, frame(i));
  q.push(FrameClass::kState, 2, frame(200));
  CHECK(q.bytes() == 20);
  CHECK((*q.pop())->front() == 99);
  CHECK((*q.pop())->front() == 200);
  CHECK(q.empty());
}

TEST_CASE("a queue over its byte bound says so") {
  FrameQueue q(100);
  CHECK(q.push(FrameClass::kMap, 5, frame(1, 60)));
  CHECK_FALSE(q.push(FrameClass::kMap, 5, frame(2, 60)));
  CHECK(q.push(FrameClass::kState, 1, frame(3, 0)) == false);  // still over
}
