#pragma once

#include "common/core/result.hpp"
#include "protocol/messages.hpp"
#include "recording/recording_config.hpp"

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <variant>
#include <vector>

namespace flockxr::recording {

/// What a recording holds beside the session's messages.
struct RecordingInfo {
  std::string session;
  /// The scenario with its `base:` chain merged in: one self-contained YAML file (attachment
  /// scenario.yaml), which `flockxr-experiment --from-recording` reads back.
  std::string scenario_yaml;
  std::string scenario_path;  ///< where it was read from (metadata)
  /// The server's settings (metadata "server_config"); never a secret (tokens appear as "set").
  std::map<std::string, std::string> server_config;
};

/// How a recording went.
struct RecorderCounters {
  std::uint64_t messages_written = 0;
  std::uint64_t messages_dropped = 0;  ///< refused because the queue to the disk was full
  std::uint64_t bytes_written = 0;     ///< the file's size [bytes]
};

/// Records one session run to an MCAP file, off the session's path: the calls below stamp the
/// message with the wall clock, queue it and return (no encoding, compression or disk access on
/// the caller's thread); one writer thread of the recorder's own encodes, compresses (chunks of
/// at most 1 s) and writes. Memory is bounded (RecordingConfig::max_queue_bytes: beyond it
/// messages are dropped and counted). A write error or the size limit stops the recording: the
/// file is closed as far as it can be, `on_stopped` hears why, and later calls are ignored.
/// Thread-safe.
class SessionRecorder {
 public:
  /// Creates `config.directory`, opens <directory>/<session>_<UTC start>.mcap and writes its
  /// schemas, channels, metadata and the scenario; starts the writer thread.
  static Result<std::unique_ptr<SessionRecorder>> start(const RecordingConfig& config, const RecordingInfo& info);
  ~SessionRecorder();
  SessionRecorder(const SessionRecorder&) = delete;
  SessionRecorder& operator=(const SessionRecorder&) = delete;

  /// A frame the session broadcast or a map snapshot; its topic follows from its kind.
  void frame(const protocol::Frame& frame);
  /// A member's command and what became of it (topic /flockxr/commands).
  void command(const protocol::RecordedCommand& command);
  /// A sample of the drone link as it crossed DDS: `topic` as ROS 2 names it, `type` its ROS 2
  /// type ("nav_msgs/msg/Odometry"), `definition` its ros2msg text, `cdr` the encapsulated CDR.
  void link_sample(std::string topic, std::string type, std::string definition, std::uint64_t unix_ns,
                   std::vector<std::uint8_t> cdr);

  /// Called once, from the writer thread, when the recording stops before stop() (why); set it
  /// before messages flow.
  void on_stopped(std::function<void(const std::string& reason)> callback);
  /// Writes what is queued and closes the file (summary, footer). Idempotent.
  void stop();

  const std::string& path() const { return path_; }
  RecorderCounters counters() const;

  struct Impl;

 private:
  SessionRecorder(std::string path, std::unique_ptr<Impl> impl);

  std::string path_;
  std::unique_ptr<Impl> impl_;
};

/// The file name a recording of `session` started at `unix_ns` gets:
/// "<session>_<YYYYMMDDTHHMMSSZ>.mcap", the session's name kept to [A-Za-z0-9_-].
std::string recording_file_name(const std::string& session, std::uint64_t unix_ns);

}  // namespace flockxr::recording
