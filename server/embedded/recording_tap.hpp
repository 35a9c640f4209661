#pragma once

#include "recording/session_recorder.hpp"
#include "session/session_observer.hpp"

#include <memory>

namespace flockxr::server {

/// A session's observer that records what it sees (SessionConfig::observer): the session's
/// thread only queues, the recorder's own thread writes.
class RecordingTap final : public actors::SessionObserver {
 public:
  explicit RecordingTap(std::shared_ptr<recording::SessionRecorder> recorder) : recorder_(std::move(recorder)) {}
  void broadcast(const protocol::Frame& frame) override { recorder_->frame(frame); }
  void map_snapshot(const protocol::Frame& frame) override { recorder_->frame(frame); }
  void command(const protocol::RecordedCommand& command) override { recorder_->command(command); }

 private:
  std::shared_ptr<recording::SessionRecorder> recorder_;
};

}  // namespace flockxr::server
