#include "mcap/records.hpp"

#include "mcap/byte_io.hpp"
#include "mcap/crc32.hpp"

namespace flockxr::mcap {

std::string_view compression_name(Compression c) {
  switch (c) {
    case Compression::kZstd: return "zstd";
    case Compression::kLz4: return "lz4";
    case Compression::kNone: break;
  }
  return "";
}

std::optional<Compression> parse_compression(std::string_view name) {
  if (name.empty()) return Compression::kNone;
  if (name == "zstd") return Compression::kZstd;
  if (name == "lz4") return Compression::kLz4;
  return std::nullopt;
}

namespace {

/// Writes a record's prefix on construction and patches its content length on destruction.
class RecordFrame {
 public:
  RecordFrame(std::vector<std::uint8_t>& out, Opcode op) : w_(out) {
    w_.u8(static_cast<std::uint8_t>(op));
    length_at_ = w_.size();
    w_.u64(0);
  }
  ~RecordFrame() { w_.patch_u64(length_at_, w_.size() - length_at_ - 8); }
  RecordFrame(const RecordFrame&) = delete;
  RecordFrame& operator=(const RecordFrame&) = delete;
  ByteWriter& w() { return w_; }

 private:
  ByteWriter w_;
  std::size_t length_at_ = 0;
};

/// Writes a uint32 byte-length prefix and patches it once the scope's content is written.
class LengthPrefix {
 public:
  explicit LengthPrefix(ByteWriter& w) : w_(w), at_(w.size()) { w_.u32(0); }
  ~LengthPrefix() { w_.patch_u32(at_, static_cast<std::uint32_t>(w_.size() - at_ - 4)); }
  LengthPrefix(const LengthPrefix&) = delete;
  LengthPrefix& operator=(const LengthPrefix&) = delete;

 private:
  ByteWriter& w_;
  std::size_t at_;
};

void write_string_map(ByteWriter& w, const std::map<std::string, std::string>& m) {
  LengthPrefix prefix(w);
  for (const auto& [k, v] : m) {
    w.string(k);
    w.string(v);
  }
}

void write_u16_u64_map(ByteWriter& w, const std::map<std::uint16_t, std::uint64_t>& m) {
  LengthPrefix prefix(w);
  for (const auto& [k, v] : m) {
    w.u16(k);
    w.u64(v);
  }
}

Error malformed(std::string_view record) { return invalid_input(std::string(record) + " record is truncated or malformed"); }

/// A Map<string, string> (uint32 byte length, then key/value strings) from `r`.
bool read_string_map(ByteReader& r, std::map<std::string, std::string>& out) {
  const std::uint32_t n = r.u32();
  ByteReader m(r.take(n));
  if (r.failed()) return false;
  while (m.remaining() > 0) {
    std::string key = m.string();
    std::string value = m.string();
    if (m.failed()) return false;
    out.insert_or_assign(std::move(key), std::move(value));
  }
  return true;
}

/// A Map<uint16, uint64> from `r`.
bool read_u16_u64_map(ByteReader& r, std::map<std::uint16_t, std::uint64_t>& out) {
  const std::uint32_t n = r.u32();
  if (n % 10 != 0) return false;
  ByteReader m(r.take(n));
  if (r.failed()) return false;
  while (m.remaining() > 0) {
    const std::uint16_t key = m.u16();
    out.insert_or_assign(key, m.u64());
  }
  return !m.failed();
}

}  // namespace

void encode_header(std::vector<std::uint8_t>& out, const Header& h) {
  RecordFrame f(out, Opcode::kHeader);
  f.w().string(h.profile);
  f.w().string(h.library);
}

void encode_footer(std::vector<std::uint8_t>& out, const Footer& ft) {
  RecordFrame f(out, Opcode::kFooter);
  f.w().u64(ft.summary_start);
  f.w().u64(ft.summary_offset_start);
  f.w().u32(ft.summary_crc);
}

void encode_schema(std::vector<std::uint8_t>& out, const SchemaInfo& s) {
  RecordFrame f(out, Opcode::kSchema);
  f.w().u16(s.id);
  f.w().string(s.name);
  f.w().string(s.encoding);
  f.w().u32(static_cast<std::uint32_t>(s.data.size()));
  f.w().bytes(s.data);
}

void encode_channel(std::vector<std::uint8_t>& out, const ChannelInfo& c) {
  RecordFrame f(out, Opcode::kChannel);
  f.w().u16(c.id);
  f.w().u16(c.schema_id);
  f.w().string(c.topic);
  f.w().string(c.message_encoding);
  write_string_map(f.w(), c.metadata);
}

void encode_message(std::vector<std::uint8_t>& out, std::uint16_t channel_id, std::uint32_t sequence,
                    std::uint64_t log_time_ns, std::uint64_t publish_time_ns, std::span<const std::uint8_t> data) {
  RecordFrame f(out, Opcode::kMessage);
  f.w().u16(channel_id);
  f.w().u32(sequence);
  f.w().u64(log_time_ns);
  f.w().u64(publish_time_ns);
  f.w().bytes(data);
}

void encode_chunk(std::vector<std::uint8_t>& out, const ChunkView& c) {
  RecordFrame f(out, Opcode::kChunk);
  f.w().u64(c.message_start_time_ns);
  f.w().u64(c.message_end_time_ns);
  f.w().u64(c.uncompressed_size);
  f.w().u32(c.uncompressed_crc);
  f.w().string(c.compression);
  f.w().u64(c.records.size());
  f.w().bytes(c.records);
}

void encode_message_index(std::vector<std::uint8_t>& out, const MessageIndex& m) {
  RecordFrame f(out, Opcode::kMessageIndex);
  f.w().u16(m.channel_id);
  f.w().u32(static_cast<std::uint32_t>(m.records.size() * 16));
  for (const auto& [t, offset] : m.records) {
    f.w().u64(t);
    f.w().u64(offset);
  }
}

void encode_chunk_index(std::vector<std::uint8_t>& out, const ChunkIndex& c) {
  RecordFrame f(out, Opcode::kChunkIndex);
  f.w().u64(c.message_start_time_ns);
  f.w().u64(c.message_end_time_ns);
  f.w().u64(c.chunk_start_offset);
  f.w().u64(c.chunk_length);
  write_u16_u64_map(f.w(), c.message_index_offsets);
  f.w().u64(c.message_index_length);
  f.w().string(c.compression);
  f.w().u64(c.compressed_size);
  f.w().u64(c.uncompressed_size);
}

void encode_attachment(std::vector<std::uint8_t>& out, std::uint64_t log_time_ns, std::uint64_t create_time_ns,
                       std::string_view name, std::string_view media_type, std::span<const std::uint8_t> data) {
  RecordFrame f(out, Opcode::kAttachment);
  const std::size_t start = f.w().size();
  f.w().u64(log_time_ns);
  f.w().u64(create_time_ns);
  f.w().string(name);
  f.w().string(media_type);
  f.w().u64(data.size());
  f.w().bytes(data);
  f.w().u32(crc32(std::span<const std::uint8_t>(out).subspan(start)));
}

void encode_attachment_index(std::vector<std::uint8_t>& out, const AttachmentIndex& a) {
  RecordFrame f(out, Opcode::kAttachmentIndex);
  f.w().u64(a.offset);
  f.w().u64(a.length);
  f.w().u64(a.log_time_ns);
  f.w().u64(a.create_time_ns);
  f.w().u64(a.data_size);
  f.w().string(a.name);
  f.w().string(a.media_type);
}

void encode_statistics(std::vector<std::uint8_t>& out, const Statistics& s) {
  RecordFrame f(out, Opcode::kStatistics);
  f.w().u64(s.message_count);
  f.w().u16(s.schema_count);
  f.w().u32(s.channel_count);
  f.w().u32(s.attachment_count);
  f.w().u32(s.metadata_count);
  f.w().u32(s.chunk_count);
  f.w().u64(s.message_start_time_ns);
  f.w().u64(s.message_end_time_ns);
  write_u16_u64_map(f.w(), s.channel_message_counts);
}

void encode_metadata(std::vector<std::uint8_t>& out, const MetadataInfo& m) {
  RecordFrame f(out, Opcode::kMetadata);
  f.w().string(m.name);
  write_string_map(f.w(), m.entries);
}

void encode_metadata_index(std::vector<std::uint8_t>& out, const MetadataIndex& m) {
  RecordFrame f(out, Opcode::kMetadataIndex);
  f.w().u64(m.offset);
  f.w().u64(m.length);
  f.w().string(m.name);
}

void encode_summary_offset(std::vector<std::uint8_t>& out, const SummaryOffset& s) {
  RecordFrame f(out, Opcode::kSummaryOffset);
  f.w().u8(s.group_opcode);
  f.w().u64(s.group_start);
  f.w().u64(s.group_length);
}

void encode_data_end(std::vector<std::uint8_t>& out, std::uint32_t data_section_crc) {
  RecordFrame f(out, Opcode::kDataEnd);
  f.w().u32(data_section_crc);
}

Result<Header> decode_header(std::span<const std::uint8_t> content) {
  ByteReader r(content);
  Header h;
  h.profile = r.string();
  h.library = r.string();
  if (r.failed()) return malformed("Header");
  return h;
}

Result<Footer> decode_footer(std::span<const std::uint8_t> content) {
  ByteReader r(content);
  Footer f;
  f.summary_start = r.u64();
  f.summary_offset_start = r.u64();
  f.summary_crc = r.u32();
  if (r.failed()) return malformed("Footer");
  return f;
}

Result<SchemaInfo> decode_schema(std::span<const std::uint8_t> content) {
  ByteReader r(content);
  SchemaInfo s;
  s.id = r.u16();
  s.name = r.string();
  s.encoding = r.string();
  const auto data = r.take(r.u32());
  if (r.failed()) return malformed("Schema");
  s.data.assign(data.begin(), data.end());
  return s;
}

Result<ChannelInfo> decode_channel(std::span<const std::uint8_t> content) {
  ByteReader r(content);
  ChannelInfo c;
  c.id = r.u16();
  c.schema_id = r.u16();
  c.topic = r.string();
  c.message_encoding = r.string();
  if (r.failed() || !read_string_map(r, c.metadata)) return malformed("Channel");
  return c;
}

Result<MessageView> decode_message(std::span<const std::uint8_t> content) {
  ByteReader r(content);
  MessageView m;
  m.channel_id = r.u16();
  m.sequence = r.u32();
  m.log_time_ns = r.u64();
  m.publish_time_ns = r.u64();
  if (r.failed()) return malformed("Message");
  m.data = r.take(r.remaining());
  return m;
}

Result<ChunkView> decode_chunk(std::span<const std::uint8_t> content) {
  ByteReader r(content);
  ChunkView c;
  c.message_start_time_ns = r.u64();
  c.message_end_time_ns = r.u64();
  c.uncompressed_size = r.u64();
  c.uncompressed_crc = r.u32();
  c.compression = r.string();
  c.records = r.take(r.u64());
  if (r.failed()) return malformed("Chunk");
  return c;
}

Result<MessageIndex> decode_message_index(std::span<const std::uint8_t> content) {
  ByteReader r(content);
  MessageIndex m;
  m.channel_id = r.u16();
  const std::uint32_t n = r.u32();
  if (n % 16 != 0) return malformed("Message Index");
  ByteReader entries(r.take(n));
  if (r.failed()) return malformed("Message Index");
  m.records.reserve(n / 16);
  while (entries.remaining() > 0) {
    const std::uint64_t t = entries.u64();
    m.records.emplace_back(t, entries.u64());
  }
  return m;
}

Result<ChunkIndex> decode_chunk_index(std::span<const std::uint8_t> content) {
  ByteReader r(content);
  ChunkIndex c;
  c.message_start_time_ns = r.u64();
  c.message_end_time_ns = r.u64();
  c.chunk_start_offset = r.u64();
  c.chunk_length = r.u64();
  if (!read_u16_u64_map(r, c.message_index_offsets)) return malformed("Chunk Index");
  c.message_index_length = r.u64();
  c.compression = r.string();
  c.compressed_size = r.u64();
  c.uncompressed_size = r.u64();
  if (r.failed()) return malformed("Chunk Index");
  return c;
}

Result<Attachment> decode_attachment(std::span<const std::uint8_t> content) {
  ByteReader r(content);
  Attachment a;
  a.log_time_ns = r.u64();
  a.create_time_ns = r.u64();
  a.name = r.string();
  a.media_type = r.string();
  const auto data = r.take(r.u64());
  const std::size_t crc_covers = r.position();
  const std::uint32_t crc = r.u32();
  if (r.failed()) return malformed("Attachment");
  if (crc != 0 && crc != crc32(content.first(crc_covers))) {
    return invalid_input("Attachment '" + a.name + "': CRC mismatch (corrupt data)");
  }
  a.data.assign(data.begin(), data.end());
  return a;
}

Result<AttachmentIndex> decode_attachment_index(std::span<const std::uint8_t> content) {
  ByteReader r(content);
  AttachmentIndex a;
  a.offset = r.u64();
  a.length = r.u64();
  a.log_time_ns = r.u64();
  a.create_time_ns = r.u64();
  a.data_size = r.u64();
  a.name = r.string();
  a.media_type = r.string();
  if (r.failed()) return malformed("Attachment Index");
  return a;
}

Result<Statistics> decode_statistics(std::span<const std::uint8_t> content) {
  ByteReader r(content);
  Statistics s;
  s.message_count = r.u64();
  s.schema_count = r.u16();
  s.channel_count = r.u32();
  s.attachment_count = r.u32();
  s.metadata_count = r.u32();
  s.chunk_count = r.u32();
  s.message_start_time_ns = r.u64();
  s.message_end_time_ns = r.u64();
  if (r.failed() || !read_u16_u64_map(r, s.channel_message_counts)) return malformed("Statistics");
  return s;
}

Result<MetadataInfo> decode_metadata(std::span<const std::uint8_t> content) {
  ByteReader r(content);
  MetadataInfo m;
  m.name = r.string();
  if (r.failed() || !read_string_map(r, m.entries)) return malformed("Metadata");
  return m;
}

Result<MetadataIndex> decode_metadata_index(std::span<const std::uint8_t> content) {
  ByteReader r(content);
  MetadataIndex m;
  m.offset = r.u64();
  m.length = r.u64();
  m.name = r.string();
  if (r.failed()) return malformed("Metadata Index");
  return m;
}

Result<SummaryOffset> decode_summary_offset(std::span<const std::uint8_t> content) {
  ByteReader r(content);
  SummaryOffset s;
  s.group_opcode = r.u8();
  s.group_start = r.u64();
  s.group_length = r.u64();
  if (r.failed()) return malformed("Summary Offset");
  return s;
}

Result<std::uint32_t> decode_data_end(std::span<const std::uint8_t> content) {
  ByteReader r(content);
  const std::uint32_t crc = r.u32();
  if (r.failed()) return malformed("Data End");
  return crc;
}

Result<std::optional<RecordView>> next_record(std::span<const std::uint8_t> buffer, std::size_t* pos) {
  if (*pos >= buffer.size()) return std::optional<RecordView>{};
  ByteReader r(buffer.subspan(*pos));
  RecordView v;
  v.opcode = r.u8();
  const std::uint64_t length = r.u64();
  if (r.failed()) {
    return invalid_input("record at offset " + std::to_string(*pos) + ": truncated prefix");
  }
  v.content = r.take(length);
  if (r.failed()) {
    return invalid_input("record at offset " + std::to_string(*pos) + ": its length " + std::to_string(length) +
                         " runs past the end (" + std::to_string(buffer.size() - *pos - kRecordPrefixBytes) +
                         " bytes left)");
  }
  *pos += v.size();
  return std::optional<RecordView>{v};
}

}  // namespace flockxr::mcap
