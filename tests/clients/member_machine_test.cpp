// The headless client's member as a state machine: what it sends and prints on each server
// frame and as time passes, without a socket.
#include "member_machine.hpp"

#include <doctest/doctest.h>

#include <chrono>
#include <string>
#include <variant>
#include <vector>

using namespace flockxr;
using client::MemberMachine;
using client::MemberPlan;
using client::Reaction;
using Eigen::Vector3d;
using namespace std::chrono_literals;

namespace {

MemberPlan operator_plan(bool take_control = true) {
  MemberPlan plan;
  plan.hello.session = "paper";
  plan.hello.role = session::Role::kOperator;
  plan.role_name = "operator";
  plan.take_control = take_control;
  return plan;
}

/// Follows the plan 1.5 m ahead from the first update (no delay); the goal 4 m along x.
sim::Scenario follow_plan_script() {
  sim::Scenario sc;
  sc.goal = Vector3d(4, 0, 1);
  sc.loop.goal_tolerance_m = 0.5;
  sc.operator_script.start_delay_s = 0.0;
  sc.operator_script.leash_m = 2.0;
  sim::OperatorStep follow;
  follow.kind = sim::OperatorStep::Kind::kFollowPlan;
  follow.lead_m = 1.5;
  follow.speed_mps = 1.0;
  sc.operator_script.steps = {follow};
  return sc;
}

protocol::Welcome welcome(std::uint64_t member) { return {"paper", session::Role::kOperator, member, 0.0}; }

protocol::ControlStatus held_by(std::uint64_t holder, std::uint64_t epoch, const std::string& name) {
  protocol::ControlStatus s;
  s.lease.holder = holder;
  s.lease.epoch = epoch;
  s.holder_name = name;
  return s;
}

protocol::TeamState team_at(double time_s, const Vector3d& barycentre) {
  protocol::TeamState t;
  t.time_s = time_s;
  t.barycenter = barycentre;
  return t;
}

template <class T>
const T& only(const Reaction& r) {
  REQUIRE(r.send.size() == 1);
  REQUIRE(std::holds_alternative<T>(r.send[0]));
  return std::get<T>(r.send[0]);
}

}  // namespace

TEST_CASE("on its welcome the member says it joined, asks for control, then for each drone action in order") {
  auto plan = operator_plan();
  plan.drone_actions = {{"drone0", protocol::DroneActionKind::kArm}, {"drone0", protocol::DroneActionKind::kOffboard}};
  MemberMachine m(plan, nullptr, MemberMachine::Clock::now());
  CHECK(m.hello().session == "paper");
  CHECK(m.hello().role == session::Role::kOperator);
  CHECK_FALSE(m.joined());

  const auto r = m.on_frame(welcome(7));
  CHECK(m.joined());
  CHECK(m.member_id() == 7);
  REQUIRE(r.lines.size() == 1);
  CHECK(r.lines[0] == "joined session 'paper' as operator (member 7)");
  REQUIRE(r.send.size() == 3);
  const auto& acquire = std::get<protocol::TakeControl>(r.send[0]);
  CHECK(acquire.action == protocol::ControlAction::kAcquire);
  CHECK(std::get<protocol::DroneAction>(r.send[1]).action == protocol::DroneActionKind::kArm);
  CHECK(std::get<protocol::DroneAction>(r.send[2]).action == protocol::DroneActionKind::kOffboard);
  CHECK(std::get<protocol::DroneAction>(r.send[2]).drone_id == "drone0");

  MemberMachine watcher(operator_plan(false), nullptr, MemberMachine::Clock::now());
  CHECK(watcher.on_frame(welcome(8)).send.empty());
}

TEST_CASE("control held by the member is kept alive every 0.5 s and released on leaving") {
  const auto t0 = MemberMachine::Clock::now();
  MemberMachine m(operator_plan(), nullptr, t0);
  m.on_frame(welcome(7));
  CHECK(m.on_time(t0 + 10ms).send.empty());  // not holding yet
  CHECK(m.on_leave().send.empty());

  const auto status = m.on_frame(held_by(7, 3, "ada"));
  CHECK(m.holding());
  CHECK(m.epoch() == 3);
  REQUIRE(status.lines.size() == 1);
  CHECK(status.lines[0] == "control: held by ada (epoch 3)");
  CHECK(m.on_frame(held_by(7, 3, "ada")).lines.empty());  // the 1 Hz repeat is not news

  const auto first = only<protocol::TakeControl>(m.on_time(t0 + 20ms));
  CHECK(first.action == protocol::ControlAction::kKeepAlive);
  CHECK(first.epoch == 3);
  CHECK(m.on_time(t0 + 500ms).send.empty());
  CHECK(only<protocol::TakeControl>(m.on_time(t0 + 520ms)).action == protocol::ControlAction::kKeepAlive);

  const auto release = only<protocol::TakeControl>(m.on_leave());
  CHECK(release.action == protocol::ControlAction::kRelease);
  CHECK(release.epoch == 3);

  // Someone else took it: no keep-alive, nothing to release.
  const auto other = m.on_frame(held_by(9, 4, "bob"));
  CHECK_FALSE(m.holding());
  CHECK(other.lines == std::vector<std::string>{"control: held by bob (epoch 4)"});
  CHECK(m.on_time(t0 + 2s).send.empty());
  CHECK(m.on_leave().send.empty());

  protocol::ControlStatus free;
  free.lease.epoch = 5;
  free.lease.takeover_requester = 7;
  CHECK(m.on_frame(free).lines == std::vector<std::string>{"control: free (epoch 5), takeover requested"});
}

TEST_CASE("a status line each second unless quiet, and control lines only when not quiet") {
  const auto t0 = MemberMachine::Clock::now();
  MemberMachine m(operator_plan(false), nullptr, t0);
  m.on_frame(welcome(7));
  m.on_frame(team_at(1.0, Vector3d(1.25, -0.5, 1)));
  m.on_frame(protocol::PlanPath{1, 1.0, {Vector3d(0, 0, 1), Vector3d(1, 0, 1)}, "ok"});
  m.on_frame(protocol::OccupancySnapshot{1, 0.2, {{1, 1, 1}, {2, 2, 2}, {3, 3, 3}}});
  m.on_frame(protocol::OccupancyDelta{1, 2, 0.2, {{4, 4, 4}}, {{1, 1, 1}, {2, 2, 2}}});
  CHECK(m.counts().voxels == 2);
  const auto r = m.on_time(t0 + 1500ms);
  CHECK(r.lines == std::vector<std::string>{"t=  1.5 s  barycentre (1.25, -0.50, 1.00)  map 2 voxels  plan 2 points"});
  CHECK(m.on_time(t0 + 2s).lines.empty());
  CHECK(m.on_time(t0 + 2500ms).lines.size() == 1);

  auto quiet_plan = operator_plan(false);
  quiet_plan.quiet = true;
  MemberMachine quiet(quiet_plan, nullptr, t0);
  CHECK(quiet.on_frame(welcome(7)).lines.size() == 1);  // the join is always said
  CHECK(quiet.on_frame(held_by(7, 1, "ada")).lines.empty());
  CHECK(quiet.on_time(t0 + 5s).lines.empty());
  CHECK(quiet.on_frame(protocol::DroneReport{"drone1", 2.0, "PX4 armed"}).lines ==
        std::vector<std::string>{"drone report: drone1: PX4 armed"});
}

TEST_CASE("holding control, the script drives the marker along the plan on each team state until the goal") {
  const auto sc = follow_plan_script();
  MemberMachine m(operator_plan(), &sc, MemberMachine::Clock::now());
  m.on_frame(welcome(7));
  // Before holding control the script does not play.
  m.on_frame(team_at(0.0, Vector3d(0, 0, 1)));
  CHECK_FALSE(m.marker_moved());
  m.on_frame(held_by(7, 2, "ada"));
  std::vector<Vector3d> line;
  for (int i = 0; i <= 50; ++i) line.emplace_back(0.1 * i, 0, 1);
  m.on_frame(protocol::PlanPath{1, 0.0, line, "ok"});

  // The first update puts the marker on the barycentre; then it moves 1 m/s toward the plan's
  // point 1.5 m ahead: 0.1 m per 0.1 s of team time.
  auto r = m.on_frame(team_at(0.1, Vector3d(0, 0, 1)));
  CHECK(m.marker_moved());
  const auto target = only<protocol::UserTarget>(r);
  CHECK(target.epoch == 2);
  CHECK(m.marker().x() == doctest::Approx(0.1).epsilon(1e-9));
  CHECK(target.position.isApprox(m.marker()));
  r = m.on_frame(team_at(0.2, Vector3d(0, 0, 1)));
  CHECK(m.marker().x() == doctest::Approx(0.2).epsilon(1e-9));
  CHECK(only<protocol::UserTarget>(r).velocity.x() == doctest::Approx(1.0));
  CHECK_FALSE(m.reached_goal());

  m.on_frame(team_at(0.3, Vector3d(3.6, 0, 1)));
  CHECK(m.reached_goal());  // within 0.5 m of the goal

  // A frame that is not a team state leaves the marker where it was.
  m.on_frame(protocol::Pong{1, 0.0, 0.0});
  CHECK_FALSE(m.marker_moved());
}

TEST_CASE("a scenario without an operator script is flown by the operator model, along the plan to its goal") {
  sim::Scenario sc;
  sc.goal = Vector3d(4, 0, 1);
  sim::DroneSpawn drone;
  drone.position = Vector3d(0, 0, 1);
  sc.drones = {drone};
  sc.operator_script.start_delay_s = 0.0;
  MemberMachine m(operator_plan(), &sc, MemberMachine::Clock::now());
  m.on_frame(welcome(7));
  m.on_frame(held_by(7, 2, "ada"));
  std::vector<Vector3d> line;
  for (int i = 0; i <= 50; ++i) line.emplace_back(0.1 * i, 0, 1);
  m.on_frame(protocol::PlanPath{1, 0.0, line, "ok"});
  // The model's first update puts the marker on the team, then its hand (0.4 m/s) follows the
  // plan: it moves along x, toward the goal.
  double x = 0.0;
  for (int k = 1; k <= 20; ++k) {
    const auto r = m.on_frame(team_at(0.1 * k, Vector3d(0, 0, 1)));
    CHECK(m.marker_moved());
    CHECK(only<protocol::UserTarget>(r).position.isApprox(m.marker()));
    CHECK(m.marker().x() >= x);
    x = m.marker().x();
  }
  CHECK(x > 0.5);
  CHECK(std::abs(m.marker().y()) < 1e-6);
  CHECK_FALSE(m.reached_goal());
  m.on_frame(team_at(2.1, Vector3d(3.7, 0, 1)));
  CHECK(m.reached_goal());
}

TEST_CASE("an Unauthorized or VersionMismatch error before the welcome is a refusal, but not after it or with another code") {
  const auto t0 = MemberMachine::Clock::now();
  MemberMachine refused(operator_plan(), nullptr, t0);
  const auto r = refused.on_frame(protocol::ProtocolError{protocol::ErrorCode::kUnauthorized, "no session named 'nope'"});
  CHECK(r.lines == std::vector<std::string>{"error Unauthorized: no session named 'nope'"});
  REQUIRE(refused.refusal().has_value());
  CHECK(refused.refusal()->reason == "no session named 'nope'");
  CHECK(refused.counts().errors == 1);
  CHECK(refused.summary(0, false) ==
        "summary: 1 frames (0 failed verification), 0 team states, 1 errors, 0 reconnections, map 0 voxels, refused by the "
        "server");

  MemberMachine version(operator_plan(), nullptr, t0);
  version.on_frame(protocol::ProtocolError{protocol::ErrorCode::kVersionMismatch, "protocol version 1 is not the server's 2"});
  CHECK(version.refusal().has_value());

  MemberMachine limited(operator_plan(), nullptr, t0);
  limited.on_frame(protocol::ProtocolError{protocol::ErrorCode::kRateLimited, "slow down"});
  CHECK_FALSE(limited.refusal().has_value());

  // A spectator asking for control is refused that, not its join: it stays.
  MemberMachine joined(operator_plan(), nullptr, t0);
  joined.on_frame(welcome(3));
  const auto later =
      joined.on_frame(protocol::ProtocolError{protocol::ErrorCode::kUnauthorized, "spectators cannot take control"});
  CHECK(later.lines == std::vector<std::string>{"error Unauthorized: spectators cannot take control"});
  CHECK_FALSE(joined.refusal().has_value());

  // After the connection dropped the member joins anew: the next hello may be refused.
  joined.on_frame(held_by(3, 1, "ada"));
  joined.on_connection_lost();
  CHECK_FALSE(joined.holding());
  CHECK_FALSE(joined.joined());
  joined.on_frame(protocol::ProtocolError{protocol::ErrorCode::kUnauthorized, "wrong token for operator"});
  CHECK(joined.refusal().has_value());
}

TEST_CASE("the summary counts frames, failed ones and team states, and says how the run ended") {
  MemberMachine m(operator_plan(false), nullptr, MemberMachine::Clock::now());
  m.on_frame(welcome(1));
  m.on_bad_frame();
  m.on_frame(team_at(0.0, Vector3d::Zero()));
  m.on_frame(team_at(0.1, Vector3d::Zero()));
  CHECK(m.summary(2, true) ==
        "summary: 4 frames (1 failed verification), 2 team states, 0 errors, 2 reconnections, map 0 voxels, the server closed "
        "the connection");
  CHECK(m.summary(0, false).ends_with(", time is up"));
}

TEST_CASE("the plan's point ahead: from the point nearest the team, the first at the lead distance, else the end") {
  const std::vector<Vector3d> plan{Vector3d(0, 0, 1), Vector3d(1, 0, 1), Vector3d(2, 0, 1), Vector3d(3, 0, 1), Vector3d(3, 1, 1)};
  CHECK_FALSE(client::plan_point({}, Vector3d::Zero(), 1.0).has_value());
  CHECK(*client::plan_point(plan, Vector3d(0.9, 0.4, 1), 1.5) == Vector3d(3, 0, 1));  // nearest (1,0,1): 2 m is the first >= 1.5
  CHECK(*client::plan_point(plan, Vector3d(2.1, 0, 1), 1.0) == Vector3d(3, 0, 1));
  CHECK(*client::plan_point(plan, Vector3d(2.9, 0, 1), 1.2) == Vector3d(3, 1, 1));  // none 1.2 m on: the end
  CHECK(*client::plan_point(plan, Vector3d(-5, 0, 1), 0.0) == Vector3d(0, 0, 1));
}
