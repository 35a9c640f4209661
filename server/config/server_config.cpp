#include "config/server_config.hpp"

#include "session/core/admission.hpp"
#include "sim/scenario/scenario_run.hpp"
#include "sim/scenario/yaml_section.hpp"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <set>

namespace flockxr::server {
namespace {

using config::ConfigError;
using config::Section;

std::string env_token(const std::string& session, const char* role) {
  std::string name = "FLOCKXR_" + session + "_" + role + "_TOKEN";
  std::transform(name.begin(), name.end(), name.begin(), [](unsigned char c) {
    return std::isalnum(c) ? static_cast<char>(std::toupper(c)) : '_';
  });
  const char* value = std::getenv(name.c_str());
  return value ? value : "";
}

constexpr std::pair<const char*, session::Role> kRoles[] = {
    {"operator", session::Role::kOperator}, {"admin", session::Role::kAdmin}, {"spectator", session::Role::kSpectator}};

void read_tokens(Section s, actors::SessionConfig& c) {
  for (const auto& [key, role] : kRoles) {
    std::string token;
    s.read(key, token);
    if (const auto env = env_token(c.name, key); !env.empty()) token = env;
    c.tokens[role] = token;
  }
  s.finish();
}

/// `open: [spectator, ...]`: the roles anyone may join although others have tokens.
void read_open_roles(Section& s, actors::SessionConfig& c) {
  const auto list = s.get("open");
  if (!list) return;
  if (!list.IsSequence()) s.fail("open", "expected a list of roles (spectator, operator, admin)");
  for (std::size_t i = 0; i < list.size(); ++i) {
    std::string name;
    try {
      name = list[i].as<std::string>();
    } catch (const YAML::Exception&) {
      s.fail("open[" + std::to_string(i) + "]", "expected a role name");
    }
    const auto* found = std::find_if(std::begin(kRoles), std::end(kRoles), [&](const auto& r) { return name == r.first; });
    if (found == std::end(kRoles)) s.fail("open[" + std::to_string(i) + "]", "'" + name + "' is not a role (spectator, operator, admin)");
    c.open_roles.insert(found->second);
  }
}

/// `limits.max_refused_hellos`: refused hellos on one connection before it is closed.
void read_hello_limit(Section& s, NetConfig& net) {
  s.read("max_refused_hellos", net.max_refused_hellos);
  if (net.max_refused_hellos == 0) s.fail("max_refused_hellos", "must be > 0");
}

/// The session-level lease keys of the `lease` section (applied to every session).
void read_takeover_timeout(Section& s, double& takeover_timeout_s) {
  s.read("takeover_timeout_s", takeover_timeout_s);
  config::require_positive(s, "takeover_timeout_s", takeover_timeout_s);
}

/// A session's `record:` section; its directory is relative to the configuration's folder.
void read_record(Section s, const std::filesystem::path& folder, recording::RecordingConfig& r) {
  r.enabled = true;
  s.read("enabled", r.enabled);
  s.read("directory", r.directory);
  if (r.directory.empty()) s.fail("directory", "must not be empty");
  r.directory = (folder / r.directory).lexically_normal().string();
  double max_mb = static_cast<double>(r.max_bytes >> 20);
  s.read("max_size_mb", max_mb);
  if (max_mb < 1.0) s.fail("max_size_mb", "must be at least 1");
  r.max_bytes = static_cast<std::uint64_t>(max_mb * 1024.0 * 1024.0);
  std::string compression = recording::to_string(r.compression);
  s.read("compression", compression);
  if (!recording::parse_compression(compression, r.compression)) s.fail("compression", "expected zstd, lz4 or none");
  s.read("snapshot_period_s", r.snapshot_period_s);
  config::require_positive(s, "snapshot_period_s", r.snapshot_period_s);
  s.finish();
}

ServerConfig parse(const YAML::Node& root_node, const std::filesystem::path& folder) {
  ServerConfig out;
  Section root(root_node, "");
  {
    Section s(root.get("listen"), "listen");
    s.read("address", out.net.address);
    int port = out.net.port;
    s.read("port", port);
    if (port < 0 || port > 65535) s.fail("port", "must be 0 .. 65535");
    out.net.port = static_cast<unsigned short>(port);
    s.finish();
  }
  {
    Section s(root.get("limits"), "limits");
    s.read("max_frame_bytes", out.net.max_frame_bytes);
    s.read("max_queue_bytes", out.net.max_queue_bytes);
    s.read("rate_limit_per_s", out.net.rate_limit_per_s);
    s.read("rate_burst", out.net.rate_burst);
    s.read("abuse_limit", out.net.abuse_limit);
    read_hello_limit(s, out.net);
    s.read("hello_timeout_s", out.net.hello_timeout_s);
    s.read("frame_timeout_s", out.net.frame_timeout_s);
    s.read("request_timeout_s", out.net.request_timeout_s);
    s.read("max_connections", out.net.max_connections);
    s.read("max_connections_per_address", out.net.max_connections_per_address);
    s.read("max_request_header_bytes", out.net.max_request_header_bytes);
    s.read("max_request_body_bytes", out.net.max_request_body_bytes);
    config::require_positive(s, "rate_limit_per_s", out.net.rate_limit_per_s);
    config::require_positive(s, "rate_burst", out.net.rate_burst);
    config::require_positive(s, "hello_timeout_s", out.net.hello_timeout_s);
    config::require_positive(s, "frame_timeout_s", out.net.frame_timeout_s);
    config::require_positive(s, "request_timeout_s", out.net.request_timeout_s);
    if (out.net.max_frame_bytes < 64) s.fail("max_frame_bytes", "must be at least 64");
    if (out.net.max_request_header_bytes < 1024) s.fail("max_request_header_bytes", "must be at least 1024");
    s.finish();
  }
  {
    Section s(root.get("tls"), "tls");
    auto& t = out.net.tls;
    s.read("enabled", t.enabled);
    s.read("certificate_file", t.certificate_file);
    s.read("key_file", t.key_file);
    s.read("self_signed", t.self_signed);
    s.read("self_signed_names", t.self_signed_names);
    for (std::string* f : {&t.certificate_file, &t.key_file})
      if (!f->empty() && std::filesystem::path(*f).is_relative()) *f = (folder / *f).string();
    if (t.enabled && t.certificate_file.empty() != t.key_file.empty())
      s.fail("", "give both certificate_file and key_file, or neither");
    if (t.enabled && t.certificate_file.empty() && !t.self_signed)
      s.fail("", "enabled needs certificate_file and key_file, or self_signed: true");
    s.finish();
  }
  {
    Section s(root.get("web"), "web");
    std::string web_root;
    s.read("root", web_root);
    if (const auto origins = s.get("allowed_origins")) {
      if (!origins.IsSequence()) s.fail("allowed_origins", "expected a list of origins");
      for (const auto& item : origins) {
        const std::string origin = item.IsScalar() ? item.as<std::string>() : "";
        if (!origin.starts_with("http://") && !origin.starts_with("https://"))
          s.fail("allowed_origins", "'" + origin + "' is not an origin (http[s]://host[:port])");
        out.net.allowed_origins.push_back(origin);
      }
    }
    if (!web_root.empty()) out.net.web_root = std::filesystem::path(web_root).is_relative() ? folder / web_root : std::filesystem::path(web_root);
    s.finish();
  }
  double stale = 2.0, status = 1.0, takeover_timeout = 10.0;
  {
    Section s(root.get("lease"), "lease");
    s.read("stale_after_s", stale);
    s.read("status_period_s", status);
    read_takeover_timeout(s, takeover_timeout);
    config::require_positive(s, "stale_after_s", stale);
    config::require_positive(s, "status_period_s", status);
    s.finish();
  }
  {
    Section s(root.get("dds"), "dds");
    s.read("domain_id", out.dds_domain);
    if (out.dds_domain > 232) s.fail("domain_id", "must be at most 232 (negative: CYCLONEDDS_URI's domain)");
    auto& l = out.dds_limits;
    s.read("lost_after_s", l.lost_after_s);
    s.read("max_cloud_points", l.max_cloud_points);
    s.read("max_pose_gap_s", l.max_pose_gap_s);
    s.read("max_speed_mps", l.max_speed_mps);
    config::require_positive(s, "lost_after_s", l.lost_after_s);
    config::require_positive(s, "max_pose_gap_s", l.max_pose_gap_s);
    config::require_positive(s, "max_speed_mps", l.max_speed_mps);
    if (l.max_cloud_points == 0) s.fail("max_cloud_points", "must be > 0");
    s.read("multicast_discovery", out.dds_multicast_discovery);
    if (const auto peers = s.get("peers")) {
      if (!peers.IsSequence()) s.fail("peers", "expected a list of host names or addresses");
      for (std::size_t i = 0; i < peers.size(); ++i) {
        const std::string peer = peers[i].IsScalar() ? peers[i].as<std::string>() : std::string();
        // Host names, IPv4 and IPv6 addresses only: the peer goes into Cyclone's XML.
        if (peer.empty() || peer.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789.-:[]") != std::string::npos)
          s.fail("peers", "entry " + std::to_string(i) + " is not a host name or address");
        out.dds_peers.push_back(peer);
      }
    }
    s.finish();
  }
  std::set<std::string> dds_ids;
  const auto list = root.require("sessions");
  if (!list.IsSequence() || list.size() == 0) root.fail("sessions", "expected a non-empty list");
  std::set<std::string> names;
  for (std::size_t i = 0; i < list.size(); ++i) {
    Section s(list[i], "sessions[" + std::to_string(i) + "]");
    SessionEntry e;
    s.require("name");
    s.read("name", e.session.name);
    if (e.session.name.empty() || !names.insert(e.session.name).second) s.fail("name", "must be unique and not empty");
    s.require("scenario");
    s.read("scenario", e.scenario_path);
    e.session.lease_stale_after_s = stale;
    e.session.status_period_s = status;
    e.session.takeover_timeout_s = takeover_timeout;
    read_tokens(Section(s.get("tokens"), s.child("tokens")), e.session);
    read_open_roles(s, e.session);
    if (const auto fence = s.get("geofence")) {
      Section g(fence, s.child("geofence"));
      Eigen::Vector3d lo, hi;
      g.require("min");
      g.require("max");
      g.read("min", lo);
      g.read("max", hi);
      if ((hi.array() <= lo.array()).any()) g.fail("max", "must exceed min on every axis");
      g.finish();
      e.session.geofence = std::make_pair(lo, hi);
    }
    if (const auto rec = s.get("record")) read_record(Section(rec, s.child("record")), folder, e.record);
    s.finish();
    const std::filesystem::path scenario = folder / e.scenario_path;
    auto loaded = sim::load_scenario(scenario.string());
    if (!loaded) throw ConfigError("sessions[" + std::to_string(i) + "].scenario: " + loaded.error().reason);
    e.scenario_path = scenario.string();
    e.scenario = std::move(loaded).value();
    for (const auto& d : e.scenario.drones)
      if (d.link == sim::DroneLink::kDds && !dds_ids.insert(d.id).second)
        throw ConfigError("sessions[" + std::to_string(i) + "]: the DDS drone '" + d.id + "' is in another session too");
    out.sessions.push_back(std::move(e));
  }
  root.finish();
  return out;
}

}  // namespace

Result<ServerConfig> load_server_config(const std::string& path) {
  try {
    return parse(YAML::LoadFile(path), std::filesystem::path(path).parent_path());
  } catch (const ConfigError& e) {
    return invalid_input(path + ": " + e.what());
  } catch (const YAML::BadFile&) {
    return io_error(path + ": cannot be opened");
  } catch (const YAML::Exception& e) {
    return invalid_input(path + ": " + e.what());
  }
}

Result<ServerConfig> default_server_config(const std::string& scenario_path) {
  auto loaded = sim::load_scenario(scenario_path);
  if (!loaded) return loaded.error();
  ServerConfig c;
  SessionEntry e;
  e.session.name = sim::default_session_name(*loaded, scenario_path);
  for (const auto& [key, role] : kRoles)
    if (const auto env = env_token(e.session.name, key); !env.empty()) e.session.tokens[role] = env;
  e.scenario_path = scenario_path;
  e.scenario = std::move(loaded).value();
  c.sessions.push_back(std::move(e));
  return c;
}

std::vector<std::string> describe_access(const ServerConfig& config) {
  std::vector<std::string> lines;
  for (const auto& entry : config.sessions) {
    const session::RoleAccess access{entry.session.tokens, entry.session.open_roles};
    const auto open = session::open_roles(access);
    std::string line = "session '" + entry.session.name + "': ";
    if (open.empty()) {
      line += "every role asks its token";
    } else {
      line += "open to anyone as ";
      for (std::size_t i = 0; i < open.size(); ++i) line += (i ? ", " : "") + std::string(session::to_string(open[i]));
      line += session::any_token(access) ? " (listed open); the other roles ask their token" : " (no token set)";
    }
    lines.push_back(line);
  }
  return lines;
}

}  // namespace flockxr::server

namespace flockxr::server {

std::map<std::string, std::string> recorded_settings(const ServerConfig& config, const SessionEntry& session) {
  std::map<std::string, std::string> out;
  const auto& net = config.net;
  out["listen.address"] = net.address;
  out["listen.port"] = std::to_string(net.port);
  out["tls.enabled"] = net.tls.enabled ? "true" : "false";
  out["limits.max_frame_bytes"] = std::to_string(net.max_frame_bytes);
  out["limits.max_queue_bytes"] = std::to_string(net.max_queue_bytes);
  out["limits.rate_limit_per_s"] = std::to_string(net.rate_limit_per_s);
  out["session.name"] = session.session.name;
  out["session.scenario"] = session.scenario_path;
  out["session.lease_stale_after_s"] = std::to_string(session.session.lease_stale_after_s);
  out["session.takeover_timeout_s"] = std::to_string(session.session.takeover_timeout_s);
  for (const auto& [name, role] : kRoles) {
    const auto token = session.session.tokens.find(role);
    const bool open = session.session.open_roles.count(role) > 0;
    out[std::string("session.roles.") + name] = token != session.session.tokens.end() && !token->second.empty() ? "token set"
                                                : open                                                            ? "open"
                                                                                                                  : "default";
  }
  if (session.session.geofence) {
    const auto& [lo, hi] = *session.session.geofence;
    out["session.geofence"] = "[" + std::to_string(lo.x()) + ", " + std::to_string(lo.y()) + ", " + std::to_string(lo.z()) +
                              "] .. [" + std::to_string(hi.x()) + ", " + std::to_string(hi.y()) + ", " +
                              std::to_string(hi.z()) + "]";
  }
  out["dds.domain"] = std::to_string(config.dds_domain);
  out["record.compression"] = recording::to_string(session.record.compression);
  out["record.max_bytes"] = std::to_string(session.record.max_bytes);
  out["record.snapshot_period_s"] = std::to_string(session.record.snapshot_period_s);
  return out;
}

}  // namespace flockxr::server
