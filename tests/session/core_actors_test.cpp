// Actor-level tests of the map and team actors on CAF's deterministic test coordinator:
// timers fire only when the test triggers them.
#define CAF_SUITE core_actors
#include "common/message_types.hpp"
#include "map/map_actor.hpp"
#include "planner/planner_actor.hpp"
#include "team/team_actor.hpp"

#include <caf/test/unit_test_impl.hpp>
#define FAIL(msg) CAF_FAIL(msg)
#include <caf/test/dsl.hpp>

#include "flockxr_generated.h"
#include "support/frames.hpp"

#include <cmath>
#include <limits>
#include <memory>
#include <vector>

using namespace flockxr;
using namespace flockxr::actors;
namespace fb = flockxr::wire;

namespace {

struct Frames {
  std::vector<protocol::Frame> all;
  std::vector<const fb::Envelope*> of(fb::Message type) const { return test::envelopes_of(all, type); }
};

frame_sink_actor::behavior_type frame_sink(std::shared_ptr<Frames> frames) {
  return {[=](broadcast_atom, const WireFrame& f) { frames->all.push_back(f.bytes); }};
}

/// A planner that answers every request with "no plan" (the team keeps its reference).
planner_actor::behavior_type no_planner() {
  return {[](plan_atom, const planner::PlanRequest&) -> Plan { return std::make_shared<planner::PlanResult>(); }};
}

/// A drone that keeps the commands the team sends it.
drone_actor::behavior_type command_recorder(std::shared_ptr<std::vector<sim::DroneCommand>> commands) {
  return {[=](command_atom, const sim::DroneCommand& c) { commands->push_back(c); }};
}

struct fixture : test_coordinator_fixture<ActorSystemConfig> {
  std::shared_ptr<Frames> frames = std::make_shared<Frames>();
  frame_sink_actor sink = sys.spawn(frame_sink, frames);
};

Cloud wall_cloud() {
  auto points = std::make_shared<std::vector<Eigen::Vector3f>>();
  for (float y = -1.0f; y <= 1.0f; y += 0.1f)
    for (float z = -0.5f; z <= 0.5f; z += 0.1f) points->emplace_back(2.0f, y, z);
  return points;
}

}  // namespace

CAF_TEST_FIXTURE_SCOPE(core_actor_tests, fixture)

CAF_TEST(the map publishes a delta of what changed once per period to its subscribers) {
  auto map = spawn_map(sys, MapActorConfig{{}, 0.2});
  sched.run();
  self->send(map, subscribe_atom::value, sink);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translate(Eigen::Vector3d(0.1, 0.1, 1.1));
  self->send(map, cloud_atom::value, wall_cloud(), T);
  sched.run();
  CAF_CHECK(frames->all.empty());  // nothing before the period
  sched.trigger_timeout();
  sched.run();
  const auto deltas = frames->of(fb::Message::OccupancyDelta);
  CAF_REQUIRE_EQUAL(deltas.size(), 1u);
  CAF_CHECK_GREATER(deltas[0]->message_as_OccupancyDelta()->added()->size(), 10u);
  CAF_CHECK_EQUAL(deltas[0]->message_as_OccupancyDelta()->from_version(), 0u);
  // No change, no frame.
  sched.trigger_timeout();
  sched.run();
  CAF_CHECK_EQUAL(frames->of(fb::Message::OccupancyDelta).size(), 1u);
  anon_send_exit(map, caf::exit_reason::user_shutdown);
  sched.run();
}

CAF_TEST(a snapshot between publications publishes first so that the next delta starts at its version) {
  auto map = spawn_map(sys, MapActorConfig{{}, 0.2});
  sched.run();
  self->send(map, subscribe_atom::value, sink);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translate(Eigen::Vector3d(0.1, 0.1, 1.1));
  self->send(map, cloud_atom::value, wall_cloud(), T);
  sched.run();
  sched.trigger_timeout();
  sched.run();
  const auto first = frames->of(fb::Message::OccupancyDelta);
  CAF_REQUIRE_EQUAL(first.size(), 1u);
  // A second cloud, and a snapshot asked for before the next period.
  T.translate(Eigen::Vector3d(0.0, 2.0, 0.0));
  self->send(map, cloud_atom::value, wall_cloud(), T);
  self->send(map, snapshot_atom::value);
  sched.run();
  std::uint64_t snapshot_version = 0;
  self->receive([&](const WireFrame& f) {
    snapshot_version = fb::GetEnvelope(f.bytes->data())->message_as_OccupancySnapshot()->version();
  });
  const auto deltas = frames->of(fb::Message::OccupancyDelta);
  CAF_REQUIRE_EQUAL(deltas.size(), 2u);
  CAF_CHECK_EQUAL(deltas[1]->message_as_OccupancyDelta()->from_version(), first[0]->message_as_OccupancyDelta()->to_version());
  CAF_CHECK_EQUAL(deltas[1]->message_as_OccupancyDelta()->to_version(), snapshot_version);
  // A third cloud: its delta starts at the snapshot's version.
  T.translate(Eigen::Vector3d(0.0, 2.0, 0.0));
  self->send(map, cloud_atom::value, wall_cloud(), T);
  sched.run();
  sched.trigger_timeout();
  sched.run();
  const auto after = frames->of(fb::Message::OccupancyDelta);
  CAF_REQUIRE_EQUAL(after.size(), 3u);
  CAF_CHECK_EQUAL(after[2]->message_as_OccupancyDelta()->from_version(), snapshot_version);
  anon_send_exit(map, caf::exit_reason::user_shutdown);
  sched.run();
}

CAF_TEST(the team steps as soon as every drone reported and turns a user_target into a pull and commands) {
  auto planner = sys.spawn(no_planner);
  auto map = spawn_map(sys, MapActorConfig{{}, 0.2});
  TeamActorConfig config;
  config.drones = 2;
  auto team = spawn_team(sys, config, planner, map);
  sched.run();
  self->send(team, subscribe_atom::value, sink);
  sim::DroneState a, b;
  a.p = Eigen::Vector3d(0.75, 0, 1);
  b.p = Eigen::Vector3d(-0.75, 0, 1);
  self->send(team, marker_atom::value, team::Marker{Eigen::Vector3d(0, 2, 1), Eigen::Vector3d::Zero()});
  self->send(team, odom_atom::value, std::size_t{0}, a, 0.0);
  CAF_CHECK(frames->of(fb::Message::TeamState).empty());
  self->send(team, odom_atom::value, std::size_t{1}, b, 0.0);
  sched.run();
  // Every drone has reported: the team stepped at once, without waiting for its timer.
  const auto states = frames->of(fb::Message::TeamState);
  CAF_REQUIRE(!states.empty());
  const auto* t = states.back()->message_as_TeamState();
  CAF_CHECK_GREATER(t->user_force()->y(), 1.0);  // toward the marker at +y
  CAF_CHECK_EQUAL(t->drones()->size(), 2u);
  CAF_CHECK_EQUAL(t->commanded()->size(), 2u);
  // The commands went to the drones' senders (here, the test's actor).
  std::size_t commands = 0;
  while (self->mailbox().size() > 0) {
    self->receive([&](command_atom, const sim::DroneCommand&) { ++commands; }, [](caf::message&) {});
  }
  CAF_CHECK_GREATER_OR_EQUAL(commands, 2u);
  for (const auto& a_ : {team.address(), map.address(), planner.address()}) anon_send_exit(a_, caf::exit_reason::user_shutdown);
  sched.run();
}

CAF_TEST(a drone its link reports lost leaves the team at once and is shown lost while the others are commanded) {
  auto planner = sys.spawn(no_planner);
  auto map = spawn_map(sys, MapActorConfig{{}, 0.2});
  TeamActorConfig config;
  config.drones = 3;
  config.drone_ids = {"a", "b", "c"};
  auto team = spawn_team(sys, config, planner, map);
  sched.run();
  self->send(team, subscribe_atom::value, sink);
  sim::DroneState d;
  for (std::size_t i = 0; i < 3; ++i) {
    d.p = Eigen::Vector3d(i == 1 ? 5.0 : static_cast<double>(i), 0, 1);
    self->send(team, odom_atom::value, i, d, 0.0);
  }
  sched.run();
  CAF_REQUIRE(!frames->of(fb::Message::TeamState).empty());
  self->send(team, lost_atom::value, std::size_t{1});
  for (const std::size_t i : {std::size_t{0}, std::size_t{2}}) {
    d.p = Eigen::Vector3d(static_cast<double>(i), 0, 1);
    self->send(team, odom_atom::value, i, d, 0.0);
  }
  sched.run();
  sched.trigger_timeouts();  // the test clock stands still: the fallback timer runs the round
  sched.run();
  const auto states = frames->of(fb::Message::TeamState);
  const auto* t = states.back()->message_as_TeamState();
  CAF_REQUIRE_EQUAL(t->drones()->size(), 3u);
  CAF_CHECK(t->drones()->Get(1)->lost());
  CAF_CHECK(!t->drones()->Get(0)->lost());
  CAF_CHECK_EQUAL(t->commanded()->size(), 2u);
  CAF_CHECK_EQUAL(t->barycenter()->x(), 1.0);  // (0 + 2) / 2: the lost drone's last position is out
  for (const auto& a : {team.address(), map.address(), planner.address()}) anon_send_exit(a, caf::exit_reason::user_shutdown);
  sched.run();
}

CAF_TEST(the planner asks the map for its window and answers with a plan around the wall) {
  auto map = spawn_map(sys, MapActorConfig{{}, 0.2});
  planner::PlannerConfig config;
  config.z_min_m = 0.8;  // the band the one cloud observed
  config.z_max_m = 1.4;
  auto planner = spawn_planner(sys, config, map);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translate(Eigen::Vector3d(0.1, 0.1, 1.1));
  self->send(map, cloud_atom::value, wall_cloud(), T);
  sched.run();
  planner::PlanRequest request;
  request.start.p = Eigen::Vector3d(0.1, 0.1, 1.1);
  request.final_goal = Eigen::Vector3d(4.0, 0.1, 1.1);
  self->send(planner, plan_atom::value, request);
  sched.run();
  Plan plan;
  self->receive([&](const Plan& p) { plan = p; },
                caf::after(std::chrono::seconds(0)) >> [] { CAF_FAIL("the planner did not answer"); });
  CAF_REQUIRE(plan != nullptr);
  CAF_CHECK(plan->has_trajectory());
  double widest = 0.0;
  for (const auto& s : plan->trajectory.sample(0.05)) widest = std::max(widest, std::abs(s.p.y() - 0.1));
  CAF_CHECK_GREATER(widest, 1.0);  // round the 2 m wide wall at x = 2.1
  // A request with a non-finite start is answered with the reason, without asking the map.
  request.start.p.x() = std::numeric_limits<double>::quiet_NaN();
  self->send(planner, plan_atom::value, request);
  sched.run();
  self->receive([&](const Plan& p) { CAF_CHECK(!p->reason.empty()); },
                caf::after(std::chrono::seconds(0)) >> [] { CAF_FAIL("no answer to a bad request"); });
  for (const auto& a : {planner.address(), map.address()}) anon_send_exit(a, caf::exit_reason::user_shutdown);
  sched.run();
}

CAF_TEST(released control holds the team where it is: the migration point comes to rest and the commands stop) {
  auto planner = sys.spawn(no_planner);
  auto map = spawn_map(sys, MapActorConfig{{}, 0.2});
  TeamActorConfig config;
  config.drones = 2;
  auto team = spawn_team(sys, config, planner, map);
  sched.run();
  self->send(team, subscribe_atom::value, sink);
  std::vector<sim::DroneState> drones(2);
  drones[0].p = Eigen::Vector3d(0.75, 0, 1);
  drones[1].p = Eigen::Vector3d(-0.75, 0, 1);
  // One round: the drones report, the fallback timer runs the round (the test clock stands
  // still), the drones follow their commands exactly (they arrive in slot order).
  auto round = [&] {
    for (std::size_t i = 0; i < drones.size(); ++i) self->send(team, odom_atom::value, i, drones[i], 0.0);
    sched.run();
    sched.trigger_timeouts();
    sched.run();
    std::size_t slot = 0;
    while (self->mailbox().size() > 0)
      self->receive(
          [&](command_atom, const sim::DroneCommand& c) {
            drones[slot % drones.size()].p = c.p;
            drones[slot % drones.size()].v = c.v;
            ++slot;
          },
          [](caf::message&) {});
  };
  auto migration_point = [&] {
    const auto* m = frames->of(fb::Message::TeamState).back()->message_as_TeamState()->migration_point();
    return Eigen::Vector3d(m->x(), m->y(), m->z());
  };
  // GIVEN an operator dragging the marker 1.5 m ahead of the team toward +y for 300 rounds
  for (int k = 0; k < 300; ++k) {
    const Eigen::Vector3d p_bar = 0.5 * (drones[0].p + drones[1].p);
    self->send(team, marker_atom::value, team::Marker{p_bar + Eigen::Vector3d(0, 1.5, 0), Eigen::Vector3d::Zero()});
    round();
  }
  const Eigen::Vector3d pulled = migration_point();
  CAF_REQUIRE_GREATER(pulled.y(), 0.3);
  // WHEN the lease is freed (the session tells the team to hold)
  self->send(team, hold_atom::value);
  for (int k = 0; k < 600; ++k) round();
  // THEN the migration point came to rest within its braking distance of where it was let go
  // (v^2 / 2a <= 0.5 m at the default 1 m/s and 1 m/s^2) and never sprang back ...
  const Eigen::Vector3d rested = migration_point();
  CAF_CHECK_GREATER_OR_EQUAL(rested.y(), pulled.y());
  CAF_CHECK_LESS(rested.y() - pulled.y(), 0.5 + 1e-6);
  // ... and nothing moves any more
  const auto before = drones;
  for (int k = 0; k < 50; ++k) round();
  CAF_CHECK_LESS((migration_point() - rested).norm(), 1e-9);
  for (std::size_t i = 0; i < drones.size(); ++i) CAF_CHECK_LESS((drones[i].p - before[i].p).norm(), 0.02);
  for (const auto& a_ : {team.address(), map.address(), planner.address()}) anon_send_exit(a_, caf::exit_reason::user_shutdown);
  sched.run();
}

CAF_TEST(the odometry of a drone reaches the team and the command of the round goes back to that drone) {
  auto planner = sys.spawn(no_planner);
  auto map = spawn_map(sys, MapActorConfig{{}, 0.2});
  TeamActorConfig config;
  config.drones = 1;
  auto team = spawn_team(sys, config, planner, map);
  auto commands = std::make_shared<std::vector<sim::DroneCommand>>();
  drone_actor drone = sys.spawn(command_recorder, commands);
  sched.run();
  sim::DroneState state;
  state.p = Eigen::Vector3d(0.5, 0, 1);
  caf::send_as(drone, team, odom_atom::value, std::size_t{0}, state, 0.0);
  expect((odom_atom, std::size_t, sim::DroneState, double), from(drone).to(team).with(odom_atom::value, std::size_t{0}, _, 0.0));
  expect((command_atom, sim::DroneCommand), from(team).to(drone).with(command_atom::value, _));
  CAF_REQUIRE_EQUAL(commands->size(), 1u);
  CAF_CHECK(commands->front().p.allFinite());
  CAF_CHECK(!commands->front().yaw_rad.has_value());  // the team law gives no heading
  for (const auto& a : {team.address(), map.address(), planner.address(), drone.address()})
    anon_send_exit(a, caf::exit_reason::user_shutdown);
  sched.run();
}

CAF_TEST(a plan request of the team goes to the planner which asks the map for its window and answers the team) {
  auto map = spawn_map(sys, MapActorConfig{{}, 0.2});
  auto planner = spawn_planner(sys, planner::PlannerConfig{}, map);
  TeamActorConfig config;
  config.drones = 1;
  auto team = spawn_team(sys, config, planner, map);
  auto commands = std::make_shared<std::vector<sim::DroneCommand>>();
  drone_actor drone = sys.spawn(command_recorder, commands);
  sched.run();
  self->send(team, subscribe_atom::value, sink);
  self->send(team, goal_atom::value, Eigen::Vector3d(4, 0, 1));
  sched.run();
  sim::DroneState state;
  state.p = Eigen::Vector3d(0, 0, 1);
  caf::send_as(drone, team, odom_atom::value, std::size_t{0}, state, 0.0);
  expect((odom_atom, std::size_t, sim::DroneState, double), from(drone).to(team).with(odom_atom::value, std::size_t{0}, _, 0.0));
  expect((plan_atom, planner::PlanRequest), from(team).to(planner).with(plan_atom::value, _));
  allow((voxels_atom, Eigen::Vector3d, double), from(team).to(map).with(voxels_atom::value, _, _));
  expect((window_atom, Eigen::Vector3d, Eigen::Vector3d, bool), from(planner).to(map).with(window_atom::value, _, _, _));
  expect((Field), from(map).to(planner).with(_));
  allow((Voxels), from(map).to(team).with(_));  // the answer to the round's neighbourhood query
  expect((Plan), from(planner).to(team).with(_));
  sched.run();
  // The plan reached the team: it published it to its subscriber.
  CAF_CHECK_EQUAL(frames->of(fb::Message::PlanPath).size(), 1u);
  for (const auto& a : {team.address(), map.address(), planner.address(), drone.address()})
    anon_send_exit(a, caf::exit_reason::user_shutdown);
  sched.run();
}

CAF_TEST_FIXTURE_SCOPE_END()
