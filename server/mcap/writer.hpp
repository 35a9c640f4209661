#pragma once

// Writes an indexed MCAP file (foxglove/mcap specification, version 0): messages in
// compressed chunks, each followed by its message indexes; schemas, channels, attachments and
// metadata in the data section outside chunks, handed to the OS at once, so that a file torn by
// a crash holds them before any chunk that uses them (see recover()); close() adds the
// summary (schemas, channels, statistics, chunk/attachment/metadata indexes, summary offsets)
// and the footer.

#include "common/core/result.hpp"
#include "mcap/chunk_builder.hpp"
#include "mcap/compression.hpp"
#include "mcap/file_io.hpp"
#include "mcap/records.hpp"
#include "mcap/summary.hpp"

#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>

namespace flockxr::mcap {

/// How a Writer lays out its file.
struct WriterOptions {
  std::string profile;                    ///< Header profile: "" or a well-known one such as "ros2"
  std::string library = "flockxr";        ///< Header library: the writer's name (and version)
  Compression compression = Compression::kZstd;  ///< of every chunk (zstd at level 1, lz4 frame, or none)
  std::size_t chunk_size_bytes = 1 << 20; ///< a chunk closes when its uncompressed records reach this [bytes]
  std::uint64_t chunk_max_duration_ns = 1'000'000'000;  ///< ... or when its log-time span reaches this [ns]; 0: no limit
};

/// An MCAP file being written. Not thread-safe: one owner calls it.
///
/// Every write error (ENOSPC, EIO, EFBIG) is returned as an Error "<path>: write failed: <strerror>";
/// the file is cut back to its last whole record, and every later call returns that same Error
/// (nothing more is added). Errors in the arguments (an unknown channel) are returned without
/// that effect.
class Writer {
 public:
  /// Creates (or truncates) `path` and writes the magic and the Header.
  static Result<std::unique_ptr<Writer>> open(const std::string& path, WriterOptions options);
  /// Closes the file as close() does if that has not happened and no write failed (its error is
  /// lost then: call close() to see it).
  ~Writer();
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  /// Adds a Schema (written at once) and returns its id (1, 2, ...). An identical schema added
  /// before returns that one's id. `encoding`: "flatbuffer", "ros2msg", "ros2idl", "" (none:
  /// `data` then empty); `data`: the schema (e.g. a binary flatbuffers schema, .bfbs).
  Result<std::uint16_t> add_schema(const std::string& name, const std::string& encoding, std::span<const std::uint8_t> data);
  /// Adds a Channel (written at once) and returns its id (1, 2, ...). `schema_id`: 0 (none) or an
  /// id from add_schema(); `message_encoding`: "flatbuffer", "cdr", "json"... An identical channel
  /// added before returns that one's id.
  Result<std::uint16_t> add_channel(const std::string& topic, const std::string& message_encoding, std::uint16_t schema_id,
                                    const std::map<std::string, std::string>& metadata = {});
  /// Adds a message on `channel_id` to the open chunk, with the channel's next sequence number
  /// (0, 1, ... per channel). Log times [ns] may go back a little: a chunk records the min and max,
  /// its message indexes are sorted by log time. Closes the chunk (written to the OS) when it
  /// reaches chunk_size_bytes or spans chunk_max_duration_ns. `publish_time_ns` [ns]: when the
  /// message was published (the log time when unknown).
  Result<void> write(std::uint16_t channel_id, std::uint64_t log_time_ns, std::uint64_t publish_time_ns,
                     std::span<const std::uint8_t> data);
  /// Adds an Attachment (with its CRC), written at once outside chunks. `media_type`: e.g.
  /// "application/yaml"; `log_time_ns` [ns]; its create time is set equal to it.
  Result<void> add_attachment(const std::string& name, const std::string& media_type, std::uint64_t log_time_ns,
                              std::span<const std::uint8_t> data);
  /// Adds a Metadata record (name and key/value pairs), written at once outside chunks.
  Result<void> add_metadata(const std::string& name, const std::map<std::string, std::string>& entries);
  /// Closes the open chunk (if any) and writes it and its message indexes to the OS (write(2):
  /// a kill -9 afterwards keeps them; no fsync).
  Result<void> flush();
  /// flush(), then the Data End (with the data section's CRC), the summary section, the summary
  /// offsets, the Footer and the magic; closes the file. Later calls return an Error (kRefused),
  /// a second close() returns the first one's result.
  Result<void> close();

  /// Size of the file so far: everything handed to the OS [bytes].
  std::uint64_t bytes_written() const { return file_.size(); }
  /// Uncompressed bytes in the open chunk, not yet in the file [bytes].
  std::uint64_t buffered_bytes() const { return chunk_.size(); }
  /// The statistics so far (messages of the open chunk not included).
  const Statistics& statistics() const { return summary_.statistics(); }
  /// The path given to open().
  const std::string& path() const { return file_.path(); }

 private:
  Writer(OutputFile file, WriterOptions options);
  /// The sticky error or "closed", if the writer can no longer write.
  std::optional<Error> unusable() const;
  Result<void> close_chunk();
  Result<void> fail(const Error& e);

  OutputFile file_;
  WriterOptions options_;
  SummaryBuilder summary_;
  ChunkBuilder chunk_;
  Compressor compressor_;
  std::map<std::uint16_t, std::uint32_t> next_sequence_;
  std::vector<std::uint8_t> scratch_;
  std::optional<Error> failed_;
  bool closed_ = false;
};

}  // namespace flockxr::mcap
