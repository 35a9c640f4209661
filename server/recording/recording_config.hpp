#pragma once

#include <cstdint>
#include <string>

namespace flockxr::recording {

/// How chunks of a recording are compressed (both from Debian: libzstd, liblz4).
enum class ChunkCompression { kZstd, kLz4, kNone };

/// A session's recording (`record:` in the server's YAML, `--record DIR` on the command line).
struct RecordingConfig {
  bool enabled = false;
  /// Where the files go: <directory>/<session>_<UTC start, YYYYMMDDTHHMMSSZ>.mcap.
  std::string directory = "recordings";
  /// Recording stops (the file closed and complete, the session going on) at this size [bytes].
  std::uint64_t max_bytes = 4ull << 30;
  ChunkCompression compression = ChunkCompression::kZstd;
  /// A map snapshot this often [s]: a seek rebuilds the map from the last one before it.
  double snapshot_period_s = 10.0;
  /// At most this much waits between the session and the disk [bytes]; beyond, messages are
  /// dropped and counted (the file says how many), never the session slowed.
  std::size_t max_queue_bytes = 64u << 20;
  /// A chunk goes to the disk at least this often [s]: what a kill -9 can lose.
  double flush_period_s = 1.0;
};

/// "zstd", "lz4", "none"; false for anything else.
bool parse_compression(const std::string& name, ChunkCompression& out);
const char* to_string(ChunkCompression c);

}  // namespace flockxr::recording
