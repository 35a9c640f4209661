#include "client_options.hpp"

#include "sim/scenario/scenario_run.hpp"

#include <CLI/CLI.hpp>

#include <iostream>

namespace flockxr::client {

namespace {

session::Role role_of(const std::string& s) {
  if (s == "operator") return session::Role::kOperator;
  if (s == "admin") return session::Role::kAdmin;
  return session::Role::kSpectator;
}

}  // namespace

std::optional<protocol::DroneAction> parse_drone_action(const std::string& text) {
  const auto colon = text.find(':');
  const std::string what = colon == std::string::npos ? "" : text.substr(colon + 1);
  protocol::DroneActionKind kind{};
  if (what == "arm") kind = protocol::DroneActionKind::kArm;
  else if (what == "disarm") kind = protocol::DroneActionKind::kDisarm;
  else if (what == "offboard") kind = protocol::DroneActionKind::kOffboard;
  else if (what == "hold") kind = protocol::DroneActionKind::kHold;
  else return std::nullopt;
  return protocol::DroneAction{text.substr(0, colon), kind};
}

std::string session_to_join(const ClientOptions& options, const sim::Scenario* script) {
  if (options.session_given || !script) return options.hello.session;
  return sim::default_session_name(*script, options.script_path);
}

CommandLine parse_command_line(int argc, char** argv) {
  CLI::App app{"Headless FlockXR client: join a session, watch, take control, play a scripted marker."};
  app.footer("Exit codes: 0 the goal reached or the time is up, 1 no connection or the server closed it, 2 a bad "
             "argument or file, 3 the server refused the hello (no such session, wrong or missing token, version).");
  ClientOptions o;
  std::vector<std::string> drone_actions;
  app.add_option("--host", o.host)->capture_default_str();
  app.add_option("--port", o.port)->capture_default_str()->check(CLI::Range(1, 65535));
  app.add_option("--session", o.hello.session, "Default: the --script scenario's name (else its file's stem), else paper");
  app.add_option("--role", o.role_name, "spectator, operator or admin")
      ->check(CLI::IsMember({"spectator", "operator", "admin"}))
      ->capture_default_str();
  app.add_option("--token", o.hello.token, "The role's token");
  app.add_option("--name", o.hello.name)->capture_default_str();
  app.add_flag("--take-control", o.take_control, "Acquire control and keep it alive");
  app.add_option("--script", o.script_path,
                 "Scenario file whose operator drives the marker (implies --take-control): its operator script, or the "
                 "operator model when it has no steps");
  app.add_option("--record", o.record_path, "CSV file for the team's state");
  app.add_option("--metrics", o.metrics_path,
                 "With --script: the run's Table II metrics (metric,value rows as flockxr-experiment's table.csv)");
  app.add_option("--record-drones", o.drones_path,
                 "CSV file with every drone of every TeamState: arrival wall clock, age of its newest drone sample, lost");
  app.add_option("--duration", o.duration_s, "Seconds to stay (the script also ends at the scenario's goal)")
      ->capture_default_str();
  app.add_option("--drone-action", drone_actions,
                 "After joining, ask a drone's autopilot for DRONE:ACTION (arm, disarm, offboard, hold; admins only), in order");
  app.add_flag("--quiet", o.quiet, "Print only the summary");
  app.add_flag("--tls", o.tls, "wss:// (the server's certificate is not verified)");
  app.add_flag("--reconnect", o.reconnect,
               "When the connection drops, join again every 0.5 s until --duration ends (and take control again)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return {std::nullopt, app.exit(e)};
  }
  o.hello.role = role_of(o.role_name);
  o.session_given = app.count("--session") > 0;
  if (!o.metrics_path.empty() && o.script_path.empty()) {
    std::cerr << "flockxr-client: --metrics needs --script (the scenario's world and goal)\n";
    return {std::nullopt, kExitUsage};
  }
  if (!o.script_path.empty()) o.take_control = true;
  for (const auto& a : drone_actions) {
    const auto action = parse_drone_action(a);
    if (!action) {
      std::cerr << "flockxr-client: --drone-action " << a << ": expected DRONE:arm|disarm|offboard|hold\n";
      return {std::nullopt, kExitUsage};
    }
    o.drone_actions.push_back(*action);
  }
  return {std::move(o), kExitDone};
}

}  // namespace flockxr::client
