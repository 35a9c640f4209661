#include "replay/replay_timeline.hpp"

#include "map/core/voxel_key.hpp"
#include "mcap/reader.hpp"
#include "protocol/codec.hpp"
#include "protocol/server_frames.hpp"
#include "recording/topics.hpp"

#include <algorithm>
#include <filesystem>
#include <unordered_set>

namespace flockxr::replay {

/// The recording's channel of each topic a replay reads (absent topics stay empty).
struct ReplayTimeline::Channels {
  std::optional<std::uint16_t> team_state, snapshot, delta, plan, control_status, members, goal, drone_report, notice;

  /// Every broadcast topic (snapshots included), in a fixed order.
  std::vector<std::uint16_t> broadcast() const {
    std::vector<std::uint16_t> out;
    for (const auto& c : {team_state, snapshot, delta, plan, control_status, members, goal, drone_report, notice})
      if (c) out.push_back(*c);
    return out;
  }
};

namespace {

/// The last message of `index` logged at or before `unix_ns`; none when there is none.
const mcap::MessageRef* last_at_or_before(const std::vector<mcap::MessageRef>& index, std::uint64_t unix_ns) {
  const auto it = std::upper_bound(index.begin(), index.end(), unix_ns,
                                   [](std::uint64_t t, const mcap::MessageRef& r) { return t < r.log_time_ns; });
  return it == index.begin() ? nullptr : &*std::prev(it);
}

protocol::Frame frame_of(std::vector<std::uint8_t>&& data) {
  return std::make_shared<const std::vector<std::uint8_t>>(std::move(data));
}

}  // namespace

Result<std::unique_ptr<ReplayTimeline>> ReplayTimeline::open(const std::string& path) {
  auto reader = mcap::Reader::open(path);
  if (!reader) {
    if (reader.error().reason.find("incomplete") == std::string::npos) return reader.error();
    return Error{reader.error().kind, path + ": the recording was not closed (the server was killed or the disk filled): "
                                      "`flockxr-server --recover " + path + "` rewrites it as a complete file"};
  }
  auto& r = **reader;
  auto channels = std::make_unique<Channels>();
  namespace t = recording::topic;
  channels->team_state = r.channel_by_topic(std::string(t::kTeamState));
  channels->snapshot = r.channel_by_topic(std::string(t::kMapSnapshot));
  channels->delta = r.channel_by_topic(std::string(t::kMapDelta));
  channels->plan = r.channel_by_topic(std::string(t::kPlan));
  channels->control_status = r.channel_by_topic(std::string(t::kControlStatus));
  channels->members = r.channel_by_topic(std::string(t::kMembers));
  channels->goal = r.channel_by_topic(std::string(t::kGoal));
  channels->drone_report = r.channel_by_topic(std::string(t::kDroneReport));
  channels->notice = r.channel_by_topic(std::string(t::kNotice));
  if (!channels->team_state) return invalid_input(path + ": not a FlockXR recording (no " + std::string(t::kTeamState) + " channel)");

  std::uint64_t start = UINT64_MAX, end = 0;
  for (const auto id : channels->broadcast()) {
    const auto& index = r.index(id);
    if (index.empty()) continue;
    start = std::min(start, index.front().log_time_ns);
    end = std::max(end, index.back().log_time_ns);
  }
  if (start > end) return invalid_input(path + ": the recording holds no session messages");

  std::string session = std::filesystem::path(path).stem().string();
  auto metadata = r.metadata();
  if (!metadata) return metadata.error();
  for (const auto& m : *metadata)
    if (m.name == "flockxr")
      if (const auto it = m.entries.find("session"); it != m.entries.end() && !it->second.empty()) session = it->second;

  std::unique_ptr<ReplayTimeline> timeline(new ReplayTimeline(std::move(*reader), std::move(channels)));
  timeline->start_ns_ = start;
  timeline->end_ns_ = end;
  timeline->session_ = std::move(session);
  // The map's resolution, for the empty map before the first snapshot.
  if (const auto snap = timeline->channels_->snapshot; snap && !timeline->reader_->index(*snap).empty()) {
    auto first = timeline->reader_->read(timeline->reader_->index(*snap).front());
    if (!first) return first.error();
    if (auto decoded = protocol::decode_server_frame(first->data))
      if (const auto* s = std::get_if<protocol::OccupancySnapshot>(&*decoded)) timeline->resolution_m_ = s->resolution_m;
  }
  return timeline;
}

ReplayTimeline::ReplayTimeline(std::unique_ptr<mcap::Reader> reader, std::unique_ptr<Channels> channels)
    : reader_(std::move(reader)), channels_(std::move(channels)) {}

ReplayTimeline::~ReplayTimeline() = default;

Result<std::vector<protocol::Frame>> ReplayTimeline::state_at(std::uint64_t unix_ns, std::uint64_t& map_version) {
  std::vector<protocol::Frame> out;
  // The map: the last snapshot, then every delta after it that chains on; before the first
  // snapshot, an empty map (the viewer's map must not stay at a later moment's).
  const auto* snapshot_ref = channels_->snapshot ? last_at_or_before(reader_->index(*channels_->snapshot), unix_ns) : nullptr;
  if (!snapshot_ref) {
    out.push_back(protocol::encode_snapshot(0, resolution_m_, {}));
    map_version = 0;
  } else {
    auto message = reader_->read(*snapshot_ref);
    if (!message) return message.error();
    auto decoded = protocol::decode_server_frame(message->data);
    if (!decoded) return decoded.error().with_context("a recorded map snapshot: ");
    const auto* snapshot = std::get_if<protocol::OccupancySnapshot>(&*decoded);
    if (!snapshot) return invalid_input("the map snapshot channel holds another message");
    std::unordered_set<map::VoxelKey, map::VoxelKeyHash> voxels(snapshot->voxels.begin(), snapshot->voxels.end());
    std::uint64_t version = snapshot->version;
    if (channels_->delta) {
      const auto& deltas = reader_->index(*channels_->delta);
      auto it = std::upper_bound(deltas.begin(), deltas.end(), snapshot_ref->log_time_ns,
                                 [](std::uint64_t t, const mcap::MessageRef& r) { return t < r.log_time_ns; });
      for (; it != deltas.end() && it->log_time_ns <= unix_ns; ++it) {
        auto delta_message = reader_->read(*it);
        if (!delta_message) return delta_message.error();
        auto d = protocol::decode_server_frame(delta_message->data);
        if (!d) return d.error().with_context("a recorded map delta: ");
        const auto* delta = std::get_if<protocol::OccupancyDelta>(&*d);
        if (!delta || delta->from != version) continue;  // already in the snapshot
        for (const auto& k : delta->removed) voxels.erase(k);
        voxels.insert(delta->added.begin(), delta->added.end());
        version = delta->to;
      }
    }
    out.push_back(protocol::encode_snapshot(version, snapshot->resolution_m, {voxels.begin(), voxels.end()}));
    map_version = version;
  }
  // No plan yet at that moment: an empty one, so that a later moment's plan is not left drawn.
  if (channels_->plan && !last_at_or_before(reader_->index(*channels_->plan), unix_ns))
    out.push_back(protocol::encode_plan({0, 0.0, {}, "no plan yet"}));
  for (const auto& channel : {channels_->goal, channels_->control_status, channels_->members, channels_->plan, channels_->team_state}) {
    if (!channel) continue;
    const auto* ref = last_at_or_before(reader_->index(*channel), unix_ns);
    if (!ref) continue;
    auto message = reader_->read(*ref);
    if (!message) return message.error();
    out.push_back(frame_of(std::move(message->data)));
  }
  return out;
}

Result<std::vector<TimedFrame>> ReplayTimeline::frames_between(std::uint64_t after_ns, std::uint64_t until_ns,
                                                               std::uint64_t& map_version) {
  std::vector<TimedFrame> out;
  if (until_ns <= after_ns) return out;
  const auto delta_channel = channels_->delta, snapshot_channel = channels_->snapshot;
  std::vector<mcap::MessageRef> refs;
  for (const auto id : channels_->broadcast()) {
    const auto& index = reader_->index(id);
    auto it = std::upper_bound(index.begin(), index.end(), after_ns,
                               [](std::uint64_t t, const mcap::MessageRef& r) { return t < r.log_time_ns; });
    for (; it != index.end() && it->log_time_ns <= until_ns; ++it) refs.push_back(*it);
  }
  // Recording order: log time, then the order in the file.
  std::stable_sort(refs.begin(), refs.end(), [](const mcap::MessageRef& a, const mcap::MessageRef& b) {
    return a.log_time_ns != b.log_time_ns ? a.log_time_ns < b.log_time_ns
                                          : (a.chunk != b.chunk ? a.chunk < b.chunk : a.offset < b.offset);
  });
  for (const auto& ref : refs) {
    auto message = reader_->read(ref);
    if (!message) return message.error();
    if (ref.channel_id == delta_channel || ref.channel_id == snapshot_channel) {
      auto decoded = protocol::decode_server_frame(message->data);
      if (!decoded) return decoded.error().with_context("a recorded map frame: ");
      if (const auto* d = std::get_if<protocol::OccupancyDelta>(&*decoded)) {
        if (d->from != map_version) continue;  // a viewer without that version would refuse it
        map_version = d->to;
      } else if (const auto* s = std::get_if<protocol::OccupancySnapshot>(&*decoded)) {
        if (s->version == map_version) continue;  // a seek snapshot: the viewer has that map
        map_version = s->version;
      }
    }
    out.push_back({ref.log_time_ns, frame_of(std::move(message->data))});
  }
  return out;
}

double ReplayTimeline::session_time_at(std::uint64_t unix_ns) {
  const auto* ref = last_at_or_before(reader_->index(*channels_->team_state), unix_ns);
  if (!ref) return 0.0;
  auto message = reader_->read(*ref);
  if (!message) return 0.0;
  auto decoded = protocol::decode_server_frame(message->data);
  if (!decoded) return 0.0;
  const auto* team = std::get_if<protocol::TeamState>(&*decoded);
  return team ? team->time_s : 0.0;
}

}  // namespace flockxr::replay
