#pragma once

#include "drone/core/link_codec.hpp"
#include "net/ws_server.hpp"
#include "session/session_actor.hpp"
#include "sim/scenario/scenario.hpp"

#include <optional>
#include <string>
#include <vector>

namespace flockxr::server {

/// One session the server runs: its settings and the scenario its simulated drones fly.
struct SessionEntry {
  actors::SessionConfig session;
  std::string scenario_path;  ///< resolved against the config file's folder
  sim::Scenario scenario;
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

/// Reads a server configuration; the error names the key and the line. Scenario paths are
/// relative to the configuration file. Tokens may also come from the environment:
/// FLOCKXR_<SESSION>_<ROLE>_TOKEN (upper case) overrides the file. A DDS drone's id names its
/// topics, so it must be unique across sessions.
struct ServerConfigResult {
  std::optional<ServerConfig> config;
  std::string error;
};
ServerConfigResult load_server_config(const std::string& path);

/// The default when no file is given: one session "paper" on 127.0.0.1:8080, open to all.
ServerConfigResult default_server_config(const std::string& scenario_path);

}  // namespace flockxr::server
