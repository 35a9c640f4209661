#include "mcap/recover.hpp"

#include "mcap/byte_io.hpp"
#include "mcap/chunk_builder.hpp"
#include "mcap/compression.hpp"
#include "mcap/file_io.hpp"
#include "mcap/records.hpp"
#include "mcap/summary.hpp"

#include <sys/stat.h>

#include <algorithm>
#include <array>
#include <map>
#include <optional>
#include <utility>

namespace flockxr::mcap {

namespace {

/// Loose messages gather into chunks of this size [bytes].
constexpr std::size_t kLooseChunkBytes = std::size_t{1} << 20;

bool same_file(const std::string& a, const std::string& b) {
  struct stat sa {};
  struct stat sb {};
  return ::stat(a.c_str(), &sa) == 0 && ::stat(b.c_str(), &sb) == 0 && sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
}

std::string at(std::uint64_t offset) { return "at offset " + std::to_string(offset) + ": "; }

/// The copy being written and what its summary will hold.
class Rewriter {
 public:
  explicit Rewriter(OutputFile out) : out_(std::move(out)) {}

  /// Writes `bytes` to the output.
  Result<void> append(std::span<const std::uint8_t> bytes) { return out_.append(bytes); }

  /// Checks a Schema against those seen (ids are unique: a second one must be identical).
  Result<void> check_schema(const SchemaInfo& s, const std::map<std::uint16_t, SchemaInfo>& pending) const {
    const SchemaInfo* seen = find(summary_.schemas(), pending, s.id);
    if (seen != nullptr && !(*seen == s))
      return invalid_input("Schema " + std::to_string(s.id) + " differs from an earlier one with its id");
    return {};
  }
  /// Checks a Channel: its schema known, its id unique (or identical).
  Result<void> check_channel(const ChannelInfo& c, const std::map<std::uint16_t, SchemaInfo>& schemas,
                             const std::map<std::uint16_t, ChannelInfo>& pending) const {
    if (c.schema_id != 0 && find(summary_.schemas(), schemas, c.schema_id) == nullptr) {
      return invalid_input("Channel " + std::to_string(c.id) + " names schema " + std::to_string(c.schema_id) +
                           ", not seen before");
    }
    const ChannelInfo* seen = find(summary_.channels(), pending, c.id);
    if (seen != nullptr && !(*seen == c))
      return invalid_input("Channel " + std::to_string(c.id) + " differs from an earlier one with its id");
    return {};
  }
  bool knows_channel(std::uint16_t id, const std::map<std::uint16_t, ChannelInfo>& pending) const {
    return find(summary_.channels(), pending, id) != nullptr;
  }

  SummaryBuilder& summary() { return summary_; }
  OutputFile& out() { return out_; }
  ChunkBuilder& loose() { return loose_; }

  /// Writes the chunk of loose messages, if any.
  Result<void> flush_loose() {
    if (loose_.empty()) return {};
    auto finished = loose_.finish(Compression::kZstd, compressor_, out_.size());
    if (!finished) return finished.error();
    if (auto r = out_.append(finished->bytes); !r) return r;
    summary_.add_chunk(finished->index, finished->messages_per_channel);
    return {};
  }

 private:
  template <class T>
  static const T* find(const std::map<std::uint16_t, T>& a, const std::map<std::uint16_t, T>& b, std::uint16_t id) {
    if (auto it = a.find(id); it != a.end()) return &it->second;
    if (auto it = b.find(id); it != b.end()) return &it->second;
    return nullptr;
  }
  OutputFile out_;
  SummaryBuilder summary_;
  ChunkBuilder loose_;
  Compressor compressor_;
};

/// What a whole record did: kept (or skipped) and reading goes on, or why it stops.
struct Step {
  bool stop = false;
  bool clean = false;  // stopped at Data End or a Footer: the data section was whole
  std::string reason;
};

Step stop_corrupt(std::uint64_t offset, std::string reason) { return {true, false, at(offset) + std::move(reason)}; }

}  // namespace

Result<RecoverReport> recover(const std::string& in_path, const std::string& out_path) {
  if (same_file(in_path, out_path)) return invalid_input(out_path + ": recover() cannot write over its input");
  auto in_result = InputFile::open(in_path);
  if (!in_result) return in_result.error();
  const InputFile& in = in_result.value();
  const std::uint64_t size = in.size();

  // The magic and the Header are required: without them there is nothing to go by.
  if (size < kMagic.size() + kRecordPrefixBytes) return invalid_input(in_path + ": too short for an MCAP magic and Header");
  auto head = in.read(0, kMagic.size() + kRecordPrefixBytes);
  if (!head) return head.error();
  if (!std::equal(kMagic.begin(), kMagic.end(), head->begin())) return invalid_input(in_path + ": not an MCAP file (no magic)");
  ByteReader hp(std::span<const std::uint8_t>(*head).subspan(kMagic.size()));
  const std::uint8_t header_op = hp.u8();
  const std::uint64_t header_length = hp.u64();
  const std::uint64_t header_start = kMagic.size() + kRecordPrefixBytes;
  if (header_op != static_cast<std::uint8_t>(Opcode::kHeader) || header_length > size - header_start) {
    return invalid_input(in_path + ": no whole Header after the magic");
  }
  auto header_content = in.read(header_start, header_length);
  if (!header_content) return header_content.error();
  auto header = decode_header(*header_content);
  if (!header) return header.error().with_context(in_path + ": ");

  auto out_file = OutputFile::create(out_path);
  if (!out_file) return out_file.error();
  Rewriter w(std::move(out_file.value()));
  {
    std::vector<std::uint8_t> start(kMagic.begin(), kMagic.end());
    encode_header(start, header.value());
    if (auto r = w.append(start); !r) return r.error();
  }

  RecoverReport report;
  Decompressor decompressor;
  std::uint64_t pos = header_start + header_length;
  Step step;
  std::vector<std::uint8_t> record;
  while (!step.stop) {
    if (pos == size) {
      step = {true, false, at(pos) + "the file ends (no Data End)"};
      break;
    }
    if (size - pos < kRecordPrefixBytes) {
      step = stop_corrupt(pos, "truncated record prefix");
      break;
    }
    std::array<std::uint8_t, kRecordPrefixBytes> prefix{};
    if (auto r = in.read_into(pos, prefix); !r) return r.error();
    ByteReader p(prefix);
    const std::uint8_t op = p.u8();
    const std::uint64_t length = p.u64();
    if (length > size - pos - kRecordPrefixBytes) {
      step = stop_corrupt(pos, "record (opcode " + std::to_string(op) + ") of " + std::to_string(length) +
                                   " bytes runs past the end of the file (truncated)");
      break;
    }
    if (op == 0) {
      step = stop_corrupt(pos, "invalid opcode 0");
      break;
    }
    const auto opcode = static_cast<Opcode>(op);
    if (opcode == Opcode::kDataEnd || opcode == Opcode::kFooter) {
      step = {true, true, ""};
      break;
    }
    const bool used = opcode == Opcode::kSchema || opcode == Opcode::kChannel || opcode == Opcode::kMessage ||
                      opcode == Opcode::kChunk || opcode == Opcode::kAttachment || opcode == Opcode::kMetadata;
    if (opcode == Opcode::kHeader) {
      step = stop_corrupt(pos, "a second Header");
      break;
    }
    if (!used) {  // old indexes, summary records, private and future records: dropped
      pos += kRecordPrefixBytes + length;
      continue;
    }
    record.resize(static_cast<std::size_t>(kRecordPrefixBytes + length));
    if (auto r = in.read_into(pos, record); !r) return r.error();
    const std::span<const std::uint8_t> whole(record);
    const auto content = whole.subspan(kRecordPrefixBytes);

    switch (opcode) {
      case Opcode::kSchema: {
        auto s = decode_schema(content);
        if (!s) { step = stop_corrupt(pos, s.error().reason); break; }
        if (s->id == 0) break;  // invalid id: readers ignore it
        if (auto checked = w.check_schema(s.value(), {}); !checked) { step = stop_corrupt(pos, checked.error().reason); break; }
        if (auto r = w.append(whole); !r) return r.error();
        w.summary().add_schema(s.value());
        break;
      }
      case Opcode::kChannel: {
        auto c = decode_channel(content);
        if (!c) { step = stop_corrupt(pos, c.error().reason); break; }
        if (auto checked = w.check_channel(c.value(), {}, {}); !checked) { step = stop_corrupt(pos, checked.error().reason); break; }
        if (auto r = w.append(whole); !r) return r.error();
        w.summary().add_channel(c.value());
        break;
      }
      case Opcode::kMessage: {
        auto m = decode_message(content);
        if (!m) { step = stop_corrupt(pos, m.error().reason); break; }
        if (!w.knows_channel(m->channel_id, {})) {
          step = stop_corrupt(pos, "message on channel " + std::to_string(m->channel_id) + ", not seen before");
          break;
        }
        if (m->data.size() > kMaxChunkBytes - kLooseChunkBytes) { step = stop_corrupt(pos, "message too large"); break; }
        if (w.loose().size() + record.size() > kLooseChunkBytes) {
          if (auto r = w.flush_loose(); !r) return r.error();
        }
        w.loose().add_message(m->channel_id, m->sequence, m->log_time_ns, m->publish_time_ns, m->data);
        ++report.messages;
        break;
      }
      case Opcode::kChunk: {
        auto chunk = decode_chunk(content);
        if (!chunk) { step = stop_corrupt(pos, chunk.error().reason); break; }
        auto records = chunk_records(chunk.value(), decompressor);
        if (!records) { step = stop_corrupt(pos, "chunk: " + records.error().reason); break; }
        // Schemas, channels and messages inside: all must be consistent before any is kept.
        std::map<std::uint16_t, SchemaInfo> schemas;
        std::map<std::uint16_t, ChannelInfo> channels;
        std::map<std::uint16_t, std::uint64_t> per_channel;
        std::uint64_t start = 0, end = 0, messages = 0;
        std::size_t rpos = 0;
        std::optional<std::string> bad;
        while (!bad) {
          const std::size_t rat = rpos;
          auto rec = next_record(records.value(), &rpos);
          if (!rec) { bad = rec.error().reason; break; }
          if (!rec.value()) break;
          const auto op_in = static_cast<Opcode>(rec.value()->opcode);
          if (op_in == Opcode::kSchema) {
            auto s = decode_schema(rec.value()->content);
            if (!s) bad = s.error().reason;
            else if (s->id != 0) {
              if (const auto checked = w.check_schema(s.value(), schemas); !checked) bad = checked.error().reason;
              else schemas.insert_or_assign(s->id, s.value());
            }
          } else if (op_in == Opcode::kChannel) {
            auto c = decode_channel(rec.value()->content);
            if (!c) bad = c.error().reason;
            else if (const auto checked = w.check_channel(c.value(), schemas, channels); !checked) bad = checked.error().reason;
            else channels.insert_or_assign(c->id, c.value());
          } else if (op_in == Opcode::kMessage) {
            auto m = decode_message(rec.value()->content);
            if (!m) {
              bad = m.error().reason;
            } else if (!w.knows_channel(m->channel_id, channels)) {
              bad = "chunk record " + at(rat) + "message on channel " + std::to_string(m->channel_id) + ", not seen before";
            } else {
              ++per_channel[m->channel_id];
              start = messages == 0 ? m->log_time_ns : std::min(start, m->log_time_ns);
              end = messages == 0 ? m->log_time_ns : std::max(end, m->log_time_ns);
              ++messages;
            }
          }
        }
        if (bad) { step = stop_corrupt(pos, "chunk: " + *bad); break; }
        auto index = index_chunk_records(records.value());
        if (!index) { step = stop_corrupt(pos, index.error().reason); break; }

        // Kept: written as it is, then its message indexes (rebuilt).
        if (auto r = w.flush_loose(); !r) return r.error();  // loose messages before it stay before it
        for (const auto& [id, s] : schemas) w.summary().add_schema(s);
        for (const auto& [id, c] : channels) w.summary().add_channel(c);
        ChunkIndex ci;
        ci.message_start_time_ns = start;
        ci.message_end_time_ns = end;
        ci.chunk_start_offset = w.out().size();
        ci.chunk_length = record.size();
        ci.compression = chunk->compression;
        ci.compressed_size = chunk->records.size();
        ci.uncompressed_size = chunk->uncompressed_size;
        std::vector<std::uint8_t> indexes;
        for (const auto& [channel, mi] : index.value()) {
          ci.message_index_offsets[channel] = ci.chunk_start_offset + ci.chunk_length + indexes.size();
          encode_message_index(indexes, mi);
        }
        ci.message_index_length = indexes.size();
        if (auto r = w.append(whole); !r) return r.error();
        if (auto r = w.append(indexes); !r) return r.error();
        w.summary().add_chunk(ci, per_channel);
        report.messages += messages;
        break;
      }
      case Opcode::kAttachment: {
        auto a = decode_attachment(content);
        if (!a) { step = stop_corrupt(pos, a.error().reason); break; }
        AttachmentIndex ai{w.out().size(), record.size(), a->log_time_ns, a->create_time_ns, a->data.size(), a->name, a->media_type};
        if (auto r = w.append(whole); !r) return r.error();
        w.summary().add_attachment(ai);
        break;
      }
      case Opcode::kMetadata: {
        auto m = decode_metadata(content);
        if (!m) { step = stop_corrupt(pos, m.error().reason); break; }
        MetadataIndex mi{w.out().size(), record.size(), m->name};
        if (auto r = w.append(whole); !r) return r.error();
        w.summary().add_metadata(mi);
        break;
      }
      default:
        break;
    }
    if (!step.stop) pos += record.size();
    if (record.capacity() > (std::size_t{8} << 20)) std::vector<std::uint8_t>().swap(record);
  }

  if (auto r = w.flush_loose(); !r) return r.error();
  const auto tail = w.summary().encode_tail(w.out().size(), w.out().crc());
  if (auto r = w.append(tail); !r) return r.error();
  if (auto r = w.out().close(); !r) return r.error();

  const Statistics& stats = w.summary().statistics();
  report.messages = stats.message_count;
  report.chunks = stats.chunk_count;
  report.schemas = stats.schema_count;
  report.channels = stats.channel_count;
  report.attachments = stats.attachment_count;
  report.metadata = stats.metadata_count;
  report.bytes_read = pos;
  report.data_end_found = step.clean;
  report.bytes_dropped = step.clean ? 0 : size - pos;
  report.stop_reason = step.clean ? "" : step.reason;
  report.output_bytes = w.out().size();
  return report;
}

}  // namespace flockxr::mcap
