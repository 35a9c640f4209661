#pragma once

// The open chunk of a writer: Message records appended uncompressed, each one's (log time,
// offset) noted per channel, and its time span. finish() compresses it into a Chunk record
// followed by its Message Index records, and describes both in a Chunk Index.

#include "common/core/result.hpp"
#include "mcap/compression.hpp"
#include "mcap/records.hpp"

#include <cstdint>
#include <map>
#include <span>
#include <utility>
#include <vector>

namespace flockxr::mcap {

/// A chunk being filled. Not thread-safe.
class ChunkBuilder {
 public:
  /// Appends a Message record to the chunk's uncompressed records.
  void add_message(std::uint16_t channel_id, std::uint32_t sequence, std::uint64_t log_time_ns,
                   std::uint64_t publish_time_ns, std::span<const std::uint8_t> data);
  /// True while no record was added since the last finish().
  bool empty() const { return records_.empty(); }
  /// Uncompressed size of the records so far [bytes].
  std::size_t size() const { return records_.size(); }
  /// Messages in the chunk.
  std::uint64_t message_count() const { return messages_; }
  /// Latest minus earliest log time of its messages [ns]; 0 with fewer than two.
  std::uint64_t duration_ns() const { return messages_ == 0 ? 0 : end_ - start_; }

  /// The finished chunk as bytes to append at file offset `offset` [bytes]: the Chunk record
  /// then one Message Index record per channel (entries sorted by log time, ties in file
  /// order), and its Chunk Index. Resets the builder for the next chunk.
  struct Finished {
    std::vector<std::uint8_t> bytes;  ///< Chunk record then Message Index records
    ChunkIndex index;                 ///< offsets relative to the file, from `offset`
    std::map<std::uint16_t, std::uint64_t> messages_per_channel;  ///< messages in this chunk
  };
  /// Compresses with `compression` through `compressor`; Error only if the compressor fails.
  Result<Finished> finish(Compression compression, Compressor& compressor, std::uint64_t offset);

 private:
  void note(std::uint16_t channel_id, std::uint64_t log_time_ns, std::uint64_t record_offset);
  std::vector<std::uint8_t> records_;
  std::vector<std::uint8_t> compressed_;
  std::map<std::uint16_t, std::vector<std::pair<std::uint64_t, std::uint64_t>>> index_;
  std::uint64_t messages_ = 0;
  std::uint64_t start_ = 0;
  std::uint64_t end_ = 0;
};

/// Message Index records rebuilt from a chunk's uncompressed `records`: per channel, sorted by
/// log time (ties in file order). Error when a record in it is truncated or malformed.
Result<std::map<std::uint16_t, MessageIndex>> index_chunk_records(std::span<const std::uint8_t> records);

}  // namespace flockxr::mcap
