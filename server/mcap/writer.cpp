#include "mcap/writer.hpp"

#include <limits>
#include <utility>

namespace flockxr::mcap {

Result<std::unique_ptr<Writer>> Writer::open(const std::string& path, WriterOptions options) {
  auto file = OutputFile::create(path);
  if (!file) return file.error();
  std::vector<std::uint8_t> head(kMagic.begin(), kMagic.end());
  encode_header(head, Header{options.profile, options.library});
  if (auto r = file->append(head); !r) return r.error();
  return std::unique_ptr<Writer>(new Writer(std::move(file.value()), std::move(options)));
}

Writer::Writer(OutputFile file, WriterOptions options) : file_(std::move(file)), options_(std::move(options)) {}

Writer::~Writer() {
  if (!closed_ && !failed_) (void)close();
}

std::optional<Error> Writer::unusable() const {
  if (failed_) return failed_;
  if (closed_) return Error{ErrorKind::kRefused, file_.path() + ": the writer is closed"};
  return std::nullopt;
}

Result<void> Writer::fail(const Error& e) {
  failed_ = e;
  return e;
}

Result<std::uint16_t> Writer::add_schema(const std::string& name, const std::string& encoding,
                                         std::span<const std::uint8_t> data) {
  if (auto e = unusable()) return *e;
  for (const auto& [id, s] : summary_.schemas()) {
    if (s.name == name && s.encoding == encoding && std::equal(s.data.begin(), s.data.end(), data.begin(), data.end())) {
      return id;
    }
  }
  if (summary_.schemas().size() >= std::numeric_limits<std::uint16_t>::max()) {
    return Error{ErrorKind::kRefused, file_.path() + ": no schema id left (65535 in use)"};
  }
  if (data.size() > std::numeric_limits<std::uint32_t>::max()) {
    return invalid_input(file_.path() + ": schema '" + name + "' is larger than 4 GiB");
  }
  SchemaInfo s{static_cast<std::uint16_t>(summary_.schemas().size() + 1), name, encoding, {data.begin(), data.end()}};
  scratch_.clear();
  encode_schema(scratch_, s);
  if (auto r = file_.append(scratch_); !r) return fail(r.error()).error();
  summary_.add_schema(s);
  return s.id;
}

Result<std::uint16_t> Writer::add_channel(const std::string& topic, const std::string& message_encoding,
                                          std::uint16_t schema_id, const std::map<std::string, std::string>& metadata) {
  if (auto e = unusable()) return *e;
  if (schema_id != 0 && !summary_.has_schema(schema_id)) {
    return invalid_input(file_.path() + ": channel '" + topic + "' names schema " + std::to_string(schema_id) +
                         ", which was not added");
  }
  for (const auto& [id, c] : summary_.channels()) {
    if (c.topic == topic && c.message_encoding == message_encoding && c.schema_id == schema_id && c.metadata == metadata) {
      return id;
    }
  }
  if (summary_.channels().size() >= std::numeric_limits<std::uint16_t>::max()) {
    return Error{ErrorKind::kRefused, file_.path() + ": no channel id left (65535 in use)"};
  }
  ChannelInfo c{static_cast<std::uint16_t>(summary_.channels().size() + 1), schema_id, topic, message_encoding, metadata};
  scratch_.clear();
  encode_channel(scratch_, c);
  if (auto r = file_.append(scratch_); !r) return fail(r.error()).error();
  summary_.add_channel(c);
  return c.id;
}

Result<void> Writer::write(std::uint16_t channel_id, std::uint64_t log_time_ns, std::uint64_t publish_time_ns,
                           std::span<const std::uint8_t> data) {
  if (auto e = unusable()) return *e;
  if (!summary_.has_channel(channel_id)) {
    return invalid_input(file_.path() + ": message on channel " + std::to_string(channel_id) + ", which was not added");
  }
  // A Message record must fit in a chunk a reader accepts.
  constexpr std::uint64_t kMessageRecordOverhead = kRecordPrefixBytes + 22;
  if (data.size() > kMaxChunkBytes - kMessageRecordOverhead) {
    return invalid_input(file_.path() + ": message of " + std::to_string(data.size()) + " bytes is over the chunk limit of " +
                         std::to_string(kMaxChunkBytes) + " bytes");
  }
  if (!chunk_.empty() && chunk_.size() + kMessageRecordOverhead + data.size() > kMaxChunkBytes) {
    if (auto r = close_chunk(); !r) return r;
  }
  std::uint32_t& seq = next_sequence_[channel_id];
  chunk_.add_message(channel_id, seq, log_time_ns, publish_time_ns, data);
  ++seq;
  const bool full = chunk_.size() >= options_.chunk_size_bytes;
  const bool long_enough = options_.chunk_max_duration_ns > 0 && chunk_.duration_ns() >= options_.chunk_max_duration_ns;
  if (full || long_enough) return close_chunk();
  return {};
}

Result<void> Writer::add_attachment(const std::string& name, const std::string& media_type, std::uint64_t log_time_ns,
                                    std::span<const std::uint8_t> data) {
  if (auto e = unusable()) return *e;
  scratch_.clear();
  encode_attachment(scratch_, log_time_ns, log_time_ns, name, media_type, data);
  AttachmentIndex index{file_.size(), scratch_.size(), log_time_ns, log_time_ns, data.size(), name, media_type};
  if (auto r = file_.append(scratch_); !r) return fail(r.error());
  summary_.add_attachment(index);
  if (scratch_.capacity() > (std::size_t{4} << 20)) std::vector<std::uint8_t>().swap(scratch_);  // keep no big buffer
  return {};
}

Result<void> Writer::add_metadata(const std::string& name, const std::map<std::string, std::string>& entries) {
  if (auto e = unusable()) return *e;
  scratch_.clear();
  encode_metadata(scratch_, MetadataInfo{name, entries});
  MetadataIndex index{file_.size(), scratch_.size(), name};
  if (auto r = file_.append(scratch_); !r) return fail(r.error());
  summary_.add_metadata(index);
  return {};
}

Result<void> Writer::close_chunk() {
  if (chunk_.empty()) return {};
  auto finished = chunk_.finish(options_.compression, compressor_, file_.size());
  if (!finished) return fail(finished.error().with_context(file_.path() + ": "));
  if (auto r = file_.append(finished->bytes); !r) return fail(r.error());
  summary_.add_chunk(finished->index, finished->messages_per_channel);
  return {};
}

Result<void> Writer::flush() {
  if (auto e = unusable()) return *e;
  return close_chunk();
}

Result<void> Writer::close() {
  if (closed_) return failed_ ? Result<void>(*failed_) : Result<void>();
  if (failed_) {
    closed_ = true;
    (void)file_.close();
    return *failed_;
  }
  auto result = [&]() -> Result<void> {
    if (auto r = close_chunk(); !r) return r;
    const auto tail = summary_.encode_tail(file_.size(), file_.crc());
    if (auto r = file_.append(tail); !r) return fail(r.error());
    if (auto r = file_.close(); !r) return fail(r.error());
    return {};
  }();
  closed_ = true;
  if (file_.is_open()) (void)file_.close();
  return result;
}

}  // namespace flockxr::mcap
