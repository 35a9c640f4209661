#pragma once

#include "common/core/result.hpp"
#include "drone/core/link_codec.hpp"
#include "net/ws_server.hpp"
#include "recording/recording_config.hpp"
#include "session/session_actor.hpp"
#include "sim/scenario/scenario.hpp"

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace flockxr::server {

/// One session the server runs: its settings and the scenario its simulated drones fly.
struct SessionEntry {
  actors::SessionConfig session;
  std::string scenario_path;  ///< resolved against the config file's folder
  sim::Scenario scenario;
  /// Whether and where the session's runs are recorded (`record:`; `--record DIR` turns it on).
  recording::RecordingConfig record;
};

/// Everything flockxr-server runs with (deploy/server.yaml documents each key).
struct ServerConfig {
  NetConfig net;
  /// The DDS drone link (used when a scenario has `link: dds` drones).
  int dds_domain = -1;  ///< negative: the domain of CYCLONEDDS_URI's configuration (else 0)
  drone::LinkLimits dds_limits;
  /// Discovery beyond CYCLONEDDS_URI's configuration: SPDP multicast (stock ROS 2 nodes find
  /// the server unaided; trusted networks only) and unicast peers (the drones' addresses).
  bool dds_multicast_discovery = false;
  std::vector<std::string> dds_peers;
  std::vector<SessionEntry> sessions;
};

/// Reads a server configuration, or the Error that prevented it: its reason names the key and
/// the line (kInvalidInput; a file that cannot be opened: kIo). Scenario paths are
/// relative to the configuration file. Tokens may also come from the environment:
/// FLOCKXR_<SESSION>_<ROLE>_TOKEN (upper case) overrides the file. When any role of a session
/// has a token, the roles without one are refused unless the session lists them under
/// `open:`. A DDS drone's id names its topics, so it must be unique across sessions.
Result<ServerConfig> load_server_config(const std::string& path);

/// The default when no file is given: one session on 127.0.0.1:8080 that flies the scenario
/// at `scenario_path`, named after it (sim::default_session_name: its `name:`, else the file's
/// stem; paper.yaml: "paper"), open to all unless FLOCKXR_<SESSION>_<ROLE>_TOKEN gives a role a
/// token (then the roles without one are closed: without a file no role can be listed open).
Result<ServerConfig> default_server_config(const std::string& scenario_path);

/// One line per session saying which roles anyone may join without a token, for the start
/// banner (e.g. "session 'paper': open to anyone as spectator, operator, admin (no token set)").
std::vector<std::string> describe_access(const ServerConfig& config);

/// The settings a recording of `session` keeps (MCAP metadata "server_config"): listen address,
/// limits, TLS on or off, the session's roles and geofence, the DDS link; never a secret: a
/// token shows as "set", a key file not at all.
std::map<std::string, std::string> recorded_settings(const ServerConfig& config, const SessionEntry& session);

}  // namespace flockxr::server
