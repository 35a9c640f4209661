#pragma once

#include "common/core/result.hpp"
#include "protocol/messages.hpp"

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace flockxr::mcap {
class Reader;
}

namespace flockxr::replay {

/// A recorded frame and when it was recorded [ns since 1970].
struct TimedFrame {
  std::uint64_t unix_ns = 0;
  protocol::Frame frame;
};

/// A recording (server/recording) read for replay: what the session's members saw at any
/// moment and in any interval, from the recording's indexes (no pass over the whole file).
/// Times are the recording's log times [ns since 1970]. Not thread-safe (one owner).
class ReplayTimeline {
 public:
  /// Opens an indexed recording; a torn one is refused with the hint to recover it.
  static Result<std::unique_ptr<ReplayTimeline>> open(const std::string& path);
  ~ReplayTimeline();
  ReplayTimeline(const ReplayTimeline&) = delete;
  ReplayTimeline& operator=(const ReplayTimeline&) = delete;

  /// The first and last message's log time [ns since 1970].
  std::uint64_t start_ns() const { return start_ns_; }
  std::uint64_t end_ns() const { return end_ns_; }
  /// The recorded session's name (metadata "flockxr"; the file's stem when absent).
  const std::string& session() const { return session_; }

  /// What a viewer needs to see the session as it was at `unix_ns`: the map rebuilt from the
  /// last snapshot at or before it and the deltas after it (one OccupancySnapshot frame, whose
  /// version lands in `map_version`; an empty one before the first snapshot), then the last
  /// goal, control status, members, plan (an empty one before the first) and team state
  /// recorded at or before it.
  Result<std::vector<protocol::Frame>> state_at(std::uint64_t unix_ns, std::uint64_t& map_version);

  /// Every broadcast frame recorded in (after_ns, until_ns], in recording order. `map_version`
  /// is the viewer's map version (from state_at's snapshot and the deltas since), updated
  /// here: a recorded map snapshot is handed out only where the deltas do not chain from it
  /// (the live session broadcast those too; the periodic ones are for seeking).
  Result<std::vector<TimedFrame>> frames_between(std::uint64_t after_ns, std::uint64_t until_ns,
                                                 std::uint64_t& map_version);

  /// The session's clock (TeamState.time_s) at `unix_ns` [s], from the last team state before
  /// it (0 before the first).
  double session_time_at(std::uint64_t unix_ns);

  struct Channels;

 private:
  ReplayTimeline(std::unique_ptr<mcap::Reader> reader, std::unique_ptr<Channels> channels);

  std::unique_ptr<mcap::Reader> reader_;
  std::unique_ptr<Channels> channels_;
  std::uint64_t start_ns_ = 0, end_ns_ = 0;
  std::string session_;
  double resolution_m_ = 0.1;  ///< the recorded map's voxel edge [m] (its first snapshot's)
};

}  // namespace flockxr::replay
