// flockxr-replay-bench: what a replay costs on a long recording. Writes a synthetic recording
// with the layout flockxr-server --record gives (server/recording: the same schemas, channels,
// metadata, attachment, zstd chunks of at most 1 s, frames encoded by protocol/codec.hpp), its
// log times spaced as a live session's: team states at 50 Hz with 10 drones, map deltas every
// 0.2 s growing to ~50k voxels, a map snapshot every 10 s, plans every 2 s, members at 10 Hz,
// control status at 1 Hz, a user_target command at 50 Hz. Then measures what a replay does with
// it (server/replay/replay_timeline.hpp): open, state_at() (a seek) at random positions, and
// frames_between() in 20 ms steps (the replay actor's tick) at 1x and 4x, i.e. the replay's CPU
// per viewer per second of playback. `--recording FILE` measures an existing recording instead
// (and describes it: messages, bytes and map sizes per topic).
#include "../measure.hpp"
#include "map/core/voxel_key.hpp"
#include "mcap/reader.hpp"
#include "mcap/writer.hpp"
#include "protocol/codec.hpp"
#include "protocol/server_frames.hpp"
#include "recording/topics.hpp"
#include "recording/wire_schema.hpp"
#include "replay/replay_timeline.hpp"

#include <CLI/CLI.hpp>

#include <fcntl.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <unordered_set>
#include <vector>

#ifndef FLOCKXR_DEFAULT_SCENARIO
#define FLOCKXR_DEFAULT_SCENARIO "deploy/scenarios/paper.yaml"
#endif

using namespace flockxr;
namespace topic = recording::topic;

using namespace flockxr::bench;

namespace {

std::string stats(const std::vector<double>& ms) {
  char out[160];
  std::snprintf(out, sizeof out, "p50 %.2f ms, p99 %.2f ms, max %.2f ms (n %zu)", percentile(ms, 0.5), percentile(ms, 0.99),
                ms.empty() ? NAN : *std::max_element(ms.begin(), ms.end()), ms.size());
  return out;
}

void fail(const std::string& why) {
  std::fprintf(stderr, "flockxr-replay-bench: %s\n", why.c_str());
  std::exit(1);
}

/// Drops `path` from the page cache (after writing it back), so that the next reads go to the disk.
void drop_from_page_cache(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0) return;
  ::fdatasync(fd);
  ::posix_fadvise(fd, 0, 0, POSIX_FADV_DONTNEED);
  ::close(fd);
}

std::span<const std::uint8_t> bytes_of(const std::string& s) {
  return {reinterpret_cast<const std::uint8_t*>(s.data()), s.size()};
}

// ---------------------------------------------------------------------------------------------
// The synthetic session.

/// The voxels a long flight maps, in the order it finds them: a 0.2 m floor swept column by
/// column over 60 x 40 m with pillar shells (0.6 x 0.6 x 2.4 m) every 5 x 4 m, so that
/// consecutive voxels are neighbours, as a real map's are.
std::vector<map::VoxelKey> world_voxels(std::size_t n) {
  std::vector<map::VoxelKey> out;
  constexpr int kZ0 = 32768;
  for (int x = 0; x < 300 && out.size() < n; ++x)
    for (int y = 0; y < 200 && out.size() < n; ++y) {
      const auto key = [&](int z) {
        return map::VoxelKey{static_cast<std::uint16_t>(32768 - 150 + x), static_cast<std::uint16_t>(32768 - 100 + y),
                             static_cast<std::uint16_t>(kZ0 + z)};
      };
      out.push_back(key(0));
      const int px = x % 25, py = y % 20;
      if (px >= 10 && px <= 12 && py >= 8 && py <= 10 && !(px == 11 && py == 9))  // a pillar's shell
        for (int z = 1; z <= 12; ++z) out.push_back(key(z));
    }
  out.resize(std::min(out.size(), n));
  return out;
}

struct SyntheticOptions {
  double minutes = 30.0;
  int drones = 10;
  int spectators = 10;
  double final_voxels = 50'000;  ///< the map's size the growth tends to
  double growth_s = 300.0;       ///< its time constant [s]
  int churn = 15;                ///< voxels a delta removes and adds back besides the growth (mean)
  std::string compression = "zstd";
};

struct Written {
  std::uint64_t messages = 0, bytes = 0;
  std::map<std::string, std::uint64_t> count, payload;
  std::size_t map_voxels = 0;
};

/// Writes the synthetic recording to `path` as SessionRecorder lays one out.
Written write_synthetic(const std::string& path, const SyntheticOptions& o) {
  mcap::WriterOptions options;
  options.compression = o.compression == "lz4" ? mcap::Compression::kLz4
                        : o.compression == "none" ? mcap::Compression::kNone
                                                  : mcap::Compression::kZstd;
  options.chunk_max_duration_ns = 1'000'000'000;  // RecordingConfig::flush_period_s
  auto opened = mcap::Writer::open(path, options);
  if (!opened) fail(opened.error().reason);
  auto& w = **opened;
  std::map<std::string_view, std::uint16_t> channel;
  const auto envelope = w.add_schema("flockxr.wire.Envelope", "flatbuffer", recording::wire_binary_schema());
  if (!envelope) fail(envelope.error().reason);
  for (const auto t : recording::kEnvelopeTopics) channel[t] = *w.add_channel(std::string(t), "flatbuffer", *envelope, {});
  const auto command_schema = w.add_schema("flockxr.wire.RecordedCommand", "flatbuffer", recording::wire_binary_schema());
  channel[topic::kCommands] = *w.add_channel(std::string(topic::kCommands), "flatbuffer", *command_schema, {});
  const std::uint64_t t0 = 1'797'328'800'000'000'000ull;  // 2026-12-15 10:00 UTC [ns]
  std::ifstream scenario_file(FLOCKXR_DEFAULT_SCENARIO);
  std::stringstream scenario;
  scenario << scenario_file.rdbuf();
  (void)w.add_metadata("flockxr", {{"session", "synthetic"},
                                   {"scenario_path", FLOCKXR_DEFAULT_SCENARIO},
                                   {"started_unix_ns", std::to_string(t0)},
                                   {"protocol_version", std::to_string(protocol::kProtocolVersion)}});
  (void)w.add_metadata("server_config", {{"benchmark", "flockxr-replay-bench"}});
  (void)w.add_attachment("scenario.yaml", "application/yaml", t0, bytes_of(scenario.str()));

  Written out;
  const auto put = [&](std::string_view t, std::uint64_t at, std::span<const std::uint8_t> data) {
    if (auto r = w.write(channel.at(t), at, at, data); !r) fail(r.error().reason);
    ++out.messages;
    out.bytes += data.size();
    ++out.count[std::string(t)];
    out.payload[std::string(t)] += data.size();
  };
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0.0, 1.0);

  // The map: the first N(t) voxels of the world, N(t) = final (1 - e^(-t/growth)), and churn:
  // voxels that flicker out and back in (sensor noise at the map's edges).
  const auto world = world_voxels(static_cast<std::size_t>(o.final_voxels * 1.02) + 1000);
  std::size_t found = 0;
  std::vector<map::VoxelKey> occupied;  // the map now (order of discovery, with holes swapped in)
  std::vector<map::VoxelKey> flickered;  // removed by churn, added back later
  std::uint64_t version = 0;

  const auto ticks = static_cast<std::uint64_t>(o.minutes * 60.0 * 50.0);  // the 50 Hz loop
  constexpr std::uint64_t kTick = 20'000'000;                              // [ns]
  std::uint64_t plan_version = 0;
  const auto members_frame = [&](double s) {
    std::vector<protocol::MemberInfo> members;
    for (int m = 0; m <= o.spectators; ++m) {
      protocol::MemberInfo info;
      info.member_id = static_cast<std::uint64_t>(m + 1);
      info.name = m == 0 ? "operator" : "spectator-" + std::to_string(m);
      info.role = m == 0 ? session::Role::kOperator : session::Role::kSpectator;
      protocol::HeadPose head;
      head.position = Eigen::Vector3d(-3.0 + 0.3 * m + 0.05 * std::sin(s + m), 2.0 * std::cos(0.1 * m), 1.6 + 0.02 * std::sin(3 * s));
      head.orientation = Eigen::Vector4d(0.0, 0.0, std::sin(0.2 * s + m), std::cos(0.2 * s + m)).normalized();
      info.pose.head = head;
      if (m == 0) info.pose.marker = Eigen::Vector3d(std::cos(0.05 * s) * 10.0 + 2.0, std::sin(0.05 * s) * 8.0, 1.0);
      members.push_back(std::move(info));
    }
    return protocol::encode_members(members);
  };

  put(topic::kGoal, t0 + 1'000'000, *protocol::encode_final_goal({0, Eigen::Vector3d(5.5, -0.1, 1.0)}));
  for (std::uint64_t k = 0; k < ticks; ++k) {
    const std::uint64_t at = t0 + k * kTick;
    const double s = static_cast<double>(k) * 0.02;
    // The team: a barycentre on a slow Lissajous over the mapped area, drones on a 1.5 m grid round it.
    const Eigen::Vector3d bar(std::cos(0.05 * s) * 10.0, std::sin(0.037 * s) * 8.0, 1.0);
    const Eigen::Vector3d vel(-0.5 * std::sin(0.05 * s), 0.296 * std::cos(0.037 * s), 0.0);
    protocol::TeamState team;
    team.time_s = s;
    team.stamp_s = 5000.0 + s;
    team.barycenter = bar;
    team.migration_point = bar + 0.3 * vel;
    team.user_force_n = Eigen::Vector3d(2.0 * std::sin(0.5 * s), 2.0 * std::cos(0.5 * s), 0.0);
    for (int d = 0; d < o.drones; ++d) {
      protocol::DroneState drone;
      drone.id = "drone" + std::to_string(d);
      drone.position = bar + Eigen::Vector3d(-1.5 * (d / 4) + 0.02 * noise(rng), 1.5 * (d % 4) - 2.25 + 0.02 * noise(rng), 0.02 * noise(rng));
      drone.velocity = vel + 0.05 * Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
      drone.yaw_rad = std::atan2(vel.y(), vel.x());
      team.drones.push_back(drone);
      team.commanded.push_back(drone.velocity + 0.1 * Eigen::Vector3d(noise(rng), noise(rng), 0.0));
    }
    put(topic::kTeamState, at, *protocol::encode_team_state(team));
    // The operator's user_target, 7 ms after the state, with what the session made of it.
    protocol::RecordedCommand command;
    command.member_id = 1;
    command.role = session::Role::kOperator;
    command.member_name = "operator";
    command.accepted = true;
    command.command = protocol::UserTarget{1, bar + Eigen::Vector3d(0.0, 1.0, 0.0), vel};
    put(topic::kCommands, at + 7'000'000, protocol::encode_recorded_command(command));

    if (k % 10 == 3) {  // a map delta every 0.2 s
      map::MapDelta delta;
      delta.from_version = version;
      const std::size_t target = static_cast<std::size_t>(o.final_voxels * (1.0 - std::exp(-s / o.growth_s)));
      while (found < target && found < world.size()) {
        delta.added.push_back(world[found]);
        occupied.push_back(world[found++]);
      }
      std::poisson_distribution<int> churn(o.churn);
      const int back = std::min<int>(static_cast<int>(flickered.size()), churn(rng));
      for (int i = 0; i < back; ++i) {
        delta.added.push_back(flickered.back());
        occupied.push_back(flickered.back());
        flickered.pop_back();
      }
      const int gone = std::min<int>(static_cast<int>(occupied.size()) / 2, churn(rng));
      for (int i = 0; i < gone; ++i) {  // near the frontier: among the newest 2,000
        const std::size_t window = std::min<std::size_t>(occupied.size(), 2000);
        const std::size_t j = occupied.size() - 1 - rng() % window;
        // a voxel re-added in this delta is not removed in it (a delta holds net changes)
        if (std::find(delta.added.begin(), delta.added.end(), occupied[j]) != delta.added.end()) continue;
        delta.removed.push_back(occupied[j]);
        flickered.push_back(occupied[j]);
        occupied[j] = occupied.back();
        occupied.pop_back();
      }
      version += 20;  // ten drones' clouds at 10 Hz: 20 insertions in 0.2 s
      delta.to_version = version;
      put(topic::kMapDelta, at + 3'000'000, *protocol::encode_delta(delta, 0.2));
    }
    if (k % 500 == 0)  // a snapshot every 10 s, at the version of the delta before it
      put(topic::kMapSnapshot, at + 4'000'000, *protocol::encode_snapshot(version, 0.2, occupied));
    if (k % 100 == 50) {  // a plan every 2 s: 95 points, as a live session's (1.2 KB)
      protocol::PlanPath plan;
      plan.version = ++plan_version;
      plan.time_s = s;
      for (int p = 0; p < 95; ++p) plan.points.push_back(bar + vel * (0.05 * p) + Eigen::Vector3d(0.0, 0.002 * p * p, 0.0));
      plan.status = "ok";
      put(topic::kPlan, at + 9'000'000, *protocol::encode_plan(plan));
    }
    if (k % 5 == 1) put(topic::kMembers, at + 5'000'000, *members_frame(s));  // 10 Hz
    if (k % 50 == 25) {                                                        // 1 Hz
      protocol::ControlStatus status;
      status.lease.holder = 1;
      status.lease.epoch = 1;
      status.lease.held_since_s = 2.0;
      status.holder_name = "operator";
      put(topic::kControlStatus, at + 11'000'000, *protocol::encode_control_status(status));
    }
    if (k % 50 == 49)  // the recorder flushes its chunk at least every second
      if (auto r = w.flush(); !r) fail(r.error().reason);
  }
  (void)w.add_metadata("recording_end", {{"reason", "stop"}, {"messages_written", std::to_string(out.messages)}, {"messages_dropped", "0"}});
  if (auto r = w.close(); !r) fail(r.error().reason);
  out.map_voxels = occupied.size();
  return out;
}

// ---------------------------------------------------------------------------------------------
// What is in a recording.

void describe(const std::string& path) {
  auto reader = mcap::Reader::open(path);
  if (!reader) fail(reader.error().reason);
  auto& r = **reader;
  const auto& st = r.statistics();
  const double span_s = 1e-9 * static_cast<double>(st.message_end_time_ns - st.message_start_time_ns);
  std::uint64_t compressed = 0, uncompressed = 0;
  for (const auto& c : r.chunk_indexes()) compressed += c.compressed_size, uncompressed += c.uncompressed_size;
  std::printf("recording %s: %.1f MB, %.1f s, %llu messages, %u chunks (%.1f MB of records, compressed %.2fx), %.2f MB/min\n",
              path.c_str(), static_cast<double>(r.file_size()) / 1e6, span_s, static_cast<unsigned long long>(st.message_count),
              st.chunk_count, static_cast<double>(uncompressed) / 1e6,
              compressed ? static_cast<double>(uncompressed) / static_cast<double>(compressed) : NAN,
              60.0 * static_cast<double>(r.file_size()) / 1e6 / span_s);
  std::printf("| topic | messages | per s | mean bytes | notes |\n|---|---|---|---|---|\n");
  for (const auto& [id, ch] : r.channels()) {
    const auto& index = r.index(id);
    if (index.empty()) continue;
    std::uint64_t bytes = 0;
    double added = 0, removed = 0;
    std::size_t voxels_max = 0;
    for (const auto& ref : index) {
      auto m = r.read(ref);
      if (!m) fail(m.error().reason);
      bytes += m->data.size();
      if (ch.topic == topic::kMapDelta || ch.topic == topic::kMapSnapshot) {
        auto decoded = protocol::decode_server_frame(m->data);
        if (!decoded) continue;
        if (const auto* d = std::get_if<protocol::OccupancyDelta>(&*decoded)) added += d->added.size(), removed += d->removed.size();
        if (const auto* s = std::get_if<protocol::OccupancySnapshot>(&*decoded)) voxels_max = std::max(voxels_max, s->voxels.size());
      }
    }
    const double n = static_cast<double>(index.size());
    std::string notes;
    if (ch.topic == topic::kMapDelta) notes = "added " + std::to_string(added / n).substr(0, 6) + ", removed " + std::to_string(removed / n).substr(0, 6) + " voxels per delta";
    if (ch.topic == topic::kMapSnapshot) notes = "largest " + std::to_string(voxels_max) + " voxels";
    std::printf("| %s | %zu | %.1f | %.0f | %s |\n", ch.topic.c_str(), index.size(), n / span_s, static_cast<double>(bytes) / n,
                notes.c_str());
  }
}

// ---------------------------------------------------------------------------------------------
// Where a seek's time goes: the steps of ReplayTimeline::state_at, timed one by one with the
// same calls on a reader of its own.

struct SeekParts {
  double read_snapshot = 0, decode_snapshot = 0, build_set = 0, deltas = 0, encode = 0, others = 0;
  std::size_t deltas_applied = 0, voxels = 0;
};

SeekParts seek_parts(mcap::Reader& r, std::uint64_t at) {
  SeekParts p;
  // a read of the chunk the snapshot is in (decompression) and of the ones its deltas are in
  const auto last = [&](std::uint16_t id) -> const mcap::MessageRef* {
    const auto& index = r.index(id);
    const auto it = std::upper_bound(index.begin(), index.end(), at, [](std::uint64_t t, const mcap::MessageRef& m) { return t < m.log_time_ns; });
    return it == index.begin() ? nullptr : &*std::prev(it);
  };
  const auto snapshot_channel = r.channel_by_topic(std::string(topic::kMapSnapshot));
  const auto delta_channel = r.channel_by_topic(std::string(topic::kMapDelta));
  if (!snapshot_channel || !delta_channel) return p;
  const auto* ref = last(*snapshot_channel);
  if (!ref) return p;
  double t = steady_s();
  auto message = r.read(*ref);
  p.read_snapshot = steady_s() - t;
  t = steady_s();
  auto decoded = protocol::decode_server_frame(message->data);
  p.decode_snapshot = steady_s() - t;
  const auto& snapshot = std::get<protocol::OccupancySnapshot>(*decoded);
  t = steady_s();
  std::unordered_set<map::VoxelKey, map::VoxelKeyHash> voxels(snapshot.voxels.begin(), snapshot.voxels.end());
  p.build_set = steady_s() - t;
  t = steady_s();
  std::uint64_t version = snapshot.version;
  const auto& deltas = r.index(*delta_channel);
  auto it = std::upper_bound(deltas.begin(), deltas.end(), ref->log_time_ns, [](std::uint64_t v, const mcap::MessageRef& m) { return v < m.log_time_ns; });
  for (; it != deltas.end() && it->log_time_ns <= at; ++it) {
    auto dm = r.read(*it);
    auto d = protocol::decode_server_frame(dm->data);
    const auto* delta = std::get_if<protocol::OccupancyDelta>(&*d);
    if (!delta || delta->from != version) continue;
    for (const auto& k : delta->removed) voxels.erase(k);
    voxels.insert(delta->added.begin(), delta->added.end());
    version = delta->to;
    ++p.deltas_applied;
  }
  p.deltas = steady_s() - t;
  t = steady_s();
  auto frame = protocol::encode_snapshot(version, snapshot.resolution_m, {voxels.begin(), voxels.end()});
  p.encode = steady_s() - t;
  p.voxels = voxels.size();
  t = steady_s();
  for (const auto name : {topic::kGoal, topic::kControlStatus, topic::kMembers, topic::kPlan, topic::kTeamState})
    if (const auto id = r.channel_by_topic(std::string(name)))
      if (const auto* m = last(*id)) (void)r.read(*m);
  p.others = steady_s() - t;
  return p;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"What a replay costs on a long recording: open, seek (state_at), playback (frames_between)."};
  SyntheticOptions o;
  std::string out = (std::filesystem::temp_directory_path() / "flockxr-replay-bench.mcap").string();
  std::string recording_path;
  int seeks = 300, cold_seeks = 20, opens = 5, seed = 1, parts = 50;
  double playback_s = 60.0;
  bool keep = false;
  app.add_option("--recording", recording_path, "Measure this recording instead of writing a synthetic one");
  app.add_option("--out", out, "Where the synthetic recording is written")->capture_default_str();
  app.add_option("--minutes", o.minutes, "Length of the synthetic recording [min]")->capture_default_str();
  app.add_option("--voxels", o.final_voxels, "The synthetic map's final size [voxels]")->capture_default_str();
  app.add_option("--churn", o.churn, "Voxels a delta flips besides the growth (mean)")->capture_default_str();
  app.add_option("--compression", o.compression, "Chunk compression of the synthetic recording")
      ->check(CLI::IsMember({"zstd", "lz4", "none"}))
      ->capture_default_str();
  app.add_option("--seeks", seeks, "state_at() calls at random positions")->capture_default_str();
  app.add_option("--cold-seeks", cold_seeks, "state_at() calls with the file dropped from the page cache first")->capture_default_str();
  app.add_option("--opens", opens, "ReplayTimeline::open() calls")->capture_default_str();
  app.add_option("--playback", playback_s, "Seconds of recording each playback measurement plays [s]")->capture_default_str();
  app.add_option("--seed", seed, "Seed of the seek positions")->capture_default_str();
  app.add_flag("--keep", keep, "Keep the synthetic recording (and reuse it if it is there)");
  CLI11_PARSE(app, argc, argv);

  std::string path = recording_path;
  if (path.empty()) {
    path = out;
    if (!(keep && std::filesystem::exists(path))) {
      const double t = steady_s(), cpu = thread_cpu_s();
      const auto w = write_synthetic(path, o);
      std::printf("wrote %s: %.1f min, %llu messages (%.1f MB of frames), the map at %zu voxels, in %.1f s (%.1f s CPU)\n",
                  path.c_str(), o.minutes, static_cast<unsigned long long>(w.messages), static_cast<double>(w.bytes) / 1e6,
                  w.map_voxels, steady_s() - t, thread_cpu_s() - cpu);
    }
  }
  describe(path);

  // open: the reader reads the summary and every chunk's message indexes.
  std::vector<double> open_ms;
  drop_from_page_cache(path);
  for (int i = 0; i < opens + 1; ++i) {
    const double t = steady_s();
    auto timeline = replay::ReplayTimeline::open(path);
    if (!timeline) fail(timeline.error().reason);
    (i == 0 ? (void)std::printf("open (file not in the page cache): %.1f ms\n", 1e3 * (steady_s() - t))
            : open_ms.push_back(1e3 * (steady_s() - t)));
  }
  std::printf("open (file in the page cache): %s\n", stats(open_ms).c_str());

  auto opened = replay::ReplayTimeline::open(path);
  if (!opened) fail(opened.error().reason);
  auto& timeline = **opened;
  const std::uint64_t start = timeline.start_ns(), end = timeline.end_ns();
  std::mt19937_64 rng(static_cast<unsigned>(seed));
  std::uniform_int_distribution<std::uint64_t> position(start, end);

  // Seeks at random positions (the file in the page cache; the reader's chunk cache as a replay has it).
  std::vector<double> seek_ms, seek_cpu_ms;
  std::size_t frames = 0;
  for (int i = 0; i < seeks; ++i) {
    std::uint64_t version = 0;
    const double t = steady_s(), cpu = thread_cpu_s();
    auto state = timeline.state_at(position(rng), version);
    if (!state) fail(state.error().reason);
    seek_ms.push_back(1e3 * (steady_s() - t));
    seek_cpu_ms.push_back(1e3 * (thread_cpu_s() - cpu));
    frames += state->size();
  }
  std::printf("state_at at %d random positions: %s; CPU %s\n", seeks, stats(seek_ms).c_str(), stats(seek_cpu_ms).c_str());
  // The worst place: just before a snapshot, in the file's last minute (the largest map, 10 s of deltas).
  {
    std::vector<double> ms;
    for (int i = 0; i < 20; ++i) {
      std::uint64_t version = 0;
      const std::uint64_t at = end - static_cast<std::uint64_t>(i) * 10'000'000'000ull / 4;
      const double t = steady_s();
      auto state = timeline.state_at(at, version);
      if (!state) fail(state.error().reason);
      ms.push_back(1e3 * (steady_s() - t));
    }
    std::printf("state_at in the last 50 s: %s\n", stats(ms).c_str());
  }
  {
    std::vector<double> ms;
    for (int i = 0; i < cold_seeks; ++i) {
      drop_from_page_cache(path);
      auto fresh = replay::ReplayTimeline::open(path);  // an empty chunk cache too
      if (!fresh) fail(fresh.error().reason);
      drop_from_page_cache(path);
      std::uint64_t version = 0;
      const double t = steady_s();
      auto state = (*fresh)->state_at(position(rng), version);
      if (!state) fail(state.error().reason);
      ms.push_back(1e3 * (steady_s() - t));
    }
    std::printf("state_at with the file dropped from the page cache and a fresh reader: %s\n", stats(ms).c_str());
  }
  // Where a seek's time goes, at random positions (a reader of its own, its chunk cache cold).
  {
    auto reader = mcap::Reader::open(path);
    if (!reader) fail(reader.error().reason);
    SeekParts sum;
    const int kRuns = parts;
    for (int i = 0; i < kRuns; ++i) {
      const auto p = seek_parts(**reader, position(rng));
      sum.read_snapshot += p.read_snapshot, sum.decode_snapshot += p.decode_snapshot, sum.build_set += p.build_set;
      sum.deltas += p.deltas, sum.encode += p.encode, sum.others += p.others;
      sum.deltas_applied += p.deltas_applied, sum.voxels += p.voxels;
    }
    const double k = 1e3 / kRuns;
    std::printf("a seek at a random position, by step (mean of %d): read snapshot %.2f ms, decode it %.2f ms, hash set %.2f ms, "
                "%.1f deltas read+decoded+applied %.2f ms, encode the snapshot (%zu voxels) %.2f ms, the last 5 frames %.2f ms\n",
                kRuns, k * sum.read_snapshot, k * sum.decode_snapshot, k * sum.build_set,
                static_cast<double>(sum.deltas_applied) / kRuns, k * sum.deltas, sum.voxels / kRuns, k * sum.encode,
                k * sum.others);
  }

  // Playback: the replay actor's tick hands a viewer frames_between(position, position + 20 ms x speed).
  for (const double speed : {1.0, 4.0}) {
    std::vector<double> call_ms;
    double cpu_s = 0.0, played_s = 0.0;
    std::size_t handed = 0;
    for (int run = 0; run < 3; ++run) {
      std::uint64_t at = start + (end - start) / 4 * static_cast<std::uint64_t>(run + 1);
      std::uint64_t version = 0;
      if (auto state = timeline.state_at(at, version); !state) fail(state.error().reason);
      const auto step = static_cast<std::uint64_t>(20'000'000 * speed);
      const auto ticks = static_cast<int>(playback_s / speed / 0.02);
      for (int i = 0; i < ticks && at < end; ++i) {
        const double t = steady_s(), cpu = thread_cpu_s();
        auto frames_due = timeline.frames_between(at, std::min(end, at + step), version);
        if (!frames_due) fail(frames_due.error().reason);
        call_ms.push_back(1e3 * (steady_s() - t));
        cpu_s += thread_cpu_s() - cpu;
        handed += frames_due->size();
        at += step;
        played_s += 0.02;  // wall-clock seconds of playback
      }
    }
    std::printf("frames_between, 20 ms ticks at %.0fx: %s per tick; %.2f%% of a core per viewer (%.1f ms CPU per s of "
                "playback), %.0f frames/s\n",
                speed, stats(call_ms).c_str(), 100.0 * cpu_s / played_s, 1e3 * cpu_s / played_s,
                static_cast<double>(handed) / played_s);
  }
  if (recording_path.empty() && !keep) std::filesystem::remove(path);
  return 0;
}
