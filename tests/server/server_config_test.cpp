#include "config/server_config.hpp"

#include <doctest/doctest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

using namespace flockxr;

namespace {
/// This process's configuration file: ctest runs each test case as a process of its own, in
/// parallel, so a shared name would let one test read another's file.
std::filesystem::path config_file() {
  return std::filesystem::temp_directory_path() / ("flockxr_server_config_test_" + std::to_string(::getpid()) + ".yaml");
}

/// Writes `text` to this process's configuration file, with PAPER standing for the shipped
/// scenario's path.
std::string write_config(std::string text) {
  const std::string paper = FLOCKXR_SOURCE_DIR "/deploy/scenarios/paper.yaml";
  for (auto at = text.find("PAPER"); at != std::string::npos; at = text.find("PAPER")) text.replace(at, 5, paper);
  const auto path = config_file().string();
  std::ofstream(path) << text;
  return path;
}
}  // namespace

TEST_CASE("the shipped server configuration loads with its session, limits and geofence") {
  const auto r = server::load_server_config(FLOCKXR_SOURCE_DIR "/deploy/server.yaml");
  REQUIRE_MESSAGE(r.ok(), r.error().reason);
  const auto& c = *r;
  CHECK(c.net.address == "127.0.0.1");
  CHECK(c.net.port == 8080);
  CHECK(c.net.max_frame_bytes == 65536);
  REQUIRE(c.sessions.size() == 1);
  CHECK(c.sessions[0].session.name == "paper");
  CHECK(c.sessions[0].scenario.drones.size() == 3);
  CHECK(c.sessions[0].session.geofence.has_value());
  CHECK(c.sessions[0].session.lease_stale_after_s == 2.0);
}

TEST_CASE("server configuration errors name the key, and tokens come from the environment") {
  auto r = server::load_server_config(write_config("listen: {port: 70000}\nsessions: [{name: a, scenario: PAPER}]\n"));
  CHECK(r.error().reason.find("listen.port: must be 0 .. 65535") != std::string::npos);
  r = server::load_server_config(write_config("sessions: [{name: a, scenario: nowhere.yaml}]\n"));
  CHECK(r.error().reason.find("sessions[0].scenario") != std::string::npos);
  CHECK(r.error().reason.find("cannot be opened") != std::string::npos);
  r = server::load_server_config(write_config("sessions: [{name: a, scenario: PAPER}, {name: a, scenario: PAPER}]\n"));
  CHECK(r.error().reason.find("must be unique") != std::string::npos);
  r = server::load_server_config(write_config("lisen: {}\nsessions: [{name: a, scenario: PAPER}]\n"));
  CHECK(r.error().reason.find("lisen: is not a known key") != std::string::npos);

  setenv("FLOCKXR_LAB_OPERATOR_TOKEN", "from-env", 1);
  r = server::load_server_config(
      write_config("sessions: [{name: lab, scenario: PAPER, tokens: {operator: in-file}}]\n"));
  unsetenv("FLOCKXR_LAB_OPERATOR_TOKEN");
  REQUIRE_MESSAGE(r.ok(), r.error().reason);
  CHECK(r->sessions[0].session.tokens.at(session::Role::kOperator) == "from-env");
  std::filesystem::remove(config_file());
}

TEST_CASE("the dds section sets the drone link's limits, and a DDS drone in two sessions is refused") {
  const std::string mixed = FLOCKXR_SOURCE_DIR "/deploy/scenarios/mixed.yaml";
  auto r = server::load_server_config(write_config("dds: {domain_id: 7, lost_after_s: 0.3, max_cloud_points: 5000}\n"
                                                   "sessions: [{name: a, scenario: " + mixed + "}]\n"));
  REQUIRE_MESSAGE(r.ok(), r.error().reason);
  CHECK(r->dds_domain == 7);
  CHECK(r->dds_limits.lost_after_s == 0.3);
  CHECK(r->dds_limits.max_cloud_points == 5000);
  CHECK(r->sessions[0].scenario.drones[0].link == sim::DroneLink::kDds);
  CHECK(r->sessions[0].scenario.drones[1].link == sim::DroneLink::kSim);
  r = server::load_server_config(write_config("dds: {lost_after_s: 0}\nsessions: [{name: a, scenario: PAPER}]\n"));
  CHECK(r.error().reason.find("dds.lost_after_s: must be > 0") != std::string::npos);
  r = server::load_server_config(
      write_config("sessions: [{name: a, scenario: " + mixed + "}, {name: b, scenario: " + mixed + "}]\n"));
  CHECK(r.error().reason.find("the DDS drone 'drone0' is in another session too") != std::string::npos);
  std::filesystem::remove(config_file());
}

TEST_CASE("the transport's deadlines, caps and allowed origins come from limits and web") {
  auto r = server::load_server_config(write_config(
      "limits: {hello_timeout_s: 2.5, frame_timeout_s: 3, request_timeout_s: 4, max_connections: 10,\n"
      "         max_connections_per_address: 3, max_request_header_bytes: 4096, max_request_body_bytes: 100}\n"
      "web: {allowed_origins: ['https://lab.example.org:8443']}\n"
      "sessions: [{name: a, scenario: PAPER}]\n"));
  REQUIRE_MESSAGE(r.ok(), r.error().reason);
  const auto& n = r->net;
  CHECK(n.hello_timeout_s == 2.5);
  CHECK(n.frame_timeout_s == 3.0);
  CHECK(n.request_timeout_s == 4.0);
  CHECK(n.max_connections == 10);
  CHECK(n.max_connections_per_address == 3);
  CHECK(n.max_request_header_bytes == 4096);
  CHECK(n.max_request_body_bytes == 100);
  CHECK(n.allowed_origins == std::vector<std::string>{"https://lab.example.org:8443"});
  r = server::load_server_config(write_config("web: {allowed_origins: [lab.example.org]}\nsessions: [{name: a, scenario: PAPER}]\n"));
  CHECK(r.error().reason.find("web.allowed_origins: 'lab.example.org' is not an origin") != std::string::npos);
  r = server::load_server_config(write_config("limits: {hello_timeout_s: 0}\nsessions: [{name: a, scenario: PAPER}]\n"));
  CHECK(r.error().reason.find("limits.hello_timeout_s: must be > 0") != std::string::npos);
  std::filesystem::remove(config_file());
}

TEST_CASE("a session's record section turns recording on, relative to the file, and bad values name the key") {
  auto r = server::load_server_config(write_config(
      "sessions: [{name: lab, scenario: PAPER, record: {directory: recs, max_size_mb: 64, compression: lz4, snapshot_period_s: 5}}]\n"));
  REQUIRE_MESSAGE(r.ok(), r.error().reason);
  const auto& rec = r->sessions[0].record;
  CHECK(rec.enabled);
  CHECK(rec.directory == (config_file().parent_path() / "recs").lexically_normal().string());
  CHECK(rec.max_bytes == 64ull << 20);
  CHECK(rec.compression == recording::ChunkCompression::kLz4);
  CHECK(rec.snapshot_period_s == 5.0);
  const auto settings = server::recorded_settings(*r, r->sessions[0]);
  CHECK(settings.at("record.compression") == "lz4");
  CHECK(settings.at("session.name") == "lab");

  r = server::load_server_config(write_config("sessions: [{name: lab, scenario: PAPER, record: {compression: gzip}}]\n"));
  CHECK(r.error().reason.find("sessions[0].record.compression: expected zstd, lz4 or none") != std::string::npos);
  r = server::load_server_config(write_config("sessions: [{name: lab, scenario: PAPER, record: {max_size_mb: 0}}]\n"));
  CHECK(r.error().reason.find("record.max_size_mb") != std::string::npos);
  r = server::load_server_config(write_config("sessions: [{name: lab, scenario: PAPER, record: {enabled: false}}]\n"));
  REQUIRE_MESSAGE(r.ok(), r.error().reason);
  CHECK_FALSE(r->sessions[0].record.enabled);

  // Tokens never reach a recording: a set token shows as "token set".
  r = server::load_server_config(write_config("sessions: [{name: lab, scenario: PAPER, tokens: {operator: s3cr3t}}]\n"));
  REQUIRE_MESSAGE(r.ok(), r.error().reason);
  for (const auto& [key, value] : server::recorded_settings(*r, r->sessions[0]))
    CHECK_MESSAGE(value.find("s3cr3t") == std::string::npos, key);
  CHECK(server::recorded_settings(*r, r->sessions[0]).at("session.roles.operator") == "token set");
  std::filesystem::remove(config_file());
}
