// flockxr-experiment --from-recording on small recordings written here with the project's MCAP
// writer: what it writes, and the errors it gives for files it cannot analyse.
#include "from_recording.hpp"
#include "mcap/writer.hpp"
#include "protocol/codec.hpp"
#include "recorded_command.hpp"
#include "recording/topics.hpp"
#include "run_recorder.hpp"
#include "sim/scenario/scenario.hpp"

#include <doctest/doctest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

using namespace flockxr;
using Eigen::Vector3d;
namespace fs = std::filesystem;

namespace {

/// Goal 4 m ahead along x, a box beside the path, tolerance 0.5 m, J_usr on.
constexpr const char* kScenarioYaml = R"(name: line
goal: [4.0, 0.0, 1.0]
drones:
  - {id: d0, position: [0.0, 0.5, 1.0]}
  - {id: d1, position: [0.0, -0.5, 1.0]}
world:
  floor: true
  boxes:
    - {min: [2.0, 1.5, 0.0], max: [3.0, 2.5, 3.0]}
loop:
  goal_tolerance_m: 0.5
)";

/// A directory of its own, removed at the end of the test.
struct TempDir {
  fs::path path = fs::temp_directory_path() / ("flockxr_from_recording_" + std::to_string(::getpid()) + "_" +
                                               std::to_string(reinterpret_cast<std::uintptr_t>(this)));
  TempDir() { fs::create_directories(path); }
  ~TempDir() { fs::remove_all(path); }
  std::string operator/(const std::string& name) const { return (path / name).string(); }
};

protocol::TeamState team_at(double t, double x) {
  protocol::TeamState s;
  s.time_s = t;
  s.barycenter = Vector3d(x, 0, 1);
  s.migration_point = Vector3d(x + 0.25, 0, 1);
  s.user_force_n = Vector3d(0, 1.5, 0);
  s.drones = {{"d0", Vector3d(x, 0.5, 1), Vector3d::Zero(), 0.0, false}, {"d1", Vector3d(x, -0.5, 1), Vector3d::Zero(), 0.0, false}};
  return s;
}

protocol::Frame control(std::optional<std::uint64_t> holder) {
  protocol::ControlStatus c;
  c.lease.holder = holder;
  c.lease.epoch = 1;
  return protocol::encode_control_status(c);
}

std::vector<std::uint8_t> user_target(std::uint64_t member, const Vector3d& p) {
  return protocol::encode_recorded_command({member, session::Role::kOperator, "op", true, "", protocol::UserTarget{1, p, Vector3d::Zero()}});
}

/// What a recording holds, in order: frames on their topics and commands.
struct Item {
  std::string_view topic;
  std::vector<std::uint8_t> bytes;
};

/// A flight along x at 1 m/s sampled at 10 Hz, control taken at t = 1 s, the goal reached at x = 3.5 m.
std::vector<Item> flight() {
  using namespace recording::topic;
  std::vector<Item> items;
  auto frame = [&](std::string_view topic, const protocol::Frame& f) { items.push_back({topic, *f}); };
  frame(kControlStatus, control(std::nullopt));
  for (int k = 0; k < 10; ++k) frame(kTeamState, protocol::encode_team_state(team_at(0.1 * k, 0.0)));
  frame(kControlStatus, control(5));
  for (int k = 0; k <= 45; ++k) {
    frame(kTeamState, protocol::encode_team_state(team_at(1.0 + 0.1 * k, 0.1 * k)));
    items.push_back({kCommands, user_target(5, Vector3d(0.1 * k + 1.0, 0, 1))});
  }
  return items;
}

/// Writes `items` to `path` with the channels of a session recording; the scenario attached
/// unless `with_scenario` is false, the team state channel left out when `with_team_channel` is
/// false. With `torn`, the file is copied to `path` before the writer closes it (as kill -9 leaves it).
void write_recording(const std::string& path, const std::vector<Item>& items, bool with_scenario = true,
                     bool with_team_channel = true, bool torn = false) {
  const std::string target = torn ? path + ".open" : path;
  auto w = mcap::Writer::open(target, {});
  REQUIRE(w.ok());
  auto& writer = **w;
  const auto envelope = writer.add_schema("flockxr.wire.Envelope", "flatbuffer", {});
  const auto command = writer.add_schema("flockxr.wire.RecordedCommand", "flatbuffer", {});
  REQUIRE((envelope.ok() && command.ok()));
  std::map<std::string_view, std::uint16_t> channels;
  for (const auto topic : recording::kEnvelopeTopics) {
    if (!with_team_channel && topic == recording::topic::kTeamState) continue;
    auto id = writer.add_channel(std::string(topic), "flatbuffer", *envelope);
    REQUIRE(id.ok());
    channels[topic] = *id;
  }
  auto commands = writer.add_channel(std::string(recording::topic::kCommands), "flatbuffer", *command);
  REQUIRE(commands.ok());
  channels[recording::topic::kCommands] = *commands;
  if (with_scenario) {
    const std::string yaml = kScenarioYaml;
    REQUIRE(writer.add_attachment("scenario.yaml", "application/yaml", 1,
                                  {reinterpret_cast<const std::uint8_t*>(yaml.data()), yaml.size()})
                .ok());
  }
  std::uint64_t t = 1'000'000'000;
  for (const auto& item : items) {
    if (!channels.contains(item.topic)) continue;
    REQUIRE(writer.write(channels.at(item.topic), t, t, item.bytes).ok());
    t += 10'000'000;
  }
  REQUIRE(writer.flush().ok());
  if (torn) fs::copy_file(target, path, fs::copy_options::overwrite_existing);
  REQUIRE(writer.close().ok());
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::size_t lines(const std::string& text) { return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')); }

}  // namespace

TEST_CASE("a recorded flight gives the table RunRecorder gives for the same team states, its trace and its plots") {
  TempDir dir;
  write_recording(dir / "run.mcap", flight());
  const auto report = experiment::analyse_recording({dir / "run.mcap", dir / "out", std::nullopt});
  REQUIRE_MESSAGE(report.ok(), (report.ok() ? "" : report.error().reason));
  CHECK(report->scenario_source == "the recording's scenario.yaml");
  CHECK(report->condition == experiment::Condition::kShared);
  CHECK(report->team_states == 56);
  CHECK(report->samples == 36);  // x = 0 .. 3.5 m: the barycentre within 0.5 m of the goal at 3.5 m
  CHECK(report->reached_goal);

  // The same samples fed to RunRecorder directly, as the client feeds it.
  const auto scenario = sim::parse_scenario(kScenarioYaml, "line");
  REQUIRE(scenario.ok());
  client::RunRecorder expected(*scenario);
  for (int k = 0; k <= 35; ++k) {
    const auto s = team_at(1.0 + 0.1 * k, 0.1 * k);
    // float on the wire, as the client reads it
    auto f = [](const Vector3d& v) { return Vector3d(float(v.x()), float(v.y()), float(v.z())); };
    expected.add(s.time_s, {f(s.drones[0].position), f(s.drones[1].position)}, f(s.barycenter), f(s.migration_point),
                 Vector3d::Zero(), f(s.user_force_n).norm());
  }
  REQUIRE(expected.write_csv(dir / "expected.csv").ok());
  CHECK(read_text(dir / "out/table.csv") == read_text(dir / "expected.csv"));
  CHECK(read_text(dir / "out/table.csv").find("reached_goal,1\n") != std::string::npos);

  const auto trace = read_text(dir / "out/trace.csv");
  CHECK(trace.rfind("t_s,bar_x,bar_y,", 0) == 0);
  CHECK(lines(trace) == 1 + 36);
  // The first sample has no user_target before it: its marker is the barycentre; the second
  // carries the first one sent (x + 1 m of the first sample).
  std::istringstream rows(trace);
  std::string header, first, second;
  std::getline(rows, header);
  std::getline(rows, first);
  std::getline(rows, second);
  CHECK(first.rfind("0.00,0.000,0.000,0.000,0.000,0.250,0.000,0.000,0.000,1.500,", 0) == 0);
  CHECK(second.rfind("0.10,0.100,0.000,0.100,0.000,0.350,0.000,1.000,0.000,1.500,", 0) == 0);
  for (const char* svg : {"trajectories.svg", "obstacle_distance.svg", "inter_agent_distance.svg"})
    CHECK(read_text(dir / ("out/" + std::string(svg))).find("<svg") != std::string::npos);
}

TEST_CASE("a recorded command reads back as the user_target it holds, other commands as none") {
  const auto target = experiment::decode_recorded_user_target(user_target(9, Vector3d(1.25, -2, 0.5)));
  REQUIRE(target.ok());
  REQUIRE(target->has_value());
  CHECK((*target)->member_id == 9);
  CHECK((*target)->accepted);
  CHECK((*target)->position == Vector3d(1.25, -2, 0.5));
  const auto take = protocol::encode_recorded_command(
      {9, session::Role::kOperator, "op", false, "not the holder", protocol::TakeControl{}});
  const auto other = experiment::decode_recorded_user_target(take);
  REQUIRE(other.ok());
  CHECK_FALSE(other->has_value());
  const std::vector<std::uint8_t> garbage(12, 0xff);
  CHECK_FALSE(experiment::decode_recorded_user_target(garbage).ok());
}

TEST_CASE("files that cannot be analysed are refused with what to do") {
  TempDir dir;
  auto error_of = [&](const std::string& file, std::optional<std::string> scenario = std::nullopt) {
    const auto r = experiment::analyse_recording({file, dir / "out", std::move(scenario)});
    REQUIRE_FALSE(r.ok());
    return r.error().reason;
  };
  SUBCASE("a file that is not MCAP") {
    std::ofstream(dir / "notes.mcap") << "metric,value\n";
    CHECK(error_of(dir / "notes.mcap").find("not an MCAP recording") != std::string::npos);
  }
  SUBCASE("a missing file") { CHECK(error_of(dir / "none.mcap").find("none.mcap") != std::string::npos); }
  SUBCASE("a recording cut short names the recovery") {
    write_recording(dir / "torn.mcap", flight(), true, true, /*torn=*/true);
    const auto e = error_of(dir / "torn.mcap");
    CHECK(e.find("cut short") != std::string::npos);
    CHECK(e.find("flockxr-server --recover " + (dir / "torn.mcap")) != std::string::npos);
  }
  SUBCASE("an MCAP file of something else") {
    write_recording(dir / "other.mcap", flight(), true, /*with_team_channel=*/false);
    CHECK(error_of(dir / "other.mcap").find("not a FlockXR session recording") != std::string::npos);
  }
  SUBCASE("no scenario attachment: --scenario is asked for, and then taken") {
    write_recording(dir / "bare.mcap", flight(), /*with_scenario=*/false);
    CHECK(error_of(dir / "bare.mcap").find("pass --scenario FILE") != std::string::npos);
    std::ofstream(dir / "line.yaml") << kScenarioYaml;
    const auto r = experiment::analyse_recording({dir / "bare.mcap", dir / "out", dir / "line.yaml"});
    REQUIRE(r.ok());
    CHECK(r->scenario_source == dir / "line.yaml");
    CHECK(r->samples == 36);
  }
  SUBCASE("nobody held control") {
    auto items = flight();
    std::erase_if(items, [](const Item& i) { return i.topic == recording::topic::kControlStatus; });
    const auto e = (write_recording(dir / "idle.mcap", items), error_of(dir / "idle.mcap"));
    CHECK(e.find("no team state while anyone held control (56 team states recorded, control never held)") !=
          std::string::npos);
  }
}
