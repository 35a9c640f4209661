// flockxr-client: a headless member of a FlockXR session. Joins with any role, prints what
// arrives, can take control and play the operator of a scenario file (its script, or the
// operator model without one), and records the team's state to CSV. This file only wires the parts: the command line
// (client_options), the member's state machine (member_machine), the CSV writers (team_csv),
// the run's metrics (run_recorder) and the socket (ws_client).
#include "client_options.hpp"
#include "member_machine.hpp"
#include "protocol/server_frames.hpp"
#include "run_recorder.hpp"
#include "sim/scenario/scenario.hpp"
#include "sim/scenario/scenario_run.hpp"
#include "team_csv.hpp"
#include "ws_client.hpp"

#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <thread>

using namespace flockxr;
using Clock = std::chrono::steady_clock;

namespace {

double seconds_since_epoch(auto now) { return std::chrono::duration<double>(now.time_since_epoch()).count(); }

/// What the run writes besides stdout: --record, --record-drones and --metrics.
struct Outputs {
  std::optional<client::TeamCsv> team;
  std::optional<client::DroneCsv> drones;
  std::optional<client::RunRecorder> metrics;

  /// Opens the files `o` names; the error of the first that cannot be written.
  Result<void> open(const client::ClientOptions& o, const std::optional<sim::Scenario>& scenario) {
    if (!o.record_path.empty()) {
      auto csv = client::TeamCsv::open(o.record_path);
      if (!csv) return csv.error();
      team.emplace(std::move(*csv));
    }
    if (!o.drones_path.empty()) {
      auto csv = client::DroneCsv::open(o.drones_path);
      if (!csv) return csv.error();
      drones.emplace(std::move(*csv));
    }
    if (!o.metrics_path.empty()) metrics.emplace(*scenario);  // parse_command_line made sure of the script
    return {};
  }

  /// One team state, as `member` saw it (its marker; the metrics only while the script moved it).
  void on_team_state(const protocol::TeamState& t, const client::MemberMachine& member) {
    if (metrics && member.marker_moved()) {
      std::vector<Eigen::Vector3d> positions;
      for (const auto& d : t.drones) positions.push_back(d.position);
      metrics->add(t.time_s, positions, t.barycenter, t.migration_point, member.marker(), t.user_force_n.norm());
    }
    if (drones) {
      const double wall_s = seconds_since_epoch(std::chrono::system_clock::now());
      drones->write(t, wall_s, 1e3 * (seconds_since_epoch(Clock::now()) - t.stamp_s));
    }
    if (team) team->write(t, member.marker());
  }

  /// Writes the metrics and prints their line; the error when the file cannot be written.
  Result<void> finish(const std::string& metrics_path) const {
    if (!metrics) return {};
    if (auto written = metrics->write_csv(metrics_path); !written) return written.error();
    const auto m = metrics->metrics();
    std::printf("metrics: %zu samples, distance %.2f m, time %.1f s, min obstacle %.2f m, min inter-agent %.2f m, "
                "mean |F_usr| %.2f N -> %s\n",
                metrics->samples(), m.distance_traveled_m, m.time_to_goal_s, m.min_obstacle_distance_m,
                m.min_inter_agent_distance_m, m.mean_user_force_n, metrics_path.c_str());
    return {};
  }
};

}  // namespace

int main(int argc, char** argv) {
  const auto command_line = client::parse_command_line(argc, argv);
  if (!command_line.options) return command_line.exit_code;
  client::ClientOptions o = *command_line.options;

  std::optional<sim::Scenario> scenario;
  if (!o.script_path.empty()) {
    auto loaded = sim::load_scenario(o.script_path);
    if (!loaded) {
      std::cerr << "flockxr-client: " << loaded.error().reason << "\n";
      return client::kExitUsage;
    }
    scenario = std::move(loaded).value();
  }
  o.hello.session = client::session_to_join(o, scenario ? &*scenario : nullptr);
  if (scenario && !o.quiet)
    std::cout << "operator: " << (sim::has_operator_script(*scenario)
                                      ? "the operator script of " + o.script_path + " (" +
                                            std::to_string(scenario->operator_script.steps.size()) + " steps)"
                                      : "the operator model (" + o.script_path + " has no operator script)")
              << ", to the goal (" << scenario->goal.x() << ", " << scenario->goal.y() << ", " << scenario->goal.z() << ")\n";
  Outputs outputs;
  if (const auto opened = outputs.open(o, scenario); !opened) {
    std::cerr << "flockxr-client: " << opened.error().reason << "\n";
    return client::kExitUsage;
  }

  const auto port = static_cast<unsigned short>(o.port);
  auto ws = std::make_unique<client::WsClient>();
  if (const auto connected = ws->connect(o.host, port, "/ws", o.tls); !connected) {
    std::cerr << "flockxr-client: " << connected.error().reason << "\n";
    return client::kExitConnection;
  }
  const auto start = Clock::now();
  client::MemberMachine member({o.hello, o.role_name, o.take_control, o.drone_actions, o.quiet},
                               scenario ? &*scenario : nullptr, start);
  const auto apply = [&](const client::Reaction& r) {
    for (const auto& line : r.lines) std::cout << line << "\n";
    for (const auto& m : r.send) ws->send(m);
  };
  ws->send(member.hello());
  std::size_t rejoins = 0;
  // A new connection and hello after the server went away; false while it is not back.
  auto rejoin = [&] {
    auto fresh = std::make_unique<client::WsClient>();
    if (!fresh->connect(o.host, port, "/ws", o.tls)) return false;
    fresh->send(member.hello());
    ws = std::move(fresh);
    ++rejoins;
    std::cout << "reconnected to " << o.host << ":" << o.port << std::endl;
    return true;
  };

  const auto end = start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(o.duration_s));
  while (Clock::now() < end && !member.reached_goal()) {
    if (ws->closed()) {
      if (!o.reconnect) break;
      member.on_connection_lost();
      std::this_thread::sleep_for(std::chrono::milliseconds(500));
      rejoin();
      continue;
    }
    if (auto bytes = ws->receive(std::chrono::milliseconds(20))) {
      // The server is trusted less than the decoder: a frame it refuses is counted and skipped.
      const auto frame = protocol::decode_server_frame(*bytes);
      if (!frame) {
        member.on_bad_frame();
      } else {
        apply(member.on_frame(*frame));
        if (const auto* team = std::get_if<protocol::TeamState>(&*frame)) outputs.on_team_state(*team, member);
      }
      if (const auto& refused = member.refusal()) {
        std::cerr << "flockxr-client: the server refused to join session '" << o.hello.session << "' as " << o.role_name
                  << ": " << protocol::error_code_name(refused->code) << ": " << refused->reason << "\n";
        std::cout << member.summary(rejoins, ws->closed()) << "\n";
        return client::kExitRefused;
      }
    }
    apply(member.on_time(Clock::now()));
  }
  apply(member.on_leave());
  std::cout << member.summary(rejoins, ws->closed()) << "\n";
  if (const auto written = outputs.finish(o.metrics_path); !written) {
    std::cerr << "flockxr-client: " << written.error().reason << "\n";
    return client::kExitUsage;
  }
  return ws->closed() && !member.reached_goal() ? client::kExitConnection : client::kExitDone;
}
