#pragma once

// Reads an indexed, closed MCAP file through its summary: schemas, channels, statistics, and per
// channel every message's (log time, chunk, offset) from the message indexes, so that a replay
// seeks to any time with a binary search and reads one message by decompressing one chunk
// (kept in a small LRU cache, its CRC checked once). Every length and offset read from the file
// is checked against the file before it is used: a hostile file gives an Error, never a crash or
// an allocation larger than the file (or than kMaxChunkBytes for a chunk).

#include "common/core/result.hpp"
#include "mcap/compression.hpp"
#include "mcap/file_io.hpp"
#include "mcap/records.hpp"

#include <cstddef>
#include <cstdint>
#include <functional>
#include <list>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace flockxr::mcap {

/// An attachment as read back: name, media type, log and create times [ns], data.
using AttachmentInfo = Attachment;

/// Where one message is: its channel and log time, the chunk (an index into
/// Reader::chunk_indexes()) and its offset in that chunk's uncompressed records [bytes].
struct MessageRef {
  std::uint16_t channel_id = 0;
  std::uint64_t log_time_ns = 0;  ///< [ns]
  std::size_t chunk = 0;          ///< index into Reader::chunk_indexes()
  std::uint64_t offset = 0;       ///< in the chunk's uncompressed records [bytes]
  bool operator==(const MessageRef&) const = default;
};

/// An open MCAP file. Not thread-safe (read() fills the chunk cache): one owner calls it.
class Reader {
 public:
  /// Decompressed chunks kept by default (8 chunks of the writer's default 1 MiB: 8 MiB).
  static constexpr std::size_t kDefaultCacheChunks = 8;
  /// Most decompressed bytes the cache keeps beside the newest chunk [bytes] (64 MiB).
  static constexpr std::uint64_t kCacheBytes = std::uint64_t{64} << 20;

  /// Opens `path` and reads its summary and message indexes (one read per chunk). A file without
  /// Footer or summary (torn by a crash, or written unindexed) is an Error (kInvalidInput) that
  /// says so and names recover(); a missing file is kNotFound. `cache_chunks` (at least 1): how
  /// many decompressed chunks read() keeps (within kCacheBytes).
  static Result<std::unique_ptr<Reader>> open(const std::string& path, std::size_t cache_chunks = kDefaultCacheChunks);

  /// The Header (profile, library).
  const Header& header() const { return header_; }
  /// The schemas, by id.
  const std::map<std::uint16_t, SchemaInfo>& schemas() const { return schemas_; }
  /// The channels, by id.
  const std::map<std::uint16_t, ChannelInfo>& channels() const { return channels_; }
  /// The file's Statistics record (computed from the indexes when it has none).
  const Statistics& statistics() const { return statistics_; }
  /// The id of the first channel (lowest id) on `topic`; none if there is no such channel.
  std::optional<std::uint16_t> channel_by_topic(const std::string& topic) const;
  /// Every message of `channel_id`, sorted by log time (ties in file order); empty for an
  /// unknown channel. Seek with std::lower_bound on log_time_ns.
  const std::vector<MessageRef>& index(std::uint16_t channel_id) const;
  /// The Chunk Index records, in the summary's order (MessageRef::chunk indexes this).
  const std::vector<ChunkIndex>& chunk_indexes() const { return chunks_; }

  /// The message `ref` points at. Decompresses its chunk unless cached, checking the chunk's
  /// CRC then. Error for a ref that points at no message of its channel, or a corrupt chunk.
  Result<Message> read(const MessageRef& ref);
  /// Calls `visit` with every message of every channel whose log time is in [start_ns, end_ns)
  /// [ns], in log-time order (ties in file order), until `visit` returns false. Error if a
  /// chunk cannot be read (the messages before it were visited).
  Result<void> read_messages(std::uint64_t start_ns, std::uint64_t end_ns,
                             const std::function<bool(const Message&)>& visit);
  /// Every attachment (its CRC checked), in the summary's order.
  Result<std::vector<AttachmentInfo>> attachments();
  /// Every metadata record, in the summary's order.
  Result<std::vector<MetadataInfo>> metadata();
  /// The file's size [bytes].
  std::uint64_t file_size() const { return file_.size(); }

 private:
  Reader(InputFile file, std::size_t cache_chunks);
  Result<void> read_summary();
  Result<void> read_message_indexes();
  /// The content of the record `opcode` that fills [offset, offset + length) of the data section.
  Result<std::vector<std::uint8_t>> read_record(std::uint64_t offset, std::uint64_t length, Opcode opcode) const;
  Result<std::shared_ptr<const std::vector<std::uint8_t>>> chunk(std::size_t i);

  InputFile file_;
  std::size_t cache_chunks_;
  Header header_;
  std::uint64_t data_end_ = 0;  // where the data section ends (the summary's start) [bytes]
  std::map<std::uint16_t, SchemaInfo> schemas_;
  std::map<std::uint16_t, ChannelInfo> channels_;
  std::optional<Statistics> stats_record_;
  Statistics statistics_;
  std::vector<ChunkIndex> chunks_;
  std::vector<AttachmentIndex> attachment_indexes_;
  std::vector<MetadataIndex> metadata_indexes_;
  std::map<std::uint16_t, std::vector<MessageRef>> index_;
  Decompressor decompressor_;
  std::list<std::pair<std::size_t, std::shared_ptr<const std::vector<std::uint8_t>>>> cache_;  // most recent first
  std::uint64_t cached_bytes_ = 0;
};

}  // namespace flockxr::mcap
