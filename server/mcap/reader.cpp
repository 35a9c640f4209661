#include "mcap/reader.hpp"

#include "mcap/byte_io.hpp"
#include "mcap/chunk_builder.hpp"
#include "mcap/crc32.hpp"

#include <algorithm>
#include <array>
#include <tuple>
#include <utility>

namespace flockxr::mcap {

namespace {

/// Smallest Header record: prefix and two empty strings [bytes].
constexpr std::uint64_t kMinHeaderBytes = kRecordPrefixBytes + 8;

std::string incomplete(const std::string& path, const std::string& what) {
  return path + ": incomplete MCAP file (" + what +
         "): it was not closed (the recorder stopped or was killed); recover it with "
         "flockxr::mcap::recover() into a new file";
}

bool ref_less(const MessageRef& a, const MessageRef& b, const std::vector<ChunkIndex>& chunks) {
  return std::tuple(a.log_time_ns, chunks[a.chunk].chunk_start_offset, a.offset) <
         std::tuple(b.log_time_ns, chunks[b.chunk].chunk_start_offset, b.offset);
}

}  // namespace

Reader::Reader(InputFile file, std::size_t cache_chunks)
    : file_(std::move(file)), cache_chunks_(std::max<std::size_t>(1, cache_chunks)) {}

Result<std::unique_ptr<Reader>> Reader::open(const std::string& path, std::size_t cache_chunks) {
  auto file = InputFile::open(path);
  if (!file) return file.error();
  std::unique_ptr<Reader> reader(new Reader(std::move(file.value()), cache_chunks));
  if (auto r = reader->read_summary(); !r) return r.error();
  if (auto r = reader->read_message_indexes(); !r) return r.error();
  return reader;
}

Result<void> Reader::read_summary() {
  const std::string& path = file_.path();
  const std::uint64_t size = file_.size();
  // The leading magic and the Header.
  if (size < kMagic.size() + kRecordPrefixBytes) {
    if (size >= kMagic.size() || size == 0) {
      auto head = file_.read(0, std::min<std::uint64_t>(size, kMagic.size()));
      if (head && std::equal(head->begin(), head->end(), kMagic.begin())) {
        return invalid_input(incomplete(path, "it ends after " + std::to_string(size) + " bytes"));
      }
    }
    return invalid_input(path + ": not an MCAP file (too small for the magic and a header)");
  }
  auto head = file_.read(0, kMagic.size() + kRecordPrefixBytes);
  if (!head) return head.error();
  if (!std::equal(kMagic.begin(), kMagic.end(), head->begin())) return invalid_input(path + ": not an MCAP file (no magic)");
  ByteReader prefix(std::span<const std::uint8_t>(*head).subspan(kMagic.size()));
  if (prefix.u8() != static_cast<std::uint8_t>(Opcode::kHeader)) return invalid_input(path + ": no Header after the magic");
  const std::uint64_t header_length = prefix.u64();
  const std::uint64_t header_start = kMagic.size() + kRecordPrefixBytes;
  if (header_length > size - header_start) return invalid_input(incomplete(path, "the Header is cut off"));
  auto header_content = file_.read(header_start, header_length);
  if (!header_content) return header_content.error();
  auto header = decode_header(*header_content);
  if (!header) return header.error().with_context(path + ": ");
  header_ = std::move(header.value());
  const std::uint64_t header_end = header_start + header_length;

  // The Footer and the closing magic.
  const std::uint64_t tail_size = kFooterRecordBytes + kMagic.size();
  if (size < header_end + tail_size) return invalid_input(incomplete(path, "no Footer"));
  const std::uint64_t footer_at = size - tail_size;
  auto tail = file_.read(footer_at, tail_size);
  if (!tail) return tail.error();
  ByteReader footer_prefix(*tail);
  const std::uint8_t footer_op = footer_prefix.u8();
  const std::uint64_t footer_length = footer_prefix.u64();
  if (!std::equal(kMagic.begin(), kMagic.end(), tail->end() - static_cast<std::ptrdiff_t>(kMagic.size())) ||
      footer_op != static_cast<std::uint8_t>(Opcode::kFooter) || footer_length != kFooterRecordBytes - kRecordPrefixBytes) {
    return invalid_input(incomplete(path, "no Footer and closing magic at its end"));
  }
  auto footer = decode_footer(std::span<const std::uint8_t>(*tail).subspan(kRecordPrefixBytes, footer_length));
  if (!footer) return footer.error().with_context(path + ": ");
  if (footer->summary_start == 0) {
    return invalid_input(path + ": MCAP file without a summary (not indexed); recover it with "
                                "flockxr::mcap::recover() into a new, indexed file");
  }
  if (footer->summary_start < header_end + kDataEndRecordBytes || footer->summary_start > footer_at) {
    return invalid_input(path + ": the Footer's summary_start " + std::to_string(footer->summary_start) +
                         " lies outside the file's data");
  }
  data_end_ = footer->summary_start;

  auto summary = file_.read(footer->summary_start, footer_at - footer->summary_start);
  if (!summary) return summary.error();
  if (footer->summary_crc != 0) {
    std::uint32_t crc = crc32(*summary);
    crc = crc32_update(crc, std::span<const std::uint8_t>(*tail).first(kFooterRecordBytes - 4));
    if (crc != footer->summary_crc) return invalid_input(path + ": summary CRC mismatch (corrupt summary section)");
  }

  // What the indexes point at must add up to no more than the data section, so that a hostile
  // summary pointing many times at one region cannot multiply what is read.
  std::uint64_t chunk_bytes = 0;
  std::uint64_t attachment_bytes = 0;
  std::uint64_t metadata_bytes = 0;
  const auto adds_up = [&](std::uint64_t& sum, std::uint64_t more) {
    if (more > data_end_ - sum) return false;
    sum += more;
    return true;
  };
  std::size_t pos = 0;
  for (;;) {
    const std::size_t at = pos;
    auto rec = next_record(*summary, &pos);
    if (!rec) return rec.error().with_context(path + ": summary section: ");
    if (!rec.value()) break;
    const auto content = rec.value()->content;
    auto context = path + ": summary record at offset " + std::to_string(footer->summary_start + at) + ": ";
    switch (static_cast<Opcode>(rec.value()->opcode)) {
      case Opcode::kSchema: {
        auto s = decode_schema(content);
        if (!s) return s.error().with_context(context);
        if (s->id != 0) schemas_.insert_or_assign(s->id, std::move(s.value()));  // id 0 is invalid: ignored
        break;
      }
      case Opcode::kChannel: {
        auto c = decode_channel(content);
        if (!c) return c.error().with_context(context);
        channels_.insert_or_assign(c->id, std::move(c.value()));
        break;
      }
      case Opcode::kChunkIndex: {
        auto c = decode_chunk_index(content);
        if (!c) return c.error().with_context(context);
        const ChunkIndex& ci = c.value();
        if (ci.chunk_start_offset < header_end || ci.chunk_length < kRecordPrefixBytes ||
            ci.chunk_length > data_end_ - std::min(data_end_, ci.chunk_start_offset) ||
            ci.message_index_length > data_end_ - ci.chunk_start_offset - ci.chunk_length) {
          return invalid_input(context + "Chunk Index points outside the data section");
        }
        if (!adds_up(chunk_bytes, ci.chunk_length + ci.message_index_length)) {
          return invalid_input(context + "the Chunk Indexes cover more bytes than the data section holds");
        }
        if (ci.uncompressed_size > kMaxChunkBytes) {
          return Error{ErrorKind::kUnsupported, context + "chunk of " + std::to_string(ci.uncompressed_size) +
                                                    " bytes uncompressed is over this reader's limit"};
        }
        chunks_.push_back(ci);
        break;
      }
      case Opcode::kAttachmentIndex: {
        auto a = decode_attachment_index(content);
        if (!a) return a.error().with_context(context);
        if (a->offset < header_end || a->length > data_end_ - std::min(data_end_, a->offset)) {
          return invalid_input(context + "Attachment Index points outside the data section");
        }
        if (!adds_up(attachment_bytes, a->length)) {
          return invalid_input(context + "the Attachment Indexes cover more bytes than the data section holds");
        }
        attachment_indexes_.push_back(std::move(a.value()));
        break;
      }
      case Opcode::kMetadataIndex: {
        auto m = decode_metadata_index(content);
        if (!m) return m.error().with_context(context);
        if (m->offset < header_end || m->length > data_end_ - std::min(data_end_, m->offset)) {
          return invalid_input(context + "Metadata Index points outside the data section");
        }
        if (!adds_up(metadata_bytes, m->length)) {
          return invalid_input(context + "the Metadata Indexes cover more bytes than the data section holds");
        }
        metadata_indexes_.push_back(std::move(m.value()));
        break;
      }
      case Opcode::kStatistics: {
        auto s = decode_statistics(content);
        if (!s) return s.error().with_context(context);
        stats_record_ = std::move(s.value());
        break;
      }
      default:
        break;  // Summary Offsets (not needed: the whole summary is read), private records
    }
  }
  for (const auto& [id, c] : channels_) {
    if (c.schema_id != 0 && !schemas_.contains(c.schema_id)) {
      return invalid_input(path + ": channel " + std::to_string(id) + " ('" + c.topic + "') names schema " +
                           std::to_string(c.schema_id) + ", which the summary lacks");
    }
  }
  return {};
}

Result<void> Reader::read_message_indexes() {
  const std::string& path = file_.path();
  for (std::size_t i = 0; i < chunks_.size(); ++i) {
    const ChunkIndex& ci = chunks_[i];
    auto add = [&](const MessageIndex& mi) -> Result<void> {
      if (!channels_.contains(mi.channel_id)) {
        return invalid_input(path + ": chunk at offset " + std::to_string(ci.chunk_start_offset) +
                             " indexes messages of channel " + std::to_string(mi.channel_id) +
                             ", which the summary lacks");
      }
      auto& refs = index_[mi.channel_id];
      for (const auto& [t, offset] : mi.records) {
        if (offset >= ci.uncompressed_size) {
          return invalid_input(path + ": message index entry points past its chunk's records");
        }
        refs.push_back(MessageRef{mi.channel_id, t, i, offset});
      }
      return {};
    };
    if (ci.message_index_offsets.empty() || ci.message_index_length == 0) {
      // No message indexes (another writer's choice): index the chunk's records.
      auto records = chunk(i);
      if (!records) return records.error();
      auto built = index_chunk_records(*records.value());
      if (!built) return built.error().with_context(path + ": ");
      for (const auto& [channel, mi] : built.value()) {
        if (auto r = add(mi); !r) return r;
      }
      continue;
    }
    const std::uint64_t start = ci.chunk_start_offset + ci.chunk_length;
    auto region = file_.read(start, ci.message_index_length);
    if (!region) return region.error();
    std::size_t pos = 0;
    for (;;) {
      auto rec = next_record(*region, &pos);
      if (!rec) return rec.error().with_context(path + ": message indexes after chunk at " + std::to_string(ci.chunk_start_offset) + ": ");
      if (!rec.value()) break;
      if (rec.value()->opcode != static_cast<std::uint8_t>(Opcode::kMessageIndex)) continue;
      auto mi = decode_message_index(rec.value()->content);
      if (!mi) return mi.error().with_context(path + ": ");
      if (auto r = add(mi.value()); !r) return r;
    }
  }
  for (auto& [channel, refs] : index_) {
    std::stable_sort(refs.begin(), refs.end(), [&](const MessageRef& a, const MessageRef& b) { return ref_less(a, b, chunks_); });
  }

  if (stats_record_) {
    statistics_ = *stats_record_;
  } else {
    Statistics s;
    s.schema_count = static_cast<std::uint16_t>(schemas_.size());
    s.channel_count = static_cast<std::uint32_t>(channels_.size());
    s.attachment_count = static_cast<std::uint32_t>(attachment_indexes_.size());
    s.metadata_count = static_cast<std::uint32_t>(metadata_indexes_.size());
    s.chunk_count = static_cast<std::uint32_t>(chunks_.size());
    for (const auto& [channel, refs] : index_) {
      s.channel_message_counts[channel] = refs.size();
      if (refs.empty()) continue;
      if (s.message_count == 0) {
        s.message_start_time_ns = refs.front().log_time_ns;
        s.message_end_time_ns = refs.back().log_time_ns;
      }
      s.message_start_time_ns = std::min(s.message_start_time_ns, refs.front().log_time_ns);
      s.message_end_time_ns = std::max(s.message_end_time_ns, refs.back().log_time_ns);
      s.message_count += refs.size();
    }
    statistics_ = s;
  }
  return {};
}

std::optional<std::uint16_t> Reader::channel_by_topic(const std::string& topic) const {
  for (const auto& [id, c] : channels_) {
    if (c.topic == topic) return id;
  }
  return std::nullopt;
}

const std::vector<MessageRef>& Reader::index(std::uint16_t channel_id) const {
  static const std::vector<MessageRef> kNone;
  const auto it = index_.find(channel_id);
  return it == index_.end() ? kNone : it->second;
}

Result<std::vector<std::uint8_t>> Reader::read_record(std::uint64_t offset, std::uint64_t length, Opcode opcode) const {
  if (length < kRecordPrefixBytes || offset > data_end_ || length > data_end_ - offset) {
    return invalid_input(file_.path() + ": record at offset " + std::to_string(offset) + " lies outside the data section");
  }
  std::array<std::uint8_t, kRecordPrefixBytes> prefix{};
  if (auto r = file_.read_into(offset, prefix); !r) return r.error();
  ByteReader p(prefix);
  const std::uint8_t op = p.u8();
  const std::uint64_t content_length = p.u64();
  if (op != static_cast<std::uint8_t>(opcode) || content_length != length - kRecordPrefixBytes) {
    return invalid_input(file_.path() + ": the index points at offset " + std::to_string(offset) +
                         ", where no such record of that length starts");
  }
  return file_.read(offset + kRecordPrefixBytes, content_length);
}

Result<std::shared_ptr<const std::vector<std::uint8_t>>> Reader::chunk(std::size_t i) {
  for (auto it = cache_.begin(); it != cache_.end(); ++it) {
    if (it->first == i) {
      cache_.splice(cache_.begin(), cache_, it);
      return cache_.front().second;
    }
  }
  const ChunkIndex& ci = chunks_[i];
  const std::string context = file_.path() + ": chunk at offset " + std::to_string(ci.chunk_start_offset) + ": ";
  auto content = read_record(ci.chunk_start_offset, ci.chunk_length, Opcode::kChunk);
  if (!content) return content.error().with_context(context);
  auto view = decode_chunk(*content);
  if (!view) return view.error().with_context(context);
  auto records = chunk_records(view.value(), decompressor_);
  if (!records) return records.error().with_context(context);
  auto shared = std::make_shared<const std::vector<std::uint8_t>>(std::move(records.value()));
  cache_.emplace_front(i, shared);
  cached_bytes_ += shared->size();
  // At most cache_chunks_ chunks and kCacheBytes, but always the newest one.
  while (cache_.size() > 1 && (cache_.size() > cache_chunks_ || cached_bytes_ > kCacheBytes)) {
    cached_bytes_ -= cache_.back().second->size();
    cache_.pop_back();
  }
  return shared;
}

Result<Message> Reader::read(const MessageRef& ref) {
  if (ref.chunk >= chunks_.size()) return invalid_input(file_.path() + ": message ref names chunk " + std::to_string(ref.chunk) + ", which does not exist");
  auto records = chunk(ref.chunk);
  if (!records) return records.error();
  const auto& bytes = *records.value();
  if (ref.offset >= bytes.size()) return invalid_input(file_.path() + ": message ref points past its chunk's records");
  std::size_t pos = static_cast<std::size_t>(ref.offset);
  auto rec = next_record(bytes, &pos);
  if (!rec) return rec.error().with_context(file_.path() + ": ");
  if (!rec.value() || rec.value()->opcode != static_cast<std::uint8_t>(Opcode::kMessage)) {
    return invalid_input(file_.path() + ": message ref points at no Message record");
  }
  auto m = decode_message(rec.value()->content);
  if (!m) return m.error().with_context(file_.path() + ": ");
  if (m->channel_id != ref.channel_id) {
    return invalid_input(file_.path() + ": message ref of channel " + std::to_string(ref.channel_id) +
                         " points at a message of channel " + std::to_string(m->channel_id));
  }
  return Message{m->channel_id, m->sequence, m->log_time_ns, m->publish_time_ns, {m->data.begin(), m->data.end()}};
}

Result<void> Reader::read_messages(std::uint64_t start_ns, std::uint64_t end_ns,
                                   const std::function<bool(const Message&)>& visit) {
  if (end_ns <= start_ns) return {};
  std::vector<MessageRef> refs;
  const auto by_time = [](const MessageRef& r, std::uint64_t t) { return r.log_time_ns < t; };
  for (const auto& [channel, all] : index_) {
    const auto first = std::lower_bound(all.begin(), all.end(), start_ns, by_time);
    const auto last = std::lower_bound(first, all.end(), end_ns, by_time);
    refs.insert(refs.end(), first, last);
  }
  std::sort(refs.begin(), refs.end(), [&](const MessageRef& a, const MessageRef& b) { return ref_less(a, b, chunks_); });
  for (const auto& ref : refs) {
    auto m = read(ref);
    if (!m) return m.error();
    if (!visit(m.value())) break;
  }
  return {};
}

Result<std::vector<AttachmentInfo>> Reader::attachments() {
  std::vector<AttachmentInfo> out;
  for (const auto& ai : attachment_indexes_) {
    auto content = read_record(ai.offset, ai.length, Opcode::kAttachment);
    if (!content) return content.error();
    auto a = decode_attachment(*content);
    if (!a) return a.error().with_context(file_.path() + ": attachment at offset " + std::to_string(ai.offset) + ": ");
    out.push_back(std::move(a.value()));
  }
  return out;
}

Result<std::vector<MetadataInfo>> Reader::metadata() {
  std::vector<MetadataInfo> out;
  for (const auto& mi : metadata_indexes_) {
    auto content = read_record(mi.offset, mi.length, Opcode::kMetadata);
    if (!content) return content.error();
    auto m = decode_metadata(*content);
    if (!m) return m.error().with_context(file_.path() + ": metadata at offset " + std::to_string(mi.offset) + ": ");
    out.push_back(std::move(m.value()));
  }
  return out;
}

}  // namespace flockxr::mcap
