// flockxr-server: sessions whose drones are simulated in-process or fly over the DDS drone
// link, served over HTTP + WebSocket.
#include "common/log/log.hpp"
#include "common/message_types.hpp"
#include "config/server_config.hpp"
#include "dds/dds_link.hpp"
#include "dds/ros2_definitions.hpp"
#include "drone/remote_drone_actor.hpp"
#include "config/scenario_text.hpp"
#include "embedded/embedded_session.hpp"
#include "embedded/recording_tap.hpp"
#include "net/ws_server.hpp"
#include "session/member_gateway.hpp"
#include "mcap/recover.hpp"
#include "protocol/codec.hpp"
#include "recording/session_recorder.hpp"
#include "replay/replay_library.hpp"
#include "sim/scenario/scenario.hpp"

#include <CLI/CLI.hpp>
#include <caf/all.hpp>

#include <atomic>
#include <chrono>
#include <csignal>
#include <iostream>
#include <map>
#include <set>
#include <thread>
#include <variant>

#ifndef FLOCKXR_DEFAULT_SCENARIO
#define FLOCKXR_DEFAULT_SCENARIO "deploy/scenarios/paper.yaml"
#endif

namespace {
std::atomic<bool> g_stop{false};
void on_signal(int) { g_stop = true; }

/// Returns at SIGINT or SIGTERM, or after `run_for_s` [s] when that is positive.
void wait_for_stop(double run_for_s) {
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  const auto start = std::chrono::steady_clock::now();
  while (!g_stop && (run_for_s <= 0.0 || std::chrono::steady_clock::now() - start < std::chrono::duration<double>(run_for_s)))
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
}

/// flockxr-server --replay: the recordings at `path` served to browsers instead of live sessions.
int serve_replays(caf::actor_system& system, const flockxr::server::ServerConfig& config, const std::string& path,
                  double run_for_s) {
  using namespace flockxr;
  auto replays = replay::spawn_replays(system, path);
  if (!replays) {
    log::error("replay", "--replay " + replays.error().reason);
    return 1;
  }
  server::WsServer web(actors::session_names(*replays),
                       actors::member_gateways(system, {*replays, config.net.max_refused_hellos}), config.net);
  const auto started = web.start();
  const auto stop_replays = [&] {
    for (const auto& [name, actor] : *replays) caf::anon_send_exit(actor, caf::exit_reason::user_shutdown);
  };
  if (!started) {
    log::error("net", started.error().reason);
    stop_replays();
    return 1;
  }
  for (const auto& [name, actor] : *replays) std::cout << "flockxr-server: replay '" << name << "'\n";
  const char* scheme = config.net.tls.enabled ? "https" : "http";
  std::cout << "flockxr-server: open " << scheme << "://" << config.net.address << ":" << *started
            << "/  (replays: every visitor a spectator)" << std::endl;
  wait_for_stop(run_for_s);
  std::cout << "flockxr-server: shutting down" << std::endl;
  web.stop("the server is shutting down");
  stop_replays();
  return 0;
}
}  // namespace

int main(int argc, char** argv) {
  using namespace flockxr;
  CLI::App app{"FlockXR server: shared control of simulated drone teams over WebSocket."};
  std::string config_path, scenario_path = FLOCKXR_DEFAULT_SCENARIO, address, web_root, log_level = "info";
  std::string record_dir, recover_path, recover_out, replay_path;
  int port = -1, dds_domain = -2;
  double run_for_s = 0.0;
  bool self_signed = false;
  app.add_flag("--tls-self-signed", self_signed, "Serve https/wss with a self-signed certificate made at start");
  app.add_option("--config", config_path, "Server configuration (YAML, see deploy/server.yaml)");
  app.add_option("--scenario", scenario_path, "Scenario of the one session without --config, named after the scenario's name: (else the file's stem)")
      ->capture_default_str();
  app.add_option("--address", address, "Address to listen on (overrides the configuration)");
  app.add_option("--port", port, "Port, 0 for any free one (overrides the configuration)")->check(CLI::Range(0, 65535));
  app.add_option("--web-root", web_root, "The built web client to serve (default: the configuration's web.root, else the build's)");
  app.add_option("--dds-domain", dds_domain, "DDS domain of the drone link (overrides the configuration)")
      ->check(CLI::Range(0, 232));
  app.add_option("--run-for", run_for_s, "Stop after this many seconds (0: until SIGINT or SIGTERM)");
  app.add_option("--log-level", log_level,
                 "What every part (net, dds, map, recording) logs to stderr: error, warn, info (refusals, closes, drones "
                 "joining) or debug (every transport end)")
      ->check(CLI::IsMember({"error", "warn", "info", "debug"}))
      ->capture_default_str();
  app.add_option("--record", record_dir, "Record every session into this directory (MCAP, one file per session run)");
  app.add_option("--recover", recover_path,
                 "Rewrite a recording cut short (kill -9, power loss) as a complete indexed MCAP file, then exit");
  app.add_option("--replay", replay_path,
                 "Serve a recording (FILE.mcap) or every recording in a directory to browsers, every visitor a spectator, "
                 "instead of live sessions");
  app.add_option("--recover-out", recover_out, "Where --recover writes (default: FILE with .recovered.mcap)");
  CLI11_PARSE(app, argc, argv);
  // A file over the process's size limit (ulimit -f) is a write error the recorder reports,
  // not a signal that ends the server.
  std::signal(SIGXFSZ, SIG_IGN);
  log::set_program("flockxr-server");
  log::set_level(*log::parse_level(log_level));

  if (!recover_path.empty()) {
    if (recover_out.empty()) {
      const auto dot = recover_path.rfind(".mcap");
      recover_out = (dot == std::string::npos ? recover_path : recover_path.substr(0, dot)) + ".recovered.mcap";
    }
    const auto report = mcap::recover(recover_path, recover_out);
    if (!report) {
      log::error("recording", "--recover " + recover_path + ": " + report.error().reason);
      return 1;
    }
    std::cout << "flockxr-server: recovered " << report->messages << " messages in " << report->chunks << " chunks of "
              << recover_path << " into " << recover_out << " (" << report->bytes_dropped << " bytes at the end dropped)\n";
    return 0;
  }

  auto loaded = config_path.empty() ? server::default_server_config(scenario_path) : server::load_server_config(config_path);
  if (!loaded) {
    log::error("server", loaded.error().reason);
    return 2;
  }
  server::ServerConfig& config = *loaded;
  if (!address.empty()) config.net.address = address;
  if (port >= 0) config.net.port = static_cast<unsigned short>(port);
  if (!web_root.empty()) config.net.web_root = web_root;
  if (config.net.web_root.empty()) config.net.web_root = FLOCKXR_DEFAULT_WEB_ROOT;
  if (self_signed) {
    config.net.tls.enabled = true;
    config.net.tls.self_signed = true;
  }
  if (dds_domain >= 0) config.dds_domain = dds_domain;
  if (!record_dir.empty())
    for (auto& entry : config.sessions) {
      entry.record.enabled = true;
      entry.record.directory = record_dir;
    }
  const char* scheme = config.net.tls.enabled ? "https" : "http";
  const char* ws_scheme = config.net.tls.enabled ? "wss" : "ws";

  flockxr::actors::ActorSystemConfig cfg;
  cfg.set("scheduler.policy", caf::atom("sharing"));  // wakes workers at once: no polling sleeps, less CPU
  caf::actor_system system{cfg};
  if (!replay_path.empty()) return serve_replays(system, config, replay_path, run_for_s);
  // The DDS link, when a scenario has drones that fly over it.
  std::unique_ptr<dds::DdsLink> link;
  std::string link_error;
  for (const auto& entry : config.sessions)
    for (const auto& d : entry.scenario.drones)
      if (d.link == sim::DroneLink::kDds && !link && link_error.empty()) {
        auto opened = dds::DdsLink::open({config.dds_domain, {config.dds_multicast_discovery, config.dds_peers}, config.dds_limits});
        if (!opened) link_error = opened.error().reason;
        else link = std::move(opened).value();
      }
  if (!link_error.empty()) {
    log::error("dds", link_error);
    return 1;
  }
  const server::RemoteDroneSpawner remote = [&](std::size_t index, const sim::DroneSpawn& spawn, actors::team_actor team,
                                                actors::map_actor map) {
    actors::remote_drone_actor actor;
    const auto added = link->add_drone(spawn, [&](dds::CommandSink sink) {
      actor = actors::spawn_remote_drone(system, actors::RemoteDroneConfig{index, spawn.id, std::move(sink)}, team, map);
      return actor;
    });
    if (!added) link_error = added.error().reason;
    return added ? actors::drone_actor(actor) : actors::drone_actor{};
  };

  // Recordings open before any session starts: a directory that cannot be written stops the server here.
  std::map<std::string, std::shared_ptr<recording::SessionRecorder>> recorder_of;
  for (const auto& entry : config.sessions) {
    if (!entry.record.enabled) continue;
    auto scenario_text = server::resolved_scenario_yaml(entry.scenario_path);
    if (!scenario_text) {
      log::error("recording", "recording '" + entry.session.name + "': " + scenario_text.error().reason);
      return 1;
    }
    auto started = recording::SessionRecorder::start(
        entry.record, {entry.session.name, *scenario_text, entry.scenario_path, server::recorded_settings(config, entry)});
    if (!started) {
      log::error("recording", "recording '" + entry.session.name + "': " + started.error().reason);
      return 1;
    }
    recorder_of[entry.session.name] = std::move(*started);
  }

  std::vector<server::EmbeddedSession> sessions;
  std::vector<std::shared_ptr<recording::SessionRecorder>> recorders;
  std::map<std::string, actors::session_actor> by_name;
  std::map<std::string, actors::live_session_actor> session_of_drone;  // the px4 drones' sessions, for their reports
  for (const auto& entry : config.sessions) {
    auto session_config = entry.session;
    std::set<std::string> linked;
    for (const auto& d : entry.scenario.drones)
      if (d.link == sim::DroneLink::kDds) linked.insert(d.id);
    // An admin's drone_action reaches the drone's autopilot; never anything else.
    if (link)
      session_config.drone_action = [&link, linked](const protocol::DroneAction& a) -> std::string {
        if (!linked.count(a.drone_id)) return "no drone '" + a.drone_id + "' over DDS in this session";
        constexpr dds::Px4Action kActions[] = {dds::Px4Action::kArm, dds::Px4Action::kDisarm, dds::Px4Action::kOffboard,
                                               dds::Px4Action::kHold};
        const auto sent = link->px4_action(a.drone_id, kActions[static_cast<std::size_t>(a.action)]);
        return sent ? std::string() : sent.error().reason;
      };
    std::shared_ptr<recording::SessionRecorder> recorder = recorder_of[entry.session.name];
    if (recorder) {
      session_config.observer = std::make_shared<server::RecordingTap>(recorder);
      session_config.observer_snapshot_period_s = entry.record.snapshot_period_s;
    }
    sessions.push_back(server::spawn_embedded_session(system, entry.scenario, session_config, remote));
    by_name[entry.session.name] = sessions.back().session;
    if (recorder) {
      // A full disk or the size limit: a log line and a notice to the session's admins; the session goes on.
      recorder->on_stopped([session = sessions.back().session](const std::string& reason) {
        log::warn("recording", reason);
        caf::anon_send(session, actors::notice_atom::value, reason);
      });
      std::cout << "flockxr-server: recording session '" << entry.session.name << "' to " << recorder->path() << "\n";
      recorders.push_back(std::move(recorder));
    }
    for (const auto& id : linked) session_of_drone[id] = sessions.back().session;
  }
  const auto started_at = std::chrono::steady_clock::now();
  if (link)
    link->on_px4_report([session_of_drone, started_at](const std::string& drone, const std::string& text) {
      const auto it = session_of_drone.find(drone);
      if (it == session_of_drone.end()) return;
      const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - started_at).count();
      caf::anon_send(it->second, actors::broadcast_atom::value, actors::WireFrame{protocol::encode_drone_report({drone, t, text})});
    });
  auto stop_all = [&] {
    if (link) {
      link->stop();  // no sample reaches an actor after this
      std::cout << link->summary() << std::flush;
    }
    for (const auto& s : sessions) server::stop(s);
    for (const auto& r : recorders) {
      r->stop();  // what is queued goes to the file, then its summary and footer
      const auto c = r->counters();
      std::cout << "flockxr-server: recorded " << c.messages_written << " messages (" << c.messages_dropped << " dropped, "
                << c.bytes_written << " bytes) to " << r->path() << "\n";
    }
  };
  if (!link_error.empty()) {
    log::error("dds", link_error);
    stop_all();
    return 1;
  }
  if (link) {
    // The drones' samples of recorded sessions, as CDR with their ROS 2 definitions (as rosbag2 keeps them).
    std::map<std::string, std::shared_ptr<recording::SessionRecorder>> recorder_of_drone;
    for (const auto& entry : config.sessions)
      if (const auto r = recorder_of.find(entry.session.name); r != recorder_of.end() && r->second)
        for (const auto& d : entry.scenario.drones)
          if (d.link == sim::DroneLink::kDds) recorder_of_drone[d.id] = r->second;
    if (!recorder_of_drone.empty())
      link->on_sample([recorder_of_drone](const dds::LinkSample& sample) {
        const auto r = recorder_of_drone.find(sample.drone_id);
        if (r == recorder_of_drone.end()) return;
        const auto definition = dds::ros2msg_definition(sample.type);
        r->second->link_sample(sample.topic, sample.type, definition ? std::string(*definition) : std::string(),
                               sample.unix_ns, sample.cdr);
      });
    link->start();
  }

  server::WsServer web(actors::session_names(by_name), actors::member_gateways(system, {by_name, config.net.max_refused_hellos}),
                       config.net);
  const auto started = web.start();
  if (!started) {
    log::error("net", started.error().reason);
    stop_all();
    return 1;
  }
  const unsigned short bound = *started;
  for (const auto& entry : config.sessions) {
    std::size_t over_dds = 0;
    for (const auto& d : entry.scenario.drones) over_dds += d.link == sim::DroneLink::kDds;
    std::cout << "flockxr-server: session '" << entry.session.name << "' with " << entry.scenario.drones.size() - over_dds
              << " simulated drones and " << over_dds << " over DDS (" << entry.scenario_path << ")\n";
  }
  for (const auto& line : server::describe_access(config)) std::cout << "flockxr-server: " << line << "\n";
  if (link)
    std::cout << "flockxr-server: DDS drone link on domain "
              << (config.dds_domain >= 0 ? std::to_string(config.dds_domain) : std::string("of CYCLONEDDS_URI"))
              << (config.dds_multicast_discovery ? ", multicast discovery" : "") << "\n";
  for (const auto& entry : config.sessions)
    for (const auto& d : entry.scenario.drones)
      if (d.link == sim::DroneLink::kDds)
        std::cout << "flockxr-server: drone '" << d.id << "' (" << sim::to_string(d.dds.profile) << "): " << d.dds.odom_topic
                  << ", " << d.dds.cloud_topic << " -> " << d.dds.cmd_topic << "\n";
  std::cout << "flockxr-server: open " << scheme << "://" << config.net.address << ":" << bound << "/  (WebSocket "
            << ws_scheme << "://" << config.net.address << ":" << bound << "/ws, health /healthz)" << std::endl;

  wait_for_stop(run_for_s);

  std::cout << "flockxr-server: shutting down" << std::endl;
  web.stop("the server is shutting down");  // every client is told why
  stop_all();                               // the drones stop where they are
  return 0;
}
