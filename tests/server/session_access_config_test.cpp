// The per-session keys of the server configuration: tokens, open roles, the takeover timeout,
// and the start banner that says which roles anyone may join.
#include "config/server_config.hpp"
#include "session/core/admission.hpp"

#include <doctest/doctest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

using namespace flockxr;

namespace {

/// Loads `text` as a configuration, with PAPER standing for the shipped scenario's path.
flockxr::Result<server::ServerConfig> load(std::string text) {
  const std::string paper = FLOCKXR_SOURCE_DIR "/deploy/scenarios/paper.yaml";
  for (auto at = text.find("PAPER"); at != std::string::npos; at = text.find("PAPER")) text.replace(at, 5, paper);
  // One file per process: ctest runs each test case as a process of its own, in parallel.
  const auto path = std::filesystem::temp_directory_path() /
                    ("flockxr_session_access_config_test_" + std::to_string(::getpid()) + ".yaml");
  std::ofstream(path) << text;
  auto r = server::load_server_config(path.string());
  std::filesystem::remove(path);
  return r;
}

session::RoleAccess access_of(const server::ServerConfig& c, std::size_t i = 0) {
  return {c.sessions[i].session.tokens, c.sessions[i].session.open_roles};
}

}  // namespace

TEST_CASE("an operator token from the environment closes the admin role left empty (issue 11)") {
  setenv("FLOCKXR_LAB_OPERATOR_TOKEN", "from-env", 1);
  const auto r = load("sessions: [{name: lab, scenario: PAPER, tokens: {admin: \"\"}}]\n");
  unsetenv("FLOCKXR_LAB_OPERATOR_TOKEN");
  REQUIRE_MESSAGE(r.ok(), r.error().reason);
  const auto access = access_of(*r);
  CHECK_FALSE(session::admit_join(access, session::Role::kAdmin, "").ok());
  CHECK_FALSE(session::admit_join(access, session::Role::kSpectator, "").ok());
  CHECK(session::admit_join(access, session::Role::kOperator, "from-env").ok());
  CHECK(server::describe_access(*r) == std::vector<std::string>{"session 'lab': every role asks its token"});
}

TEST_CASE("a session lists the roles it leaves open and an unknown role is refused with the key") {
  auto r = load("sessions: [{name: lab, scenario: PAPER, tokens: {operator: op, admin: root}, open: [spectator]}]\n");
  REQUIRE_MESSAGE(r.ok(), r.error().reason);
  CHECK(r->sessions[0].session.open_roles == std::set<session::Role>{session::Role::kSpectator});
  CHECK(session::admit_join(access_of(*r), session::Role::kSpectator, "").ok());
  CHECK(server::describe_access(*r) ==
        std::vector<std::string>{"session 'lab': open to anyone as spectator (listed open); the other roles ask their token"});

  r = load("sessions: [{name: lab, scenario: PAPER, open: [pilot]}]\n");
  CHECK(r.error().reason.find("sessions[0].open[0]: 'pilot' is not a role (spectator, operator, admin)") != std::string::npos);
  r = load("sessions: [{name: lab, scenario: PAPER, open: spectator}]\n");
  CHECK(r.error().reason.find("sessions[0].open: expected a list of roles") != std::string::npos);
}

TEST_CASE("without any token every role of the session is open and the banner says so") {
  const auto r = load("sessions: [{name: a, scenario: PAPER}, {name: b, scenario: PAPER, tokens: {admin: root}}]\n");
  REQUIRE_MESSAGE(r.ok(), r.error().reason);
  CHECK(server::describe_access(*r) ==
        std::vector<std::string>{"session 'a': open to anyone as spectator, operator, admin (no token set)",
                                 "session 'b': every role asks its token"});
}

TEST_CASE("the takeover timeout comes from the lease section, 10 s by default") {
  auto r = load("sessions: [{name: a, scenario: PAPER}]\n");
  REQUIRE_MESSAGE(r.ok(), r.error().reason);
  CHECK(r->sessions[0].session.takeover_timeout_s == 10.0);
  r = load("lease: {takeover_timeout_s: 4.5}\nsessions: [{name: a, scenario: PAPER}]\n");
  REQUIRE_MESSAGE(r.ok(), r.error().reason);
  CHECK(r->sessions[0].session.takeover_timeout_s == 4.5);
  r = load("lease: {takeover_timeout_s: 0}\nsessions: [{name: a, scenario: PAPER}]\n");
  CHECK(r.error().reason.find("lease.takeover_timeout_s: must be > 0") != std::string::npos);
}

TEST_CASE("the default configuration closes the roles without a token once one is set") {
  const std::string paper = FLOCKXR_SOURCE_DIR "/deploy/scenarios/paper.yaml";
  auto r = server::default_server_config(paper);
  REQUIRE(r.ok());
  CHECK(session::open_roles(access_of(*r)).size() == 3);
  setenv("FLOCKXR_PAPER_OPERATOR_TOKEN", "op", 1);
  r = server::default_server_config(paper);
  unsetenv("FLOCKXR_PAPER_OPERATOR_TOKEN");
  REQUIRE(r.ok());
  CHECK(session::open_roles(access_of(*r)).empty());
  CHECK_FALSE(session::admit_join(access_of(*r), session::Role::kAdmin, "").ok());
}

TEST_CASE("without a configuration the one session is named after its scenario, else after the file") {
  const std::string scenarios = FLOCKXR_SOURCE_DIR "/deploy/scenarios/";
  auto r = server::default_server_config(scenarios + "paper.yaml");
  REQUIRE_MESSAGE(r.ok(), r.error().reason);
  CHECK(r->sessions[0].session.name == "paper");
  r = server::default_server_config(scenarios + "room.yaml");
  REQUIRE_MESSAGE(r.ok(), r.error().reason);
  CHECK(r->sessions[0].session.name == "room");
  const std::string path = "/tmp/flockxr_unnamed_" + std::to_string(::getpid()) + ".yaml";
  {
    std::ofstream out(path);
    out << "goal: [1, 0, 1]\ndrones: [{position: [0, 0, 1]}]\n";
  }
  setenv(("FLOCKXR_FLOCKXR_UNNAMED_" + std::to_string(::getpid()) + "_OPERATOR_TOKEN").c_str(), "op", 1);
  r = server::default_server_config(path);
  unsetenv(("FLOCKXR_FLOCKXR_UNNAMED_" + std::to_string(::getpid()) + "_OPERATOR_TOKEN").c_str());
  std::remove(path.c_str());
  REQUIRE_MESSAGE(r.ok(), r.error().reason);
  CHECK(r->sessions[0].session.name == "flockxr_unnamed_" + std::to_string(::getpid()));
  // The session's tokens come from the environment under its own name.
  CHECK(r->sessions[0].session.tokens.count(session::Role::kOperator) == 1);
}
