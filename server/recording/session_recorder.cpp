#include "recording/session_recorder.hpp"

#include "mcap/writer.hpp"
#include "protocol/codec.hpp"
#include "recording/topics.hpp"
#include "recording/wire_schema.hpp"

#include <cctype>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <system_error>

namespace flockxr::recording {
namespace {

using Clock = std::chrono::steady_clock;

std::uint64_t unix_now_ns() {
  return static_cast<std::uint64_t>(
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch()).count());
}

mcap::Compression mcap_compression(ChunkCompression c) {
  switch (c) {
    case ChunkCompression::kZstd: return mcap::Compression::kZstd;
    case ChunkCompression::kLz4: return mcap::Compression::kLz4;
    default: return mcap::Compression::kNone;
  }
}

std::span<const std::uint8_t> bytes_of(const std::string& s) {
  return {reinterpret_cast<const std::uint8_t*>(s.data()), s.size()};
}

/// A frame on one of the flatbuffers topics.
struct FrameItem {
  std::uint64_t unix_ns;
  std::string_view topic;
  protocol::Frame frame;
};
struct CommandItem {
  std::uint64_t unix_ns;
  protocol::RecordedCommand command;
};
struct LinkItem {
  std::uint64_t unix_ns;
  std::string topic, type, definition;
  std::vector<std::uint8_t> cdr;
};
using Item = std::variant<FrameItem, CommandItem, LinkItem>;

}  // namespace

struct SessionRecorder::Impl {
  RecordingConfig config;
  std::unique_ptr<mcap::Writer> writer;
  std::map<std::string_view, std::uint16_t> envelope_channels;
  std::uint16_t command_channel = 0;
  std::map<std::string, std::uint16_t> link_channels;  ///< by ROS 2 topic (writer thread)
  std::map<std::string, std::uint16_t> link_schemas;   ///< by ROS 2 type (writer thread)

  mutable std::mutex mutex;
  std::condition_variable wake;
  std::deque<Item> queue;
  std::size_t queued_bytes = 0;
  bool stopping = false;
  bool stopped = false;  ///< the writer thread is done (or was never needed)
  std::atomic<bool> failed{false};
  std::function<void(const std::string&)> on_stopped;
  RecorderCounters counters;
  std::thread thread;

  /// Queued bytes that wake the writer before its flush period ends [bytes]: the caller never
  /// wakes it per message (a wake per frame cost the session's thread a context switch).
  static constexpr std::size_t kWakeBytes = 256u << 10;

  /// Queues an item of `bytes`, or counts it dropped.
  void push(std::size_t bytes, Item item) {
    if (failed) return;
    bool wake_now;
    {
      std::lock_guard lock(mutex);
      if (stopping) return;
      if (queued_bytes + bytes > config.max_queue_bytes) {
        ++counters.messages_dropped;
        return;
      }
      queued_bytes += bytes;
      queue.push_back(std::move(item));
      wake_now = queued_bytes >= kWakeBytes && queued_bytes - bytes < kWakeBytes;
    }
    if (wake_now) wake.notify_one();
  }

  /// Ends the recording early: tells the owner once, drops what waits.
  void fail(const std::string& reason) {
    if (failed.exchange(true)) return;
    std::function<void(const std::string&)> tell;
    {
      std::lock_guard lock(mutex);
      queue.clear();
      queued_bytes = 0;
      tell = on_stopped;
    }
    if (tell) tell(reason);
  }

  Result<std::uint16_t> link_channel(const LinkItem& item) {
    if (const auto it = link_channels.find(item.topic); it != link_channels.end()) return it->second;
    auto schema = link_schemas.find(item.type);
    if (schema == link_schemas.end()) {
      auto id = writer->add_schema(item.type, "ros2msg", bytes_of(item.definition));
      if (!id) return id.error();
      schema = link_schemas.emplace(item.type, *id).first;
    }
    auto id = writer->add_channel(item.topic, "cdr", schema->second, {});
    if (!id) return id.error();
    link_channels.emplace(item.topic, *id);
    return *id;
  }

  Result<void> write(const Item& item) {
    return std::visit(
        [&](const auto& m) -> Result<void> {
          using T = std::decay_t<decltype(m)>;
          if constexpr (std::is_same_v<T, FrameItem>) {
            return writer->write(envelope_channels.at(m.topic), m.unix_ns, m.unix_ns, *m.frame);
          } else if constexpr (std::is_same_v<T, CommandItem>) {
            const auto bytes = protocol::encode_recorded_command(m.command);
            return writer->write(command_channel, m.unix_ns, m.unix_ns, bytes);
          } else {
            auto channel = link_channel(m);
            if (!channel) return channel.error();
            return writer->write(*channel, m.unix_ns, m.unix_ns, m.cdr);
          }
        },
        item);
  }

  void run() {
    const auto flush_period = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(config.flush_period_s));
    auto next_flush = Clock::now() + flush_period;
    std::deque<Item> batch;
    for (;;) {
      bool done;
      {
        std::unique_lock lock(mutex);
        wake.wait_until(lock, next_flush, [&] { return queued_bytes >= kWakeBytes || stopping; });
        batch.swap(queue);
        queued_bytes = 0;
        done = stopping;
      }
      std::uint64_t written = 0;
      for (const auto& item : batch) {
        if (failed) break;
        if (auto r = write(item); !r) {
          fail("recording " + writer_path + " stopped: " + r.error().reason);
          break;
        }
        ++written;
        if (writer->bytes_written() + writer->buffered_bytes() >= config.max_bytes) break;
      }
      batch.clear();
      {
        std::lock_guard lock(mutex);  // once per batch: the session's pushes never wait on a write
        counters.messages_written += written;
        counters.bytes_written = writer->bytes_written();
      }
      if (!failed && writer->bytes_written() + writer->buffered_bytes() >= config.max_bytes) {
        close_file("the size limit");
        fail("recording " + writer_path + " stopped at its size limit of " + std::to_string(config.max_bytes >> 20) +
             " MiB (the file is complete; the session goes on)");
      }
      if (!failed && Clock::now() >= next_flush) {
        if (auto r = writer->flush(); !r) fail("recording " + writer_path + " stopped: " + r.error().reason);
        next_flush = Clock::now() + flush_period;
      }
      if (done) break;
    }
    if (!failed) close_file("stop");
  }

  /// Writes the end of the file: counts as metadata, then the summary and footer.
  void close_file(const char* why) {
    if (closed) return;
    closed = true;
    RecorderCounters c;
    {
      std::lock_guard lock(mutex);
      c = counters;
    }
    (void)writer->add_metadata("recording_end", {{"reason", why},
                                                 {"messages_written", std::to_string(c.messages_written)},
                                                 {"messages_dropped", std::to_string(c.messages_dropped)}});
    if (auto r = writer->close(); !r) fail("recording " + writer_path + ": closing failed: " + r.error().reason);
    std::lock_guard lock(mutex);
    counters.bytes_written = writer->bytes_written();
  }

  std::string writer_path;
  bool closed = false;
};

std::string recording_file_name(const std::string& session, std::uint64_t unix_ns) {
  std::string name;
  for (const char c : session)
    name += (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_') ? c : '_';
  if (name.empty()) name = "session";
  const std::time_t t = static_cast<std::time_t>(unix_ns / 1'000'000'000ull);
  std::tm utc{};
  gmtime_r(&t, &utc);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%dT%H%M%SZ", &utc);
  return name + "_" + stamp + ".mcap";
}

Result<std::unique_ptr<SessionRecorder>> SessionRecorder::start(const RecordingConfig& config, const RecordingInfo& info) {
  std::error_code ec;
  std::filesystem::create_directories(config.directory, ec);
  if (ec) return io_error("recording directory " + config.directory + ": " + ec.message());
  const std::uint64_t started = unix_now_ns();
  const std::string base = recording_file_name(info.session, started);
  std::filesystem::path path = std::filesystem::path(config.directory) / base;
  for (int n = 2; std::filesystem::exists(path); ++n)
    path = std::filesystem::path(config.directory) / (base.substr(0, base.size() - 5) + "_" + std::to_string(n) + ".mcap");

  auto impl = std::make_unique<Impl>();
  impl->config = config;
  impl->writer_path = path.string();
  mcap::WriterOptions options;
  options.compression = mcap_compression(config.compression);
  options.chunk_max_duration_ns = static_cast<std::uint64_t>(config.flush_period_s * 1e9);
  auto writer = mcap::Writer::open(path.string(), options);
  if (!writer) return writer.error();
  impl->writer = std::move(*writer);
  auto& w = *impl->writer;

  auto envelope = w.add_schema("flockxr.wire.Envelope", "flatbuffer", wire_binary_schema());
  if (!envelope) return envelope.error();
  for (const auto topic : kEnvelopeTopics) {
    auto id = w.add_channel(std::string(topic), "flatbuffer", *envelope, {});
    if (!id) return id.error();
    impl->envelope_channels[topic] = *id;
  }
  auto command = w.add_schema("flockxr.wire.RecordedCommand", "flatbuffer", wire_binary_schema());
  if (!command) return command.error();
  auto commands = w.add_channel(std::string(topic::kCommands), "flatbuffer", *command, {});
  if (!commands) return commands.error();
  impl->command_channel = *commands;

  if (auto r = w.add_metadata("flockxr", {{"session", info.session},
                                          {"scenario_path", info.scenario_path},
                                          {"started_unix_ns", std::to_string(started)},
                                          {"protocol_version", std::to_string(protocol::kProtocolVersion)}});
      !r)
    return r.error();
  if (auto r = w.add_metadata("server_config", info.server_config); !r) return r.error();
  if (auto r = w.add_attachment("scenario.yaml", "application/yaml", started, bytes_of(info.scenario_yaml)); !r)
    return r.error();
  if (auto r = w.flush(); !r) return r.error();

  std::unique_ptr<SessionRecorder> recorder(new SessionRecorder(path.string(), std::move(impl)));
  Impl* raw = recorder->impl_.get();
  raw->thread = std::thread([raw] { raw->run(); });
  return recorder;
}

SessionRecorder::SessionRecorder(std::string path, std::unique_ptr<Impl> impl) : path_(std::move(path)), impl_(std::move(impl)) {}

SessionRecorder::~SessionRecorder() { stop(); }

void SessionRecorder::frame(const protocol::Frame& frame) {
  if (!frame) return;
  const auto topic = topic_of(protocol::server_message_of(frame));
  if (topic.empty()) return;
  impl_->push(frame->size(), FrameItem{unix_now_ns(), topic, frame});
}

void SessionRecorder::command(const protocol::RecordedCommand& command) {
  impl_->push(sizeof(command) + command.member_name.size() + command.refusal.size(), CommandItem{unix_now_ns(), command});
}

void SessionRecorder::link_sample(std::string topic, std::string type, std::string definition, std::uint64_t unix_ns,
                                  std::vector<std::uint8_t> cdr) {
  const std::size_t bytes = cdr.size() + topic.size() + type.size();
  impl_->push(bytes, LinkItem{unix_ns, std::move(topic), std::move(type), std::move(definition), std::move(cdr)});
}

void SessionRecorder::on_stopped(std::function<void(const std::string&)> callback) {
  std::lock_guard lock(impl_->mutex);
  impl_->on_stopped = std::move(callback);
}

void SessionRecorder::stop() {
  {
    std::lock_guard lock(impl_->mutex);
    if (impl_->stopping) return;
    impl_->stopping = true;
  }
  impl_->wake.notify_one();
  if (impl_->thread.joinable()) impl_->thread.join();
}

RecorderCounters SessionRecorder::counters() const {
  std::lock_guard lock(impl_->mutex);
  return impl_->counters;
}

}  // namespace flockxr::recording
