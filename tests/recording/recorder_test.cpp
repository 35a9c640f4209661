// The session recorder (server/recording) and the replay's timeline (server/replay) on files in
// a temporary directory: what is recorded reads back, the size limit stops a recording cleanly,
// and a seek rebuilds the map from a snapshot and the deltas after it.
#include "mcap/reader.hpp"
#include "protocol/codec.hpp"
#include "protocol/server_frames.hpp"
#include "recording/session_recorder.hpp"
#include "recording/topics.hpp"
#include "replay/replay_timeline.hpp"

#include <doctest/doctest.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <thread>

using namespace flockxr;
namespace fs = std::filesystem;

namespace {

/// A fresh directory per test case and process (ctest runs cases in parallel), removed after.
struct TempDir {
  fs::path path;
  TempDir() {
    path = fs::temp_directory_path() /
           ("flockxr-recorder-" + std::to_string(::getpid()) + "-" + std::to_string(reinterpret_cast<std::uintptr_t>(this)));
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
};

recording::RecordingInfo info() {
  return {"paper", "goal: [1, 2, 3]\ndrones: []\n", "deploy/scenarios/paper.yaml", {{"listen.port", "8080"}, {"session.roles.operator", "token set"}}};
}

protocol::Frame team_state(double t, double x) {
  protocol::TeamState s;
  s.time_s = t;
  s.barycenter = {x, 0.0, 1.0};
  s.drones.push_back({"drone0", {x, 0.0, 1.0}, {}, 0.0, false});
  return protocol::encode_team_state(s);
}

/// A recorder writing into `dir` with `config` (its directory set to `dir`).
std::unique_ptr<recording::SessionRecorder> start_recorder(const TempDir& dir, recording::RecordingConfig config = {}) {
  config.directory = dir.path.string();
  auto started = recording::SessionRecorder::start(config, info());
  REQUIRE_MESSAGE(started.ok(), (started.ok() ? "" : started.error().reason));
  return std::move(*started);
}

std::unique_ptr<mcap::Reader> open_reader(const std::string& path) {
  auto r = mcap::Reader::open(path);
  REQUIRE_MESSAGE(r.ok(), (r.ok() ? "" : r.error().reason));
  return std::move(*r);
}

}  // namespace

TEST_CASE("a recording holds every frame, command and link sample on its topic, with the scenario and settings") {
  TempDir dir;
  const auto started = start_recorder(dir);
  auto& recorder = *started;
  CHECK(fs::path(recorder.path()).filename().string().rfind("paper_", 0) == 0);
  for (int i = 0; i < 100; ++i) recorder.frame(team_state(0.02 * i, 0.01 * i));
  recorder.frame(protocol::encode_plan({1, 0.5, {{0, 0, 1}, {1, 0, 1}}, "ok"}));
  recorder.frame(protocol::encode_welcome({"paper", session::Role::kOperator, 1, 0.0}));  // never broadcast: not recorded
  recorder.command({1, session::Role::kOperator, "ada", true, "", protocol::UserTarget{3, {1, 2, 1}, {0, 0, 0}}});
  recorder.command({2, session::Role::kSpectator, "bob", false, "spectators cannot take control", protocol::TakeControl{}});
  recorder.link_sample("/drone0/odom", "nav_msgs/msg/Odometry", "std_msgs/Header header\n", 1, {0, 1, 0, 0, 42, 0, 0, 0});
  recorder.stop();
  const auto counters = recorder.counters();
  CHECK(counters.messages_written == 104);
  CHECK(counters.messages_dropped == 0);
  CHECK(counters.bytes_written == fs::file_size(recorder.path()));

  auto reader = open_reader(recorder.path());
  const auto team = reader->channel_by_topic(std::string(recording::topic::kTeamState));
  REQUIRE(team);
  CHECK(reader->index(*team).size() == 100);
  CHECK(reader->index(*reader->channel_by_topic(std::string(recording::topic::kPlan))).size() == 1);
  const auto commands = reader->channel_by_topic(std::string(recording::topic::kCommands));
  REQUIRE(commands);
  CHECK(reader->index(*commands).size() == 2);
  const auto odom = reader->channel_by_topic("/drone0/odom");
  REQUIRE(odom);
  CHECK(reader->channels().at(*odom).message_encoding == "cdr");
  CHECK(reader->schemas().at(reader->channels().at(*odom).schema_id).encoding == "ros2msg");
  CHECK(reader->schemas().at(reader->channels().at(*team).schema_id).name == "flockxr.wire.Envelope");

  // The 50th team state decodes back to what was recorded.
  auto message = reader->read(reader->index(*team)[50]);
  REQUIRE(message.ok());
  auto decoded = protocol::decode_server_frame(message->data);
  REQUIRE(decoded.ok());
  CHECK(std::get<protocol::TeamState>(*decoded).time_s == doctest::Approx(1.0));

  auto attachments = reader->attachments();
  REQUIRE(attachments.ok());
  REQUIRE(attachments->size() == 1);
  CHECK(attachments->front().name == "scenario.yaml");
  auto metadata = reader->metadata();
  REQUIRE(metadata.ok());
  bool settings = false, end = false;
  for (const auto& m : *metadata) {
    if (m.name == "server_config") settings = m.entries.at("session.roles.operator") == "token set";
    if (m.name == "recording_end") end = m.entries.at("messages_written") == "104";
  }
  CHECK(settings);
  CHECK(end);
}

TEST_CASE("the size limit ends a recording with a complete file and says why, once") {
  TempDir dir;
  recording::RecordingConfig config;
  config.max_bytes = 1 << 20;
  config.compression = recording::ChunkCompression::kNone;  // so that the limit is reached
  const auto started = start_recorder(dir, config);
  auto& recorder = *started;
  std::atomic<int> told{0};
  std::string reason;
  recorder.on_stopped([&](const std::string& why) {
    reason = why;
    ++told;
  });
  for (int i = 0; i < 20000 && told == 0; ++i) {
    recorder.frame(team_state(0.02 * i, 0.001 * i));
    if (i % 500 == 0) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  for (int i = 0; i < 200 && told == 0; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  recorder.frame(team_state(1000.0, 1.0));  // after the stop: ignored
  recorder.stop();
  CHECK(told == 1);
  CHECK(reason.find("size limit") != std::string::npos);
  CHECK(fs::file_size(recorder.path()) < (1u << 20) + (256u << 10));
  open_reader(recorder.path());  // complete: summary and footer
}

TEST_CASE("a directory that cannot be made refuses the recording with the reason") {
  TempDir dir;
  const auto file = dir.path / "a-file";
  { std::ofstream(file) << "x"; }
  recording::RecordingConfig config;
  config.directory = (file / "sub").string();
  const auto started = recording::SessionRecorder::start(config, info());
  REQUIRE_FALSE(started.ok());
  CHECK(started.error().kind == ErrorKind::kIo);
  CHECK(started.error().reason.find("a-file") != std::string::npos);
}

TEST_CASE("a seek rebuilds the map from the last snapshot and the deltas after it, and playback hands out the chain") {
  TempDir dir;
  const auto started = start_recorder(dir);
  auto& recorder = *started;
  const double res = 0.1;
  using map::VoxelKey;
  recorder.frame(protocol::encode_snapshot(5, res, {VoxelKey{1, 1, 1}, VoxelKey{2, 2, 2}}));
  recorder.frame(team_state(0.0, 0.0));
  std::this_thread::sleep_for(std::chrono::milliseconds(2));
  recorder.frame(protocol::encode_delta({5, 6, false, {VoxelKey{3, 3, 3}}, {VoxelKey{1, 1, 1}}}, res));
  recorder.frame(team_state(0.1, 1.0));
  std::this_thread::sleep_for(std::chrono::milliseconds(2));
  recorder.frame(protocol::encode_delta({6, 7, false, {VoxelKey{4, 4, 4}}, {}}, res));
  recorder.frame(team_state(0.2, 2.0));
  std::this_thread::sleep_for(std::chrono::milliseconds(2));
  recorder.frame(protocol::encode_snapshot(7, res, {VoxelKey{2, 2, 2}, VoxelKey{3, 3, 3}, VoxelKey{4, 4, 4}}));  // periodic
  recorder.frame(protocol::encode_delta({7, 8, false, {}, {VoxelKey{2, 2, 2}}}, res));
  recorder.frame(team_state(0.3, 3.0));
  recorder.stop();

  auto opened = replay::ReplayTimeline::open(recorder.path());
  REQUIRE_MESSAGE(opened.ok(), (opened.ok() ? "" : opened.error().reason));
  auto& timeline = **opened;
  CHECK(timeline.session() == "paper");
  auto reader = open_reader(recorder.path());
  const auto& teams = reader->index(*reader->channel_by_topic(std::string(recording::topic::kTeamState)));
  REQUIRE(teams.size() == 4);

  // At the third team state: snapshot 5 + deltas 5->6, 6->7.
  std::uint64_t version = 0;
  auto state = timeline.state_at(teams[2].log_time_ns, version);
  REQUIRE(state.ok());
  CHECK(version == 7);
  auto map = protocol::decode_server_frame(*state->front());
  REQUIRE(map.ok());
  auto voxels = std::get<protocol::OccupancySnapshot>(*map).voxels;
  std::sort(voxels.begin(), voxels.end(), [](auto& a, auto& b) { return a.x < b.x; });
  REQUIRE(voxels.size() == 3);
  CHECK(voxels[0].x == 2);
  CHECK(voxels[1].x == 3);
  CHECK(voxels[2].x == 4);
  auto team = protocol::decode_server_frame(*state->back());
  REQUIRE(team.ok());
  CHECK(std::get<protocol::TeamState>(*team).barycenter.x() == doctest::Approx(2.0));
  CHECK(timeline.session_time_at(teams[2].log_time_ns) == doctest::Approx(0.2));

  // Before the first message: an empty map, so that a later moment's map is not left drawn.
  std::uint64_t early_version = 99;
  auto early = timeline.state_at(timeline.start_ns() - 1, early_version);
  REQUIRE(early.ok());
  CHECK(early_version == 0);
  auto empty = protocol::decode_server_frame(*early->front());
  REQUIRE(empty.ok());
  CHECK(std::get<protocol::OccupancySnapshot>(*empty).voxels.empty());
  CHECK(std::get<protocol::OccupancySnapshot>(*empty).resolution_m == doctest::Approx(res));

  // Playing on from there: the periodic snapshot at version 7 is not handed out, the delta 7->8 is.
  auto frames = timeline.frames_between(teams[2].log_time_ns, timeline.end_ns(), version);
  REQUIRE(frames.ok());
  std::size_t snapshots = 0, deltas = 0;
  for (const auto& f : *frames) {
    const auto kind = protocol::server_message_of(f.frame);
    snapshots += kind == protocol::ServerMessage::kSnapshot;
    deltas += kind == protocol::ServerMessage::kDelta;
  }
  CHECK(snapshots == 0);
  CHECK(deltas == 1);
  CHECK(version == 8);
}
