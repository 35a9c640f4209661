#pragma once

#include "protocol/messages.hpp"
#include "sim/scenario/scenario.hpp"

#include <optional>
#include <string>
#include <vector>

namespace flockxr::client {

/// What flockxr-client was asked to do, from its command line.
struct ClientOptions {
  std::string host = "127.0.0.1";
  int port = 8080;
  /// The hello: session, role, token and name.
  protocol::Hello hello{protocol::kProtocolVersion, "paper", session::Role::kSpectator, "", "flockxr-client"};
  bool session_given = false;           ///< --session was on the command line (else see session_to_join)
  std::string role_name = "spectator";  ///< the role as given (spectator, operator or admin), for the "joined" line
  bool take_control = false;            ///< acquire control and keep it alive (also with a script)
  std::string script_path;              ///< scenario whose operator script drives the marker; empty: none
  std::string record_path;              ///< --record: CSV of the team's state; empty: none
  std::string drones_path;              ///< --record-drones: CSV of every drone of every TeamState; empty: none
  std::string metrics_path;             ///< --metrics: the run's Table II metrics (needs a script); empty: none
  double duration_s = 30.0;             ///< how long to stay [s]
  std::vector<protocol::DroneAction> drone_actions;  ///< asked after every join, in order
  bool quiet = false;                   ///< print only the summary (and what the scripts read: joins, errors, reports)
  bool tls = false;                     ///< wss://, the server's certificate not verified
  bool reconnect = false;               ///< join again every 0.5 s after the connection dropped
};

/// The command line read: the options, or that the program ends now with `exit_code` (--help:
/// 0; a bad argument: CLI11's code or 2; what to say is already printed).
struct CommandLine {
  std::optional<ClientOptions> options;
  int exit_code = 0;
};

/// Parses flockxr-client's command line (CLI11), checks what depends on what (--metrics needs
/// --script) and reads --drone-action DRONE:ACTION into drone actions.
CommandLine parse_command_line(int argc, char** argv);

/// The session to join: --session when given, else the one a server started with the --script
/// scenario names after it (sim::default_session_name: its `name:`, else the file's stem),
/// else paper.
std::string session_to_join(const ClientOptions& options, const sim::Scenario* script);

/// One --drone-action value (DRONE:arm, disarm, offboard or hold), or none when it is not one.
std::optional<protocol::DroneAction> parse_drone_action(const std::string& text);

/// flockxr-client's exit codes.
inline constexpr int kExitDone = 0;        ///< the goal reached, or the time is up
inline constexpr int kExitConnection = 1;  ///< no connection, or the server closed it before the goal
inline constexpr int kExitUsage = 2;       ///< a bad argument, a file that cannot be read or written
inline constexpr int kExitRefused = 3;     ///< the server refused the hello (no such session, wrong token, version)

}  // namespace flockxr::client
