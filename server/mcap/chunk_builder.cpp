#include "mcap/chunk_builder.hpp"

#include "mcap/crc32.hpp"

#include <algorithm>
#include <string>

namespace flockxr::mcap {

namespace {

void sort_entries(std::vector<std::pair<std::uint64_t, std::uint64_t>>& entries) {
  // Offsets grow in file order, so sorting by (time, offset) keeps ties in file order.
  std::sort(entries.begin(), entries.end());
}

}  // namespace

void ChunkBuilder::note(std::uint16_t channel_id, std::uint64_t log_time_ns, std::uint64_t record_offset) {
  index_[channel_id].emplace_back(log_time_ns, record_offset);
  if (messages_ == 0) {
    start_ = end_ = log_time_ns;
  } else {
    start_ = std::min(start_, log_time_ns);
    end_ = std::max(end_, log_time_ns);
  }
  ++messages_;
}

void ChunkBuilder::add_message(std::uint16_t channel_id, std::uint32_t sequence, std::uint64_t log_time_ns,
                               std::uint64_t publish_time_ns, std::span<const std::uint8_t> data) {
  const std::uint64_t at = records_.size();
  encode_message(records_, channel_id, sequence, log_time_ns, publish_time_ns, data);
  note(channel_id, log_time_ns, at);
}

Result<ChunkBuilder::Finished> ChunkBuilder::finish(Compression compression, Compressor& compressor,
                                                    std::uint64_t offset) {
  Finished out;
  if (compression != Compression::kNone) {
    auto compressed = compressor.compress(compression, records_, compressed_);
    if (!compressed) return compressed.error();
  }
  const std::span<const std::uint8_t> body =
      compression == Compression::kNone ? std::span<const std::uint8_t>(records_) : compressed_;

  ChunkView chunk;
  chunk.message_start_time_ns = messages_ == 0 ? 0 : start_;
  chunk.message_end_time_ns = messages_ == 0 ? 0 : end_;
  chunk.uncompressed_size = records_.size();
  chunk.uncompressed_crc = crc32(records_);
  chunk.compression = std::string(compression_name(compression));
  chunk.records = body;
  out.bytes.reserve(kRecordPrefixBytes + 40 + body.size() + 16 * messages_ + 16 * index_.size());
  encode_chunk(out.bytes, chunk);

  ChunkIndex& ci = out.index;
  ci.message_start_time_ns = chunk.message_start_time_ns;
  ci.message_end_time_ns = chunk.message_end_time_ns;
  ci.chunk_start_offset = offset;
  ci.chunk_length = out.bytes.size();
  ci.compression = chunk.compression;
  ci.compressed_size = body.size();
  ci.uncompressed_size = records_.size();
  for (auto& [channel, entries] : index_) {
    sort_entries(entries);
    ci.message_index_offsets[channel] = offset + out.bytes.size();
    out.messages_per_channel[channel] = entries.size();
    MessageIndex mi;
    mi.channel_id = channel;
    mi.records = std::move(entries);
    encode_message_index(out.bytes, mi);
  }
  ci.message_index_length = out.bytes.size() - ci.chunk_length;

  records_.clear();
  index_.clear();
  messages_ = 0;
  start_ = end_ = 0;
  return out;
}

Result<std::map<std::uint16_t, MessageIndex>> index_chunk_records(std::span<const std::uint8_t> records) {
  std::map<std::uint16_t, MessageIndex> out;
  std::size_t pos = 0;
  for (;;) {
    const std::size_t at = pos;
    auto rec = next_record(records, &pos);
    if (!rec) return rec.error().with_context("chunk records: ");
    if (!rec.value()) break;
    if (rec.value()->opcode != static_cast<std::uint8_t>(Opcode::kMessage)) continue;
    auto m = decode_message(rec.value()->content);
    if (!m) return m.error().with_context("chunk records at offset " + std::to_string(at) + ": ");
    auto& mi = out[m->channel_id];
    mi.channel_id = m->channel_id;
    mi.records.emplace_back(m->log_time_ns, at);
  }
  for (auto& [channel, mi] : out) sort_entries(mi.records);
  return out;
}

}  // namespace flockxr::mcap
