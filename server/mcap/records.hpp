#pragma once

// MCAP's records (specification version 0, foxglove/mcap website/docs/spec): their fields, and
// their encoding to and decoding from bytes. Encoders append `<opcode><uint64 length><content>`;
// decoders take a record's content (after opcode and length), check every length against it,
// ignore unknown trailing fields (the spec lets records grow) and return an Error for anything
// malformed. No I/O here.

#include "common/core/result.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace flockxr::mcap {

/// The 8 magic bytes that begin and end every MCAP file (major version '0').
inline constexpr std::array<std::uint8_t, 8> kMagic = {0x89, 'M', 'C', 'A', 'P', 0x30, '\r', '\n'};
/// Size of a record's opcode and content length prefix [bytes].
inline constexpr std::size_t kRecordPrefixBytes = 9;
/// Size of a Footer record including its prefix [bytes].
inline constexpr std::size_t kFooterRecordBytes = kRecordPrefixBytes + 8 + 8 + 4;
/// Size of a DataEnd record including its prefix [bytes].
inline constexpr std::size_t kDataEndRecordBytes = kRecordPrefixBytes + 4;

/// Record opcodes of the specification (0x80-0xFF are private records, 0 is invalid).
enum class Opcode : std::uint8_t {
  kHeader = 0x01,
  kFooter = 0x02,
  kSchema = 0x03,
  kChannel = 0x04,
  kMessage = 0x05,
  kChunk = 0x06,
  kMessageIndex = 0x07,
  kChunkIndex = 0x08,
  kAttachment = 0x09,
  kAttachmentIndex = 0x0A,
  kStatistics = 0x0B,
  kMetadata = 0x0C,
  kMetadataIndex = 0x0D,
  kSummaryOffset = 0x0E,
  kDataEnd = 0x0F,
};

/// Chunk compression: "" (none), "zstd", "lz4" (LZ4 frame format), the well-known values.
enum class Compression { kNone, kZstd, kLz4 };
/// The Chunk record's `compression` string of `c` ("", "zstd", "lz4").
std::string_view compression_name(Compression c);
/// The Compression named `name`; none for a name this library does not handle (e.g. "bz2").
std::optional<Compression> parse_compression(std::string_view name);

/// Header (op 0x01): the first record after the leading magic.
struct Header {
  std::string profile;  ///< "" or a well-known profile such as "ros2"
  std::string library;  ///< the writer's name and version, free-form
};

/// Footer (op 0x02): the last record before the trailing magic.
struct Footer {
  std::uint64_t summary_start = 0;         ///< offset of the summary section's first record [bytes from file start]; 0: none
  std::uint64_t summary_offset_start = 0;  ///< offset of the first Summary Offset record [bytes]; 0: none
  std::uint32_t summary_crc = 0;           ///< CRC32 from summary_start through this footer's summary_offset_start; 0: not available
};

/// Schema (op 0x03). Also what a Reader reports per schema.
struct SchemaInfo {
  std::uint16_t id = 0;            ///< unique in the file, never 0
  std::string name;                ///< e.g. "flockxr.TeamState"
  std::string encoding;            ///< e.g. "flatbuffer", "ros2msg", "" (none)
  std::vector<std::uint8_t> data;  ///< the schema itself, per `encoding`
  bool operator==(const SchemaInfo&) const = default;
};

/// Channel (op 0x04). Also what a Reader reports per channel.
struct ChannelInfo {
  std::uint16_t id = 0;         ///< unique in the file
  std::uint16_t schema_id = 0;  ///< 0: no schema
  std::string topic;            ///< e.g. "/team/state"
  std::string message_encoding; ///< e.g. "flatbuffer", "cdr", "json"
  std::map<std::string, std::string> metadata;  ///< free-form key/value pairs
  bool operator==(const ChannelInfo&) const = default;
};

/// Message (op 0x05), decoded (its payload copied).
struct Message {
  std::uint16_t channel_id = 0;        ///< the Channel it was written on
  std::uint32_t sequence = 0;          ///< per-channel counter from the writer
  std::uint64_t log_time_ns = 0;       ///< when it was recorded [ns since the recording's epoch]
  std::uint64_t publish_time_ns = 0;   ///< when it was published [ns]
  std::vector<std::uint8_t> data;      ///< the encoded message
};

/// A Message record's fields with its payload borrowed from the buffer it was decoded from.
struct MessageView {
  std::uint16_t channel_id = 0;       ///< the Channel it was written on
  std::uint32_t sequence = 0;         ///< per-channel counter
  std::uint64_t log_time_ns = 0;      ///< [ns]
  std::uint64_t publish_time_ns = 0;  ///< [ns]
  std::span<const std::uint8_t> data; ///< points into the decoded buffer
};

/// Chunk (op 0x06) with its records borrowed from the buffer it was decoded from.
struct ChunkView {
  std::uint64_t message_start_time_ns = 0;  ///< earliest log time in the chunk [ns]; 0 without messages
  std::uint64_t message_end_time_ns = 0;    ///< latest log time in the chunk [ns]
  std::uint64_t uncompressed_size = 0;      ///< size of the records once decompressed [bytes]
  std::uint32_t uncompressed_crc = 0;       ///< CRC32 of the decompressed records; 0: not checked
  std::string compression;                  ///< "", "zstd", "lz4" or another writer's name
  std::span<const std::uint8_t> records;    ///< the (compressed) records
};

/// Message Index (op 0x07): where each message of one channel sits in the chunk before it.
struct MessageIndex {
  std::uint16_t channel_id = 0;  ///< the channel whose messages these are
  /// (log time [ns], offset in the chunk's uncompressed records [bytes]) per message.
  std::vector<std::pair<std::uint64_t, std::uint64_t>> records;
};

/// Chunk Index (op 0x08): a chunk's place in the file and its message indexes.
struct ChunkIndex {
  std::uint64_t message_start_time_ns = 0;  ///< [ns]
  std::uint64_t message_end_time_ns = 0;    ///< [ns]
  std::uint64_t chunk_start_offset = 0;     ///< offset of the Chunk record [bytes from file start]
  std::uint64_t chunk_length = 0;           ///< the Chunk record's length with its prefix [bytes]
  std::map<std::uint16_t, std::uint64_t> message_index_offsets;  ///< channel -> offset of its Message Index record [bytes]
  std::uint64_t message_index_length = 0;   ///< total length of the Message Index records after the chunk [bytes]
  std::string compression;                  ///< as in the Chunk
  std::uint64_t compressed_size = 0;        ///< size of the chunk's records field [bytes]
  std::uint64_t uncompressed_size = 0;      ///< its size decompressed [bytes]
  bool operator==(const ChunkIndex&) const = default;
};

/// Attachment (op 0x09), decoded (its data copied).
struct Attachment {
  std::uint64_t log_time_ns = 0;     ///< [ns]
  std::uint64_t create_time_ns = 0;  ///< [ns]; 0: not available
  std::string name;                  ///< e.g. "scenario.yaml"
  std::string media_type;            ///< e.g. "application/yaml"
  std::vector<std::uint8_t> data;
};

/// Attachment Index (op 0x0A).
struct AttachmentIndex {
  std::uint64_t offset = 0;          ///< offset of the Attachment record [bytes from file start]
  std::uint64_t length = 0;          ///< its length with the prefix [bytes]
  std::uint64_t log_time_ns = 0;     ///< [ns]
  std::uint64_t create_time_ns = 0;  ///< [ns]
  std::uint64_t data_size = 0;       ///< size of the attachment's data [bytes]
  std::string name;                  ///< as in the Attachment
  std::string media_type;            ///< as in the Attachment
  bool operator==(const AttachmentIndex&) const = default;
};

/// Statistics (op 0x0B): counts and the time span of the whole file.
struct Statistics {
  std::uint64_t message_count = 0;     ///< Message records in the file
  std::uint16_t schema_count = 0;      ///< distinct schema ids (not 0)
  std::uint32_t channel_count = 0;     ///< distinct channel ids
  std::uint32_t attachment_count = 0;  ///< Attachment records
  std::uint32_t metadata_count = 0;    ///< Metadata records
  std::uint32_t chunk_count = 0;       ///< Chunk records
  std::uint64_t message_start_time_ns = 0;  ///< earliest log time [ns]; 0 without messages
  std::uint64_t message_end_time_ns = 0;    ///< latest log time [ns]; 0 without messages
  std::map<std::uint16_t, std::uint64_t> channel_message_counts;  ///< channel -> messages
  bool operator==(const Statistics&) const = default;
};

/// Metadata (op 0x0C): named key/value pairs.
struct MetadataInfo {
  std::string name;                           ///< e.g. "flockxr.session"
  std::map<std::string, std::string> entries; ///< the spec's `metadata` map
  bool operator==(const MetadataInfo&) const = default;
};

/// Metadata Index (op 0x0D).
struct MetadataIndex {
  std::uint64_t offset = 0;  ///< offset of the Metadata record [bytes from file start]
  std::uint64_t length = 0;  ///< its length with the prefix [bytes]
  std::string name;          ///< as in the Metadata record
  bool operator==(const MetadataIndex&) const = default;
};

/// Summary Offset (op 0x0E): one group of same-opcode records in the summary section.
struct SummaryOffset {
  std::uint8_t group_opcode = 0;   ///< the opcode of every record in the group
  std::uint64_t group_start = 0;   ///< offset of the group's first record [bytes from file start]
  std::uint64_t group_length = 0;  ///< total length of the group's records [bytes]
};

/// One record as framed in a buffer: its opcode and borrowed content.
struct RecordView {
  std::uint8_t opcode = 0;                ///< an Opcode, or a private or future one
  std::span<const std::uint8_t> content;  ///< after the 9-byte prefix
  std::size_t size() const { return kRecordPrefixBytes + content.size(); }  ///< with its prefix [bytes]
};

// ---- encoding: each appends one whole record (prefix and content) to `out` ----

/// Header record.
void encode_header(std::vector<std::uint8_t>& out, const Header& h);
/// Footer record.
void encode_footer(std::vector<std::uint8_t>& out, const Footer& f);
/// Schema record.
void encode_schema(std::vector<std::uint8_t>& out, const SchemaInfo& s);
/// Channel record.
void encode_channel(std::vector<std::uint8_t>& out, const ChannelInfo& c);
/// Message record with payload `data`.
void encode_message(std::vector<std::uint8_t>& out, std::uint16_t channel_id, std::uint32_t sequence,
                    std::uint64_t log_time_ns, std::uint64_t publish_time_ns, std::span<const std::uint8_t> data);
/// Chunk record around already compressed `c.records`.
void encode_chunk(std::vector<std::uint8_t>& out, const ChunkView& c);
/// Message Index record.
void encode_message_index(std::vector<std::uint8_t>& out, const MessageIndex& m);
/// Chunk Index record.
void encode_chunk_index(std::vector<std::uint8_t>& out, const ChunkIndex& c);
/// Attachment record; its CRC field is computed here over the preceding fields.
void encode_attachment(std::vector<std::uint8_t>& out, std::uint64_t log_time_ns, std::uint64_t create_time_ns,
                       std::string_view name, std::string_view media_type, std::span<const std::uint8_t> data);
/// Attachment Index record.
void encode_attachment_index(std::vector<std::uint8_t>& out, const AttachmentIndex& a);
/// Statistics record.
void encode_statistics(std::vector<std::uint8_t>& out, const Statistics& s);
/// Metadata record.
void encode_metadata(std::vector<std::uint8_t>& out, const MetadataInfo& m);
/// Metadata Index record.
void encode_metadata_index(std::vector<std::uint8_t>& out, const MetadataIndex& m);
/// Summary Offset record.
void encode_summary_offset(std::vector<std::uint8_t>& out, const SummaryOffset& s);
/// Data End record.
void encode_data_end(std::vector<std::uint8_t>& out, std::uint32_t data_section_crc);

// ---- decoding: each takes one record's content (after its prefix) ----

/// A Header record's content.
Result<Header> decode_header(std::span<const std::uint8_t> content);
/// A Footer record's content.
Result<Footer> decode_footer(std::span<const std::uint8_t> content);
/// A Schema record's content (its data copied).
Result<SchemaInfo> decode_schema(std::span<const std::uint8_t> content);
/// A Channel record's content.
Result<ChannelInfo> decode_channel(std::span<const std::uint8_t> content);
/// A Message; `data` borrows from `content`.
Result<MessageView> decode_message(std::span<const std::uint8_t> content);
/// A Chunk; `records` borrows from `content`.
Result<ChunkView> decode_chunk(std::span<const std::uint8_t> content);
/// A Message Index record's content (its entries as stored, not re-sorted).
Result<MessageIndex> decode_message_index(std::span<const std::uint8_t> content);
/// A Chunk Index record's content.
Result<ChunkIndex> decode_chunk_index(std::span<const std::uint8_t> content);
/// An Attachment; a non-zero CRC that does not match its fields is an Error.
Result<Attachment> decode_attachment(std::span<const std::uint8_t> content);
/// An Attachment Index record's content.
Result<AttachmentIndex> decode_attachment_index(std::span<const std::uint8_t> content);
/// A Statistics record's content.
Result<Statistics> decode_statistics(std::span<const std::uint8_t> content);
/// A Metadata record's content.
Result<MetadataInfo> decode_metadata(std::span<const std::uint8_t> content);
/// A Metadata Index record's content.
Result<MetadataIndex> decode_metadata_index(std::span<const std::uint8_t> content);
/// A Summary Offset record's content.
Result<SummaryOffset> decode_summary_offset(std::span<const std::uint8_t> content);
/// A Data End record's data_section_crc.
Result<std::uint32_t> decode_data_end(std::span<const std::uint8_t> content);

/// The record that starts at `*pos` in `buffer`; advances `*pos` past it. None at the end of
/// `buffer`; an Error when the prefix or the content runs past the end (a truncated record).
Result<std::optional<RecordView>> next_record(std::span<const std::uint8_t> buffer, std::size_t* pos);

}  // namespace flockxr::mcap
