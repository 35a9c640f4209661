#pragma once

// What the summary section of a file will hold, gathered while its data section is written:
// the schemas and channels, one Chunk/Attachment/Metadata Index per record, and the
// statistics. encode_tail() turns it into the file's end: Data End, the summary section grouped
// by opcode, the Summary Offset section, the Footer and the closing magic.

#include "mcap/records.hpp"

#include <cstdint>
#include <map>
#include <vector>

namespace flockxr::mcap {

/// The summary of a file being written. Not thread-safe.
class SummaryBuilder {
 public:
  /// Notes a schema (the last one with an id wins; ids are unique in a valid file).
  void add_schema(const SchemaInfo& schema);
  /// Notes a channel; it counts in the statistics with its messages (0 until a chunk has some).
  void add_channel(const ChannelInfo& channel);
  /// Notes a chunk written to the data section and how many messages per channel it holds.
  void add_chunk(const ChunkIndex& index, const std::map<std::uint16_t, std::uint64_t>& messages_per_channel);
  /// Notes an attachment written to the data section.
  void add_attachment(const AttachmentIndex& index);
  /// Notes a metadata record written to the data section.
  void add_metadata(const MetadataIndex& index);

  /// True if a schema with `id` was noted.
  bool has_schema(std::uint16_t id) const { return schemas_.contains(id); }
  /// True if a channel with `id` was noted.
  bool has_channel(std::uint16_t id) const { return channels_.contains(id); }
  /// The schemas noted so far, by id.
  const std::map<std::uint16_t, SchemaInfo>& schemas() const { return schemas_; }
  /// The channels noted so far, by id.
  const std::map<std::uint16_t, ChannelInfo>& channels() const { return channels_; }
  /// The statistics so far.
  const Statistics& statistics() const { return stats_; }

  /// The bytes that end a file whose data section ends at `data_end_offset` [bytes from file
  /// start] with CRC32 `data_section_crc` of bytes [0, data_end_offset): a Data End record, the
  /// summary section (Schema, Channel, Statistics, Chunk Index, Attachment Index, Metadata Index
  /// groups), one Summary Offset per group, the Footer (with the summary CRC) and the magic.
  std::vector<std::uint8_t> encode_tail(std::uint64_t data_end_offset, std::uint32_t data_section_crc) const;

 private:
  std::map<std::uint16_t, SchemaInfo> schemas_;
  std::map<std::uint16_t, ChannelInfo> channels_;
  std::vector<ChunkIndex> chunks_;
  std::vector<AttachmentIndex> attachments_;
  std::vector<MetadataIndex> metadata_;
  Statistics stats_;
};

}  // namespace flockxr::mcap
