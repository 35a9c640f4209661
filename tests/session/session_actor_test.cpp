// Actor-level tests of the session on CAF's deterministic test coordinator.
#define CAF_SUITE session_actor
#include "common/message_types.hpp"
#include "session/session_actor.hpp"

#include "protocol/codec.hpp"
#include "session/core/display_name.hpp"

#include <caf/test/unit_test_impl.hpp>
#define FAIL(msg) CAF_FAIL(msg)
#include <caf/test/dsl.hpp>

#include "flockxr_generated.h"
#include "support/frames.hpp"

#include <map>
#include <memory>
#include <vector>

using namespace flockxr;
using namespace flockxr::actors;
namespace fb = flockxr::wire;

namespace {

/// What a member (or the team) received.
struct Inbox {
  std::vector<protocol::Frame> frames;
  std::vector<std::optional<team::Marker>> markers;
  std::vector<Eigen::Vector3d> goals;

  std::vector<const fb::Envelope*> of(fb::Message type) const { return test::envelopes_of(frames, type); }
};

/// A member: keeps every frame the session sends it.
member_actor::behavior_type recorder(std::shared_ptr<Inbox> inbox) {
  return {[=](deliver_atom, const WireFrame& f) { inbox->frames.push_back(f.bytes); }};
}

/// The team: keeps every marker (none: hold) and goal the session sends it.
team_actor::behavior_type team_recorder(std::shared_ptr<Inbox> inbox) {
  return {
      [=](marker_atom, const team::Marker& m) { inbox->markers.emplace_back(m); },
      [=](hold_atom) { inbox->markers.emplace_back(std::nullopt); },
      [=](goal_atom, const Eigen::Vector3d& g) { inbox->goals.push_back(g); },
      [](odom_atom, std::size_t, const sim::DroneState&, double) {},
      [](lost_atom, std::size_t) {},
      [](subscribe_atom, const frame_sink_actor&) {},
  };
}

/// A map that answers every snapshot request with `snapshot` and nothing else.
map_actor::behavior_type snapshot_map(protocol::Frame snapshot) {
  return {
      [](cloud_atom, const Cloud&, const Eigen::Isometry3d&) {},
      [](window_atom, const Eigen::Vector3d&, const Eigen::Vector3d&, bool) { return Field{}; },
      [](voxels_atom, const Eigen::Vector3d&, double) { return Voxels{}; },
      [](subscribe_atom, const frame_sink_actor&) {},
      [=](snapshot_atom) { return WireFrame{snapshot}; },
  };
}

struct fixture : test_coordinator_fixture<ActorSystemConfig> {
  std::shared_ptr<Inbox> team_inbox = std::make_shared<Inbox>();
  team_actor team = sys.spawn(team_recorder, team_inbox);
  live_session_actor session;

  /// Delivers every message and fires the timers due now; never moves the clock (the tests
  /// do, with advance_time), unlike the fixture's run(), which fires every timer at once.
  void run() {
    for (;;) {
      sched.run();
      if (advance_time(caf::timespan{0}) == 0 && !sched.has_job()) return;
    }
  }

  /// Moves the clock by `d` and delivers what falls due.
  void wait(caf::timespan d) {
    advance_time(d);
    run();
  }

  fixture() {
    SessionConfig config;
    config.name = "lab";
    config.tokens[session::Role::kOperator] = "op-secret";
    config.tokens[session::Role::kAdmin] = "admin-secret";
    config.open_roles = {session::Role::kSpectator};
    config.status_period_s = 0.0;  // ticks are sent by the test
    config.geofence = std::make_pair(Eigen::Vector3d(-5, -5, 0), Eigen::Vector3d(10, 5, 3));
    session = spawn_session(sys, config, team, map_actor{});
    run();
  }

  struct Joined {
    member_actor handle;
    std::shared_ptr<Inbox> inbox;
    session::MemberId id = 0;
    std::optional<JoinRefused> refusal;  ///< why the session refused the join
  };

  Joined join(session::Role role, const std::string& token, const std::string& name = "") {
    Joined m;
    m.inbox = std::make_shared<Inbox>();
    m.handle = sys.spawn(recorder, m.inbox);
    protocol::Hello hello;
    hello.session = "lab";
    hello.role = role;
    hello.token = token;
    hello.name = name;
    self->send(session, join_atom::value, m.handle, hello);
    run();
    self->receive([&](session::MemberId id) { m.id = id; },
                  [&](caf::error& e) {
                    m.refusal = join_refused(e);
                    CAF_REQUIRE(m.refusal.has_value());
                    // As the member's gateway shows a refusal: one Error frame with its code and reason.
                    m.inbox->frames.push_back(protocol::encode_error({error_code_of(m.refusal->refusal), m.refusal->reason}));
                  },
                  caf::after(std::chrono::seconds(0)) >> [] { CAF_FAIL("the session did not answer the join"); });
    return m;
  }

  void control(const Joined& m, protocol::ControlAction action, std::uint64_t epoch = 0, std::uint64_t target = 0) {
    self->send(session, m.id, protocol::TakeControl{action, epoch, target});
    run();
  }

  static std::uint64_t epoch_seen(const Joined& m) {
    const auto statuses = m.inbox->of(fb::Message::ControlStatus);
    return statuses.empty() ? 0 : statuses.back()->message_as_ControlStatus()->epoch();
  }
};

}  // namespace

CAF_TEST_FIXTURE_SCOPE(session_tests, fixture)

CAF_TEST(members join with their role token and are refused with a reason otherwise) {
  const auto op = join(session::Role::kOperator, "op-secret", "ada");
  CAF_CHECK_NOT_EQUAL(op.id, 0u);
  CAF_CHECK_EQUAL(op.inbox->of(fb::Message::Welcome).size(), 1u);
  const auto spectator = join(session::Role::kSpectator, "");
  CAF_CHECK_NOT_EQUAL(spectator.id, 0u);
  const auto intruder = join(session::Role::kOperator, "guess");
  CAF_CHECK_EQUAL(intruder.id, 0u);
  CAF_REQUIRE(intruder.refusal.has_value());  // a join_refusal error, not a magic member id
  CAF_CHECK_EQUAL(static_cast<int>(intruder.refusal->refusal), static_cast<int>(join_refusal::unauthorized));
  const auto errors = intruder.inbox->of(fb::Message::Error);
  CAF_REQUIRE_EQUAL(errors.size(), 1u);
  CAF_CHECK_EQUAL(errors[0]->message_as_Error()->code(), fb::ErrorCode::Unauthorized);
  CAF_CHECK(errors[0]->message_as_Error()->reason()->str().find("token") != std::string::npos);
}

CAF_TEST(only the holder moves the team and an old epoch is refused) {
  const auto a = join(session::Role::kOperator, "op-secret", "ada");
  const auto b = join(session::Role::kOperator, "op-secret", "bob");
  control(a, protocol::ControlAction::kAcquire);
  const auto epoch = epoch_seen(a);
  CAF_CHECK_EQUAL(epoch, epoch_seen(b));  // everyone sees the change
  self->send(session, a.id, protocol::UserTarget{epoch, Eigen::Vector3d(1, 2, 1), Eigen::Vector3d::Zero()});
  run();
  CAF_REQUIRE_EQUAL(team_inbox->markers.size(), 1u);
  CAF_CHECK(team_inbox->markers[0].has_value());

  self->send(session, b.id, protocol::UserTarget{epoch, Eigen::Vector3d(9, 9, 1), Eigen::Vector3d::Zero()});
  self->send(session, a.id, protocol::UserTarget{epoch - 1, Eigen::Vector3d(9, 9, 1), Eigen::Vector3d::Zero()});
  run();
  CAF_CHECK_EQUAL(team_inbox->markers.size(), 1u);  // nothing bad reached the team
  CAF_CHECK_EQUAL(b.inbox->of(fb::Message::Error).back()->message_as_Error()->code(), fb::ErrorCode::NotHolder);
  CAF_CHECK_EQUAL(a.inbox->of(fb::Message::Error).back()->message_as_Error()->code(), fb::ErrorCode::StaleEpoch);
}

CAF_TEST(spectators cannot take control) {
  const auto s = join(session::Role::kSpectator, "");
  control(s, protocol::ControlAction::kAcquire);
  const auto errors = s.inbox->of(fb::Message::Error);
  CAF_REQUIRE_EQUAL(errors.size(), 1u);
  CAF_CHECK_EQUAL(errors[0]->message_as_Error()->code(), fb::ErrorCode::Unauthorized);
  CAF_CHECK(team_inbox->markers.empty());
}

CAF_TEST(a takeover is requested and shown to the holder who grants it) {
  const auto a = join(session::Role::kOperator, "op-secret", "ada");
  const auto b = join(session::Role::kOperator, "op-secret", "bob");
  control(a, protocol::ControlAction::kAcquire);
  control(b, protocol::ControlAction::kRequestTakeover);
  const auto* status = a.inbox->of(fb::Message::ControlStatus).back()->message_as_ControlStatus();
  CAF_CHECK(status->has_request());
  CAF_CHECK_EQUAL(status->takeover_requester(), b.id);
  control(a, protocol::ControlAction::kGrantTakeover, epoch_seen(a), b.id);
  status = b.inbox->of(fb::Message::ControlStatus).back()->message_as_ControlStatus();
  CAF_CHECK_EQUAL(status->holder(), b.id);
  CAF_CHECK_EQUAL(status->holder_name()->str(), "bob");
}

CAF_TEST(the holder leaving frees control and the team holds) {
  const auto a = join(session::Role::kOperator, "op-secret", "ada");
  const auto watcher = join(session::Role::kSpectator, "");
  control(a, protocol::ControlAction::kAcquire);
  self->send(session, leave_atom::value, a.id);
  run();
  CAF_REQUIRE(!team_inbox->markers.empty());
  CAF_CHECK(!team_inbox->markers.back().has_value());  // hold
  CAF_CHECK(!watcher.inbox->of(fb::Message::ControlStatus).back()->message_as_ControlStatus()->has_holder());
}

CAF_TEST(a lease without keep-alives expires within 0.1 s of the stale setting without a tick) {
  const auto a = join(session::Role::kOperator, "op-secret", "ada");
  control(a, protocol::ControlAction::kAcquire);
  wait(std::chrono::milliseconds(1950));  // stale after 2.0 s; no tick runs in this fixture
  CAF_CHECK(a.inbox->of(fb::Message::ControlStatus).back()->message_as_ControlStatus()->has_holder());
  wait(std::chrono::milliseconds(100));
  CAF_CHECK(!a.inbox->of(fb::Message::ControlStatus).back()->message_as_ControlStatus()->has_holder());
  CAF_REQUIRE(!team_inbox->markers.empty());
  CAF_CHECK(!team_inbox->markers.back().has_value());
}

CAF_TEST(keep-alives move the expiry and the lease is freed 2 s after the last one) {
  const auto a = join(session::Role::kOperator, "op-secret", "ada");
  control(a, protocol::ControlAction::kAcquire);
  const auto epoch = epoch_seen(a);
  for (int i = 0; i < 5; ++i) {
    wait(std::chrono::milliseconds(1500));
    control(a, protocol::ControlAction::kKeepAlive, epoch);
  }
  CAF_CHECK_EQUAL(epoch_seen(a), epoch);  // 7.5 s held
  wait(std::chrono::milliseconds(1950));
  CAF_CHECK(a.inbox->of(fb::Message::ControlStatus).back()->message_as_ControlStatus()->has_holder());
  wait(std::chrono::milliseconds(100));
  CAF_CHECK(!a.inbox->of(fb::Message::ControlStatus).back()->message_as_ControlStatus()->has_holder());
}

CAF_TEST(a takeover request the holder never answers times out and the requester is told) {
  const auto a = join(session::Role::kOperator, "op-secret", "ada");
  const auto b = join(session::Role::kOperator, "op-secret", "bob");
  control(a, protocol::ControlAction::kAcquire);
  const auto epoch = epoch_seen(a);
  control(b, protocol::ControlAction::kRequestTakeover);
  CAF_CHECK(a.inbox->of(fb::Message::ControlStatus).back()->message_as_ControlStatus()->has_request());
  for (int i = 0; i < 9; ++i) {  // the holder stays alive, 9.9 s, and never answers
    wait(std::chrono::milliseconds(1100));
    control(a, protocol::ControlAction::kKeepAlive, epoch);
  }
  CAF_CHECK(b.inbox->of(fb::Message::Error).empty());
  wait(std::chrono::milliseconds(150));
  const auto errors = b.inbox->of(fb::Message::Error);
  CAF_REQUIRE_EQUAL(errors.size(), 1u);
  CAF_CHECK_EQUAL(errors[0]->message_as_Error()->code(), fb::ErrorCode::TakeoverTimedOut);
  CAF_CHECK_EQUAL(errors[0]->message_as_Error()->reason()->str(), "the holder did not answer the takeover request within 10 s");
  const auto* status = a.inbox->of(fb::Message::ControlStatus).back()->message_as_ControlStatus();
  CAF_CHECK(!status->has_request());
  CAF_CHECK_EQUAL(status->holder(), a.id);
  control(a, protocol::ControlAction::kGrantTakeover, epoch, b.id);  // too late
  CAF_CHECK_EQUAL(a.inbox->of(fb::Message::Error).back()->message_as_Error()->code(), fb::ErrorCode::NotHolder);
}

CAF_TEST(a lease that goes stale while a takeover is pending goes to the requester and the team holds) {
  const auto a = join(session::Role::kOperator, "op-secret", "ada");
  const auto b = join(session::Role::kOperator, "op-secret", "bob");
  control(a, protocol::ControlAction::kAcquire);
  self->send(session, a.id, protocol::UserTarget{epoch_seen(a), Eigen::Vector3d(1, 2, 1), Eigen::Vector3d::Zero()});
  control(b, protocol::ControlAction::kRequestTakeover);
  wait(std::chrono::milliseconds(2050));  // a's keep-alives stopped
  const auto* status = b.inbox->of(fb::Message::ControlStatus).back()->message_as_ControlStatus();
  CAF_CHECK_EQUAL(status->holder(), b.id);
  CAF_CHECK_EQUAL(status->holder_name()->str(), "bob");
  CAF_CHECK(!status->has_request());
  CAF_REQUIRE(!team_inbox->markers.empty());
  CAF_CHECK(!team_inbox->markers.back().has_value());  // a's marker no longer pulls the team
  self->send(session, b.id, protocol::UserTarget{status->epoch(), Eigen::Vector3d(2, 2, 1), Eigen::Vector3d::Zero()});
  run();
  CAF_CHECK(team_inbox->markers.back().has_value());
  CAF_CHECK(b.inbox->of(fb::Message::Error).empty());
}

CAF_TEST(a lease released or left while a takeover is pending goes to the requester) {
  const auto a = join(session::Role::kOperator, "op-secret", "ada");
  const auto b = join(session::Role::kOperator, "op-secret", "bob");
  const auto boss = join(session::Role::kAdmin, "admin-secret", "boss");
  control(a, protocol::ControlAction::kAcquire);
  control(b, protocol::ControlAction::kRequestTakeover);
  control(a, protocol::ControlAction::kRelease, epoch_seen(a));
  CAF_CHECK_EQUAL(b.inbox->of(fb::Message::ControlStatus).back()->message_as_ControlStatus()->holder(), b.id);
  control(boss, protocol::ControlAction::kRequestTakeover);
  self->send(session, leave_atom::value, b.id);
  run();
  CAF_CHECK_EQUAL(boss.inbox->of(fb::Message::ControlStatus).back()->message_as_ControlStatus()->holder(), boss.id);
}

CAF_TEST(a final goal from the holder reaches the team and every member) {
  const auto a = join(session::Role::kOperator, "op-secret", "ada");
  const auto watcher = join(session::Role::kSpectator, "");
  control(a, protocol::ControlAction::kAcquire);
  self->send(session, a.id, protocol::FinalGoal{epoch_seen(a), Eigen::Vector3d(5.5, -0.1, 1)});
  run();
  CAF_REQUIRE_EQUAL(team_inbox->goals.size(), 1u);
  CAF_CHECK_EQUAL(watcher.inbox->of(fb::Message::FinalGoal).size(), 1u);
}

CAF_TEST(markers and goals outside the geofence are refused) {
  const auto a = join(session::Role::kOperator, "op-secret", "ada");
  control(a, protocol::ControlAction::kAcquire);
  self->send(session, a.id,
             protocol::UserTarget{epoch_seen(a), Eigen::Vector3d(50, 0, 1), Eigen::Vector3d::Zero()});
  self->send(session, a.id, protocol::FinalGoal{epoch_seen(a), Eigen::Vector3d(0, 0, 9)});
  run();
  CAF_CHECK(team_inbox->markers.empty() || !team_inbox->markers.back().has_value());
  CAF_CHECK(team_inbox->goals.empty());
  const auto errors = a.inbox->of(fb::Message::Error);
  CAF_REQUIRE_EQUAL(errors.size(), 2u);
  CAF_CHECK_EQUAL(errors[0]->message_as_Error()->code(), fb::ErrorCode::OutOfGeofence);
  CAF_CHECK_EQUAL(errors[1]->message_as_Error()->reason()->str(), "final_goal is outside the session's geofence");
}

CAF_TEST(members see each other and their markers but a pose never moves the team) {
  const auto a = join(session::Role::kSpectator, "", "ada");
  const auto b = join(session::Role::kOperator, "op-secret", "bob");
  protocol::MemberPose pose;
  pose.head = protocol::HeadPose{Eigen::Vector3d(0, -2, 1.6), Eigen::Vector4d(0, 0, 0, 1)};
  pose.marker = Eigen::Vector3d(1.5, 0.5, 1.0);
  self->send(session, a.id, pose);
  wait(std::chrono::milliseconds(100));  // members_period_s
  const auto lists = b.inbox->of(fb::Message::Members);
  CAF_REQUIRE(!lists.empty());
  const auto* members = lists.back()->message_as_Members()->members();
  CAF_REQUIRE_EQUAL(members->size(), 2u);
  const fb::MemberInfo* ada = nullptr;
  for (const auto* m : *members)
    if (m->member_id() == a.id) ada = m;
  CAF_REQUIRE(ada != nullptr);
  CAF_CHECK_EQUAL(ada->name()->str(), "ada");
  CAF_CHECK_EQUAL(ada->role(), fb::Role::Spectator);
  CAF_REQUIRE(ada->marker() != nullptr);
  CAF_CHECK_EQUAL(ada->marker()->x(), 1.5f);
  CAF_REQUIRE(ada->head_position() != nullptr);
  CAF_CHECK_EQUAL(ada->head_position()->z(), 1.6f);
  CAF_CHECK(team_inbox->markers.empty());
}

CAF_TEST(a member who leaves drops out of the member list) {
  const auto a = join(session::Role::kOperator, "op-secret", "ada");
  const auto b = join(session::Role::kOperator, "op-secret", "bob");
  self->send(session, leave_atom::value, b.id);
  wait(std::chrono::milliseconds(100));  // members_period_s
  const auto lists = a.inbox->of(fb::Message::Members);
  CAF_REQUIRE(!lists.empty());
  CAF_CHECK_EQUAL(lists.back()->message_as_Members()->members()->size(), 1u);
}

CAF_TEST(a joining member gets the current goal then the goals set later) {
  SessionConfig config;
  config.name = "lab";
  config.status_period_s = 0.0;
  config.goal = Eigen::Vector3d(5.5, -0.1, 1.0);
  session = spawn_session(sys, config, team, map_actor{});
  run();
  const auto a = join(session::Role::kOperator, "");
  auto goals = a.inbox->of(fb::Message::FinalGoal);
  CAF_REQUIRE_EQUAL(goals.size(), 1u);
  CAF_CHECK_EQUAL(goals[0]->message_as_FinalGoal()->position()->x(), 5.5f);
  control(a, protocol::ControlAction::kAcquire);
  self->send(session, a.id, protocol::FinalGoal{epoch_seen(a), Eigen::Vector3d(2, 1, 1)});
  run();
  const auto late = join(session::Role::kSpectator, "");
  goals = late.inbox->of(fb::Message::FinalGoal);
  CAF_REQUIRE_EQUAL(goals.size(), 1u);
  CAF_CHECK_EQUAL(goals[0]->message_as_FinalGoal()->position()->x(), 2.0f);
}

CAF_TEST(a new member gets the map snapshot before any delta and no delta the snapshot holds) {
  const auto snapshot = protocol::encode_snapshot(5, 0.2, {map::VoxelKey{1, 2, 3}});
  auto fake_map = sys.spawn(snapshot_map, snapshot);
  SessionConfig config;
  config.name = "lab";
  config.status_period_s = 0.0;
  session = spawn_session(sys, config, team, fake_map);
  run();
  auto inbox = std::make_shared<Inbox>();
  const auto member = sys.spawn(recorder, inbox);
  protocol::Hello hello;
  hello.session = "lab";
  self->send(session, join_atom::value, member, hello);
  sched.run_once();  // the session handles the join and asks the map; the map has not answered
  map::MapDelta old_delta{4, 5, false, {map::VoxelKey{1, 2, 3}}, {}};
  self->send(session, broadcast_atom::value, WireFrame{protocol::encode_delta(old_delta, 0.2)});
  run();
  map::MapDelta new_delta{5, 6, false, {map::VoxelKey{4, 5, 6}}, {}};
  self->send(session, broadcast_atom::value, WireFrame{protocol::encode_delta(new_delta, 0.2)});
  run();
  std::vector<fb::Message> map_frames;
  for (const auto& f : inbox->frames) {
    const auto type = fb::GetEnvelope(f->data())->message_type();
    if (type == fb::Message::OccupancySnapshot || type == fb::Message::OccupancyDelta) map_frames.push_back(type);
  }
  CAF_REQUIRE_EQUAL(map_frames.size(), 2u);
  CAF_CHECK_EQUAL(map_frames[0], fb::Message::OccupancySnapshot);
  CAF_CHECK_EQUAL(map_frames[1], fb::Message::OccupancyDelta);
  CAF_CHECK_EQUAL(inbox->of(fb::Message::OccupancyDelta)[0]->message_as_OccupancyDelta()->from_version(), 5u);
}

CAF_TEST(a session with tokens refuses a role without one unless it is listed open) {
  SessionConfig config;
  config.name = "lab";
  config.status_period_s = 0.0;
  config.tokens[session::Role::kOperator] = "op-secret";  // the admin token forgotten
  session = spawn_session(sys, config, team, map_actor{});
  run();
  const auto admin = join(session::Role::kAdmin, "");
  CAF_CHECK_EQUAL(admin.id, 0u);
  const auto errors = admin.inbox->of(fb::Message::Error);
  CAF_REQUIRE_EQUAL(errors.size(), 1u);
  CAF_CHECK_EQUAL(errors[0]->message_as_Error()->code(), fb::ErrorCode::Unauthorized);
  CAF_CHECK_EQUAL(errors[0]->message_as_Error()->reason()->str(),
                  "the admin role is closed: this session asks tokens and does not list the role as open");
  CAF_CHECK_EQUAL(join(session::Role::kSpectator, "").id, 0u);
  CAF_CHECK_EQUAL(join(session::Role::kAdmin, "op-secret").id, 0u);
  CAF_CHECK_NOT_EQUAL(join(session::Role::kOperator, "op-secret").id, 0u);

  config.open_roles = {session::Role::kSpectator};
  session = spawn_session(sys, config, team, map_actor{});
  run();
  CAF_CHECK_NOT_EQUAL(join(session::Role::kSpectator, "").id, 0u);
  CAF_CHECK_EQUAL(join(session::Role::kAdmin, "").id, 0u);
}

CAF_TEST(display names are cleaned and unique in the session; the member id stays the identity) {
  const auto first = join(session::Role::kOperator, "op-secret", "alice");
  const auto second = join(session::Role::kOperator, "op-secret", "alice");
  const auto third = join(session::Role::kSpectator, "", "Ali\x1b" "ce\n");
  const auto blank = join(session::Role::kSpectator, "", "\x01\x02");
  const auto longest = join(session::Role::kSpectator, "", std::string(200, 'z'));
  control(second, protocol::ControlAction::kAcquire);
  CAF_CHECK_EQUAL(first.inbox->of(fb::Message::ControlStatus).back()->message_as_ControlStatus()->holder_name()->str(),
                  "alice (2)");
  wait(std::chrono::milliseconds(100));  // members_period_s
  const auto lists = first.inbox->of(fb::Message::Members);
  CAF_REQUIRE(!lists.empty());
  std::map<session::MemberId, std::string> names;
  for (const auto* m : *lists.back()->message_as_Members()->members()) names[m->member_id()] = m->name()->str();
  CAF_CHECK_EQUAL(names[first.id], "alice");
  CAF_CHECK_EQUAL(names[second.id], "alice (2)");
  CAF_CHECK_EQUAL(names[third.id], "Alice (3)");  // the escape stripped, then a duplicate
  CAF_CHECK_EQUAL(names[blank.id], "member " + std::to_string(blank.id));
  CAF_CHECK_EQUAL(names[longest.id], std::string(session::kMaxNameChars, 'z'));
}

CAF_TEST(only an admin may ask a drone autopilot for an action and operators and spectators are refused) {
  auto asked = std::make_shared<std::vector<protocol::DroneAction>>();
  SessionConfig config;
  config.name = "lab";
  config.tokens[session::Role::kOperator] = "op-secret";
  config.tokens[session::Role::kAdmin] = "admin-secret";
  config.status_period_s = 0.0;
  config.drone_action = [asked](const protocol::DroneAction& a) {
    asked->push_back(a);
    return a.drone_id == "drone0" ? std::string() : "no drone '" + a.drone_id + "'";
  };
  session = spawn_session(sys, config, team, map_actor{});
  run();
  const auto op = join(session::Role::kOperator, "op-secret");
  const auto spectator = join(session::Role::kSpectator, "");
  const auto admin = join(session::Role::kAdmin, "admin-secret");
  for (const auto* m : {&op, &spectator}) {
    self->send(session, m->id, protocol::DroneAction{"drone0", protocol::DroneActionKind::kArm});
    run();
    const auto errors = m->inbox->of(fb::Message::Error);
    CAF_REQUIRE_EQUAL(errors.size(), 1u);
    CAF_CHECK_EQUAL(errors[0]->message_as_Error()->code(), fb::ErrorCode::Unauthorized);
  }
  CAF_CHECK(asked->empty());
  self->send(session, admin.id, protocol::DroneAction{"drone0", protocol::DroneActionKind::kOffboard});
  self->send(session, admin.id, protocol::DroneAction{"drone9", protocol::DroneActionKind::kArm});
  run();
  CAF_REQUIRE_EQUAL(asked->size(), 2u);
  CAF_CHECK((*asked)[0].action == protocol::DroneActionKind::kOffboard);
  const auto errors = admin.inbox->of(fb::Message::Error);
  CAF_REQUIRE_EQUAL(errors.size(), 1u);  // the unknown drone, with the link's reason
  CAF_CHECK_EQUAL(errors[0]->message_as_Error()->reason()->str(), "no drone 'drone9'");
}

namespace {

/// What a session showed its observer.
struct SeenByObserver final : SessionObserver {
  std::vector<protocol::Frame> broadcasts;
  std::vector<protocol::RecordedCommand> commands;
  void broadcast(const protocol::Frame& f) override { broadcasts.push_back(f); }
  void map_snapshot(const protocol::Frame& f) override { broadcasts.push_back(f); }
  void command(const protocol::RecordedCommand& c) override { commands.push_back(c); }
};

}  // namespace

CAF_TEST(an observer sees every broadcast and every command with who sent it and what became of it) {
  auto seen = std::make_shared<SeenByObserver>();
  SessionConfig config;
  config.name = "lab";
  config.status_period_s = 0.0;
  config.observer = seen;
  session = spawn_session(sys, config, team, map_actor{});
  run();
  const auto a = join(session::Role::kOperator, "", "ada");
  const auto b = join(session::Role::kSpectator, "", "bob");
  control(a, protocol::ControlAction::kAcquire);
  control(b, protocol::ControlAction::kAcquire);
  const auto epoch = epoch_seen(a);
  self->send(session, a.id, protocol::UserTarget{epoch, Eigen::Vector3d(1, 2, 1), Eigen::Vector3d::Zero()});
  self->send(session, a.id, protocol::UserTarget{epoch - 1, Eigen::Vector3d(1, 2, 1), Eigen::Vector3d::Zero()});
  run();

  CAF_REQUIRE_EQUAL(seen->commands.size(), 4u);
  const auto& take = seen->commands[0];
  CAF_CHECK_EQUAL(take.member_id, a.id);
  CAF_CHECK_EQUAL(take.member_name, "ada");
  CAF_CHECK(take.role == session::Role::kOperator);
  CAF_CHECK(take.accepted);
  CAF_CHECK(std::holds_alternative<protocol::TakeControl>(take.command));
  const auto& refused = seen->commands[1];
  CAF_CHECK_EQUAL(refused.member_id, b.id);
  CAF_CHECK(refused.role == session::Role::kSpectator);
  CAF_CHECK(!refused.accepted);
  CAF_CHECK(refused.refusal.find("spectator") != std::string::npos);
  CAF_CHECK(seen->commands[2].accepted);
  CAF_CHECK(std::holds_alternative<protocol::UserTarget>(seen->commands[2].command));
  CAF_CHECK(!seen->commands[3].accepted);
  CAF_CHECK(seen->commands[3].refusal.find("epoch") != std::string::npos);

  // Every frame the members got from a broadcast, the observer got too, in the same order.
  std::vector<protocol::Frame> broadcast_to_a;
  for (const auto& f : a.inbox->frames)
    if (protocol::server_message_of(f) == protocol::ServerMessage::kControlStatus) broadcast_to_a.push_back(f);
  std::vector<protocol::Frame> statuses;
  for (const auto& f : seen->broadcasts)
    if (protocol::server_message_of(f) == protocol::ServerMessage::kControlStatus) statuses.push_back(f);
  CAF_REQUIRE_EQUAL(statuses.size(), broadcast_to_a.size());
  for (std::size_t i = 0; i < statuses.size(); ++i) CAF_CHECK(*statuses[i] == *broadcast_to_a[i]);
}

CAF_TEST(a join is answered with a welcome to the member and its id to the joiner) {
  auto inbox = std::make_shared<Inbox>();
  member_actor member = sys.spawn(recorder, inbox);
  protocol::Hello hello;
  hello.session = "lab";
  hello.role = session::Role::kOperator;
  hello.token = "op-secret";
  self->send(session, join_atom::value, member, hello);
  expect((join_atom, member_actor, protocol::Hello), from(self).to(session).with(join_atom::value, member, hello));
  expect((deliver_atom, WireFrame), from(session).to(member).with(deliver_atom::value, _));
  CAF_REQUIRE_EQUAL(inbox->of(fb::Message::Welcome).size(), 1u);
  expect((session::MemberId), from(session).to(self).with(inbox->of(fb::Message::Welcome)[0]->message_as_Welcome()->member_id()));
  run();
}

CAF_TEST(a user_target of the holder goes through the session to the team as its marker) {
  const auto a = join(session::Role::kOperator, "op-secret", "ada");
  control(a, protocol::ControlAction::kAcquire);
  const protocol::UserTarget target{epoch_seen(a), Eigen::Vector3d(1, 2, 1), Eigen::Vector3d(0.5, 0, 0)};
  caf::send_as(a.handle, session, a.id, target);
  expect((session::MemberId, protocol::UserTarget), from(a.handle).to(session).with(a.id, target));
  expect((marker_atom, team::Marker), from(session).to(team).with(marker_atom::value, _));
  CAF_REQUIRE_EQUAL(team_inbox->markers.size(), 1u);
  CAF_CHECK_EQUAL(team_inbox->markers[0]->p, target.position);
  CAF_CHECK_EQUAL(team_inbox->markers[0]->v, target.velocity);
  run();
}

CAF_TEST_FIXTURE_SCOPE_END()
