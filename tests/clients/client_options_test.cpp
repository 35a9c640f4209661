// flockxr-client's command line read into its options.
#include "client_options.hpp"

#include <doctest/doctest.h>

#include <string>
#include <vector>

using namespace flockxr;
using client::parse_command_line;

namespace {

client::CommandLine parse(std::vector<std::string> args) {
  args.insert(args.begin(), "flockxr-client");
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  return parse_command_line(static_cast<int>(argv.size()), argv.data());
}

}  // namespace

TEST_CASE("the defaults: a spectator of the session 'paper' on 127.0.0.1:8080 for 30 s") {
  const auto c = parse({});
  REQUIRE(c.options.has_value());
  const auto& o = *c.options;
  CHECK(o.host == "127.0.0.1");
  CHECK(o.port == 8080);
  CHECK(o.hello.session == "paper");
  CHECK(o.hello.role == session::Role::kSpectator);
  CHECK(o.hello.name == "flockxr-client");
  CHECK(o.hello.protocol_version == protocol::kProtocolVersion);
  CHECK(o.duration_s == 30.0);
  CHECK_FALSE(o.take_control);
  CHECK_FALSE(o.tls);
  CHECK_FALSE(o.reconnect);
}

TEST_CASE("a script implies taking control, and roles, tokens and drone actions are read") {
  const auto c = parse({"--role", "admin", "--token", "s3cret", "--session", "lab", "--script", "paper.yaml", "--metrics",
                        "m.csv", "--drone-action", "drone0:arm", "--drone-action", "drone1:hold", "--port", "9001"});
  REQUIRE(c.options.has_value());
  const auto& o = *c.options;
  CHECK(o.hello.role == session::Role::kAdmin);
  CHECK(o.role_name == "admin");
  CHECK(o.hello.token == "s3cret");
  CHECK(o.hello.session == "lab");
  CHECK(o.take_control);
  CHECK(o.port == 9001);
  REQUIRE(o.drone_actions.size() == 2);
  CHECK(o.drone_actions[0].drone_id == "drone0");
  CHECK(o.drone_actions[0].action == protocol::DroneActionKind::kArm);
  CHECK(o.drone_actions[1].drone_id == "drone1");
  CHECK(o.drone_actions[1].action == protocol::DroneActionKind::kHold);
}

TEST_CASE("what cannot run ends the program with its code") {
  CHECK(parse({"--metrics", "m.csv"}).exit_code == client::kExitUsage);  // no script
  CHECK(parse({"--drone-action", "drone0:fly"}).exit_code == client::kExitUsage);
  CHECK_FALSE(parse({"--drone-action", "drone0"}).options.has_value());
  const auto bad_role = parse({"--role", "pilot"});
  CHECK_FALSE(bad_role.options.has_value());
  CHECK(bad_role.exit_code != 0);
  CHECK_FALSE(parse({"--port", "0"}).options.has_value());
  const auto help = parse({"--help"});
  CHECK_FALSE(help.options.has_value());
  CHECK(help.exit_code == 0);
}

TEST_CASE("drone actions: DRONE:arm, disarm, offboard or hold") {
  CHECK(client::parse_drone_action("drone2:disarm")->action == protocol::DroneActionKind::kDisarm);
  CHECK(client::parse_drone_action("drone2:offboard")->action == protocol::DroneActionKind::kOffboard);
  CHECK(client::parse_drone_action("a:b:hold") == std::nullopt);
  CHECK_FALSE(client::parse_drone_action("drone2").has_value());
  CHECK_FALSE(client::parse_drone_action("drone2:").has_value());
}

TEST_CASE("the session joined: --session when given, else the script's scenario's name, else its file's stem") {
  sim::Scenario mine;
  mine.name = "mine";
  auto c = parse({"--script", "rooms/my-room.yaml"});
  REQUIRE(c.options);
  CHECK(client::session_to_join(*c.options, &mine) == "mine");
  sim::Scenario unnamed;
  CHECK(client::session_to_join(*c.options, &unnamed) == "my-room");
  c = parse({"--script", "rooms/my-room.yaml", "--session", "paper"});
  REQUIRE(c.options);
  CHECK(client::session_to_join(*c.options, &mine) == "paper");
  c = parse({"--session", "lab"});
  REQUIRE(c.options);
  CHECK(client::session_to_join(*c.options, nullptr) == "lab");
  c = parse({});
  REQUIRE(c.options);
  CHECK(client::session_to_join(*c.options, nullptr) == "paper");
}
