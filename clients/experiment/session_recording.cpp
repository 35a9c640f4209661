#include "session_recording.hpp"

#include "mcap/file_io.hpp"
#include "protocol/server_frames.hpp"
#include "recorded_command.hpp"
#include "recording/topics.hpp"

#include <algorithm>
#include <tuple>
#include <vector>

namespace flockxr::experiment {
namespace {

bool is_magic(const std::vector<std::uint8_t>& bytes) {
  return bytes.size() == mcap::kMagic.size() && std::equal(bytes.begin(), bytes.end(), mcap::kMagic.begin());
}

/// Tells a file that is not MCAP and one that was never closed apart before the reader opens
/// it, so that the second gets the command that repairs it.
Result<void> check_ends(const std::string& path) {
  auto file = mcap::InputFile::open(path);
  if (!file) return file.error();
  const std::uint64_t size = file->size();
  const std::uint64_t magic = mcap::kMagic.size();
  auto head = file->read(0, std::min(size, magic));
  if (!head) return head.error();
  if (!is_magic(*head)) return invalid_input(path + ": not an MCAP recording (it does not begin with the MCAP magic)");
  auto tail = size >= 2 * magic ? file->read(size - magic, magic) : Result<std::vector<std::uint8_t>>(std::vector<std::uint8_t>{});
  if (!tail) return tail.error();
  if (!is_magic(*tail))
    return invalid_input(path + ": the recording was cut short (the server was killed, or is still recording it): "
                                "stop the server, or run `flockxr-server --recover " + path +
                         "` and analyse the .recovered.mcap file it writes");
  return {};
}

std::string topic_name(std::string_view topic) { return std::string(topic); }

}  // namespace

SessionRecording::SessionRecording(std::string path, std::unique_ptr<mcap::Reader> reader,
                                   std::optional<std::string> scenario_yaml)
    : path_(std::move(path)), reader_(std::move(reader)), scenario_yaml_(std::move(scenario_yaml)) {}

Result<SessionRecording> SessionRecording::open(const std::string& path) {
  if (auto r = check_ends(path); !r) return r.error();
  auto reader = mcap::Reader::open(path);
  if (!reader) return reader.error();
  const auto team = (*reader)->channel_by_topic(topic_name(recording::topic::kTeamState));
  if (!team || (*reader)->channels().at(*team).message_encoding != "flatbuffer")
    return invalid_input(path + ": an MCAP file, but not a FlockXR session recording (no flatbuffers channel " +
                         topic_name(recording::topic::kTeamState) + ")");
  auto attachments = (*reader)->attachments();
  if (!attachments) return attachments.error();
  std::optional<std::string> scenario;
  for (const auto& a : *attachments)
    if (a.name == kScenarioAttachment) scenario = std::string(a.data.begin(), a.data.end());
  return SessionRecording(path, std::move(*reader), std::move(scenario));
}

std::size_t SessionRecording::team_state_messages() const {
  const auto team = reader_->channel_by_topic(topic_name(recording::topic::kTeamState));
  return team ? reader_->index(*team).size() : 0;
}

Result<void> SessionRecording::for_each_event(const std::function<bool(const RecordedEvent&)>& visit) {
  const std::string topics[] = {topic_name(recording::topic::kTeamState), topic_name(recording::topic::kControlStatus),
                                topic_name(recording::topic::kCommands)};
  std::vector<mcap::MessageRef> refs;
  for (const auto& topic : topics)
    if (const auto id = reader_->channel_by_topic(topic)) {
      const auto& index = reader_->index(*id);
      refs.insert(refs.end(), index.begin(), index.end());
    }
  // File order, not log-time order: the wall clock the recorder stamps with may step back.
  const auto& chunks = reader_->chunk_indexes();
  std::sort(refs.begin(), refs.end(), [&](const mcap::MessageRef& a, const mcap::MessageRef& b) {
    return std::tuple(chunks[a.chunk].chunk_start_offset, a.offset) < std::tuple(chunks[b.chunk].chunk_start_offset, b.offset);
  });
  const auto commands = reader_->channel_by_topic(topics[2]);
  for (const auto& ref : refs) {
    auto message = reader_->read(ref);
    if (!message) return message.error();
    const std::string& topic = reader_->channels().at(ref.channel_id).topic;
    auto where = [&] { return path_ + ": " + topic + " message " + std::to_string(message->sequence) + ": "; };
    if (commands && ref.channel_id == *commands) {
      auto target = decode_recorded_user_target(message->data);
      if (!target) return target.error().with_context(where());
      if (*target && !visit(**target)) return {};
      continue;
    }
    auto frame = protocol::decode_server_frame(message->data);
    if (!frame) return frame.error().with_context(where());
    if (const auto* s = std::get_if<protocol::TeamState>(&*frame)) {
      if (!visit(*s)) return {};
    } else if (const auto* c = std::get_if<protocol::ControlStatus>(&*frame)) {
      if (!visit(*c)) return {};
    } else {
      return invalid_input(where() + "holds another kind of frame than its topic's");
    }
  }
  return {};
}

}  // namespace flockxr::experiment
