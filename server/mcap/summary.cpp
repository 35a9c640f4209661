#include "mcap/summary.hpp"

#include "mcap/crc32.hpp"

#include <algorithm>

namespace flockxr::mcap {

void SummaryBuilder::add_schema(const SchemaInfo& schema) {
  schemas_.insert_or_assign(schema.id, schema);
  stats_.schema_count = static_cast<std::uint16_t>(schemas_.size());
}

void SummaryBuilder::add_channel(const ChannelInfo& channel) {
  channels_.insert_or_assign(channel.id, channel);
  stats_.channel_count = static_cast<std::uint32_t>(channels_.size());
  stats_.channel_message_counts.try_emplace(channel.id, 0);
}

void SummaryBuilder::add_chunk(const ChunkIndex& index, const std::map<std::uint16_t, std::uint64_t>& messages_per_channel) {
  chunks_.push_back(index);
  ++stats_.chunk_count;
  std::uint64_t messages = 0;
  for (const auto& [channel, n] : messages_per_channel) {
    stats_.channel_message_counts[channel] += n;
    messages += n;
  }
  if (messages > 0) {
    if (stats_.message_count == 0) {
      stats_.message_start_time_ns = index.message_start_time_ns;
      stats_.message_end_time_ns = index.message_end_time_ns;
    } else {
      stats_.message_start_time_ns = std::min(stats_.message_start_time_ns, index.message_start_time_ns);
      stats_.message_end_time_ns = std::max(stats_.message_end_time_ns, index.message_end_time_ns);
    }
    stats_.message_count += messages;
  }
}

void SummaryBuilder::add_attachment(const AttachmentIndex& index) {
  attachments_.push_back(index);
  ++stats_.attachment_count;
}

void SummaryBuilder::add_metadata(const MetadataIndex& index) {
  metadata_.push_back(index);
  ++stats_.metadata_count;
}

std::vector<std::uint8_t> SummaryBuilder::encode_tail(std::uint64_t data_end_offset, std::uint32_t data_section_crc) const {
  std::vector<std::uint8_t> out;
  encode_data_end(out, data_section_crc);
  const std::size_t summary_at = out.size();
  const std::uint64_t summary_start = data_end_offset + summary_at;

  std::vector<SummaryOffset> groups;
  auto group = [&](Opcode op, auto&& encode_all) {
    const std::size_t start = out.size();
    encode_all();
    if (out.size() > start) {
      groups.push_back({static_cast<std::uint8_t>(op), data_end_offset + start, out.size() - start});
    }
  };
  group(Opcode::kSchema, [&] {
    for (const auto& [id, s] : schemas_) encode_schema(out, s);
  });
  group(Opcode::kChannel, [&] {
    for (const auto& [id, c] : channels_) encode_channel(out, c);
  });
  group(Opcode::kStatistics, [&] { encode_statistics(out, stats_); });
  group(Opcode::kChunkIndex, [&] {
    for (const auto& c : chunks_) encode_chunk_index(out, c);
  });
  group(Opcode::kAttachmentIndex, [&] {
    for (const auto& a : attachments_) encode_attachment_index(out, a);
  });
  group(Opcode::kMetadataIndex, [&] {
    for (const auto& m : metadata_) encode_metadata_index(out, m);
  });

  const std::uint64_t summary_offset_start = data_end_offset + out.size();
  for (const auto& g : groups) encode_summary_offset(out, g);

  Footer footer;
  footer.summary_start = summary_start;
  footer.summary_offset_start = summary_offset_start;
  encode_footer(out, footer);
  // The summary CRC covers the summary and summary offset sections and the footer up to and
  // including summary_offset_start (all but its last 4 bytes).
  const std::span<const std::uint8_t> covered(out.data() + summary_at, out.size() - summary_at - 4);
  const std::uint32_t crc = crc32(covered);
  for (int i = 0; i < 4; ++i) out[out.size() - 4 + static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(crc >> (8 * i));
  out.insert(out.end(), kMagic.begin(), kMagic.end());
  return out;
}

}  // namespace flockxr::mcap
