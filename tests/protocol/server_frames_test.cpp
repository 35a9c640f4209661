// decode_server_frame: every server message encoded by codec.hpp comes back field by field;
// corrupt, truncated, foreign and client-only frames are refused with a reason.
#include "protocol/codec.hpp"
#include "protocol/server_frames.hpp"

#include "flockxr_generated.h"

#include <doctest/doctest.h>

#include <string>
#include <vector>

using namespace flockxr::protocol;
namespace fb = flockxr::wire;
using Eigen::Vector3d;
using flockxr::session::Role;

namespace {

/// The frame decoded, which must succeed, as a T.
template <class T>
T decoded(const Frame& frame) {
  const auto r = decode_server_frame(*frame);
  if (!r) FAIL("refused: " << r.error().reason);
  REQUIRE(std::holds_alternative<T>(*r));
  return std::get<T>(*r);
}

/// Why the frame was refused (it must be).
std::string refusal(std::span<const std::uint8_t> bytes) {
  const auto r = decode_server_frame(bytes);
  REQUIRE_FALSE(r.ok());
  return r.error().reason;
}

/// Vectors cross the wire as floats.
bool same_float(const Vector3d& a, const Vector3d& b) { return a.cast<float>() == b.cast<float>(); }

template <class T>
std::vector<std::uint8_t> envelope(flatbuffers::FlatBufferBuilder& b, std::uint16_t version, fb::Message type,
                                   flatbuffers::Offset<T> table) {
  fb::FinishEnvelopeBuffer(b, fb::CreateEnvelope(b, version, type, table.Union()));
  return {b.GetBufferPointer(), b.GetBufferPointer() + b.GetSize()};
}

bool same_keys(const std::vector<flockxr::map::VoxelKey>& a, const std::vector<flockxr::map::VoxelKey>& b) { return a == b; }

}  // namespace

TEST_CASE("welcome, team state, plan and goal come back field by field") {
  const auto w = decoded<Welcome>(encode_welcome({"lab", Role::kAdmin, 42, 12.25}));
  CHECK(w.session == "lab");
  CHECK(w.role == Role::kAdmin);
  CHECK(w.member_id == 42);
  CHECK(w.server_time_s == 12.25);

  TeamState s;
  s.time_s = 3.5;
  s.stamp_s = 1234.0625;
  s.barycenter = Vector3d(1, 2, 1);
  s.migration_point = Vector3d(1.5, 2.25, 1);
  s.user_force_n = Vector3d(0.1, -3, 0);
  s.drones.push_back({"drone0", Vector3d(1, 0, 1), Vector3d(0.1, 0, 0), 0.3, false});
  s.drones.push_back({"drone1", Vector3d(0, 1, 1), Vector3d(0, -0.2, 0), -1.5, true});
  s.commanded = {Vector3d(1.1, 0, 1), Vector3d(0, 1.1, 1)};
  const auto t = decoded<TeamState>(encode_team_state(s));
  CHECK(t.time_s == 3.5);
  CHECK(t.stamp_s == 1234.0625);
  CHECK(same_float(t.barycenter, s.barycenter));
  CHECK(same_float(t.migration_point, s.migration_point));
  CHECK(same_float(t.user_force_n, s.user_force_n));
  REQUIRE(t.drones.size() == 2);
  for (std::size_t i = 0; i < 2; ++i) {
    CAPTURE(i);
    CHECK(t.drones[i].id == s.drones[i].id);
    CHECK(same_float(t.drones[i].position, s.drones[i].position));
    CHECK(same_float(t.drones[i].velocity, s.drones[i].velocity));
    CHECK(t.drones[i].yaw_rad == static_cast<float>(s.drones[i].yaw_rad));
    CHECK(t.drones[i].lost == s.drones[i].lost);
  }
  REQUIRE(t.commanded.size() == 2);
  CHECK(same_float(t.commanded[1], s.commanded[1]));

  const auto p = decoded<PlanPath>(encode_plan({7, 4.5, {Vector3d(0, 0, 1), Vector3d(0.5, 0.1, 1), Vector3d(1, 0.3, 1)}, "ok"}));
  CHECK(p.version == 7);
  CHECK(p.time_s == 4.5);
  REQUIRE(p.points.size() == 3);
  CHECK(same_float(p.points[2], Vector3d(1, 0.3, 1)));
  CHECK(p.status == "ok");

  const auto g = decoded<FinalGoal>(encode_final_goal({9, Vector3d(5.5, -0.1, 1)}));
  CHECK(g.epoch == 9);
  CHECK(same_float(g.position, Vector3d(5.5, -0.1, 1)));
}

TEST_CASE("the map's snapshot and deltas come back with every key") {
  const std::vector<flockxr::map::VoxelKey> voxels{{1, 2, 3}, {32768, 32769, 65535}};
  const auto s = decoded<OccupancySnapshot>(encode_snapshot(11, 0.2, voxels));
  CHECK(s.version == 11);
  CHECK(s.resolution_m == 0.2f);
  CHECK(same_keys(s.voxels, voxels));

  flockxr::map::MapDelta d;
  d.from_version = 4;
  d.to_version = 6;
  d.added = {{1, 2, 3}};
  d.removed = {{4, 5, 6}, {7, 8, 9}};
  const auto delta = decoded<OccupancyDelta>(encode_delta(d, 0.1));
  CHECK(delta.from == 4);
  CHECK(delta.to == 6);
  CHECK(delta.resolution_m == 0.1f);
  CHECK(same_keys(delta.added, d.added));
  CHECK(same_keys(delta.removed, d.removed));

  const auto empty = decoded<OccupancySnapshot>(encode_snapshot(0, 0.2, {}));
  CHECK(empty.voxels.empty());
}

TEST_CASE("control status, errors, pongs, members, drone reports and replay status come back field by field") {
  flockxr::session::LeaseStatus lease;
  lease.holder = 5;
  lease.epoch = 9;
  lease.takeover_requester = 6;
  const auto c = decoded<ControlStatus>(encode_control_status({lease, "ada"}));
  CHECK(c.lease.holder == std::optional<std::uint64_t>(5));
  CHECK(c.lease.epoch == 9);
  CHECK(c.lease.takeover_requester == std::optional<std::uint64_t>(6));
  CHECK(c.holder_name == "ada");
  const auto free = decoded<ControlStatus>(encode_control_status({flockxr::session::LeaseStatus{}, ""}));
  CHECK_FALSE(free.lease.holder.has_value());
  CHECK_FALSE(free.lease.takeover_requester.has_value());

  const auto e = decoded<ProtocolError>(encode_error({ErrorCode::kTakeoverTimedOut, "no answer"}));
  CHECK(e.code == ErrorCode::kTakeoverTimedOut);
  CHECK(e.reason == "no answer");
  CHECK(error_code_name(e.code) == "TakeoverTimedOut");
  CHECK(error_code_name(ErrorCode::kUnauthorized) == "Unauthorized");
  CHECK(error_code_name(static_cast<ErrorCode>(99)) == "code 99");

  const auto pong = decoded<Pong>(encode_pong({77, 1.5, 2.75}));
  CHECK(pong.nonce == 77);
  CHECK(pong.client_time_s == 1.5);
  CHECK(pong.server_time_s == 2.75);

  MemberInfo ada{1, "ada", Role::kOperator, {}};
  ada.pose.head = HeadPose{Vector3d(0, -2, 1.5), Eigen::Vector4d(0, 0, 0.6, 0.8)};
  ada.pose.marker = Vector3d(1, 0, 1);
  const MemberInfo bob{2, "bob", Role::kSpectator, {}};
  const auto m = decoded<Members>(encode_members({ada, bob}));
  REQUIRE(m.members.size() == 2);
  CHECK(m.members[0].member_id == 1);
  CHECK(m.members[0].name == "ada");
  CHECK(m.members[0].role == Role::kOperator);
  REQUIRE(m.members[0].pose.head.has_value());
  CHECK(same_float(m.members[0].pose.head->position, Vector3d(0, -2, 1.5)));
  CHECK(m.members[0].pose.head->orientation.cast<float>() == Eigen::Vector4f(0, 0, 0.6f, 0.8f));
  REQUIRE(m.members[0].pose.marker.has_value());
  CHECK(same_float(*m.members[0].pose.marker, Vector3d(1, 0, 1)));
  CHECK(m.members[1].name == "bob");
  CHECK(m.members[1].role == Role::kSpectator);
  CHECK_FALSE(m.members[1].pose.head.has_value());
  CHECK_FALSE(m.members[1].pose.marker.has_value());

  const auto r = decoded<DroneReport>(encode_drone_report({"drone2", 8.5, "PX4 armed, mode offboard"}));
  CHECK(r.drone_id == "drone2");
  CHECK(r.time_s == 8.5);
  CHECK(r.text == "PX4 armed, mode offboard");

  const auto replay = decoded<ReplayStatus>(encode_replay_status({"paper-1.mcap", 1.7e9, 60.5, 12.25, 30.0, true, 2.0}));
  CHECK(replay.recording == "paper-1.mcap");
  CHECK(replay.start_unix_s == 1.7e9);
  CHECK(replay.duration_s == 60.5);
  CHECK(replay.position_s == 12.25);
  CHECK(replay.session_time_s == 30.0);
  CHECK(replay.playing);
  CHECK(replay.speed == 2.0);
}

TEST_CASE("truncated, corrupt and foreign frames are refused with a reason") {
  TeamState s;
  s.drones.push_back({"drone0", Vector3d(1, 0, 1), Vector3d::Zero(), 0.0, false});
  const Frame good = encode_team_state(s);
  REQUIRE(decode_server_frame(*good).ok());

  // Every truncation is refused, or (cut in the last string's padding) reads what was sent:
  // nothing is read from beyond the end.
  std::size_t refused = 0;
  for (std::size_t n = 0; n < good->size(); ++n) {
    CAPTURE(n);
    const std::vector<std::uint8_t> cut(good->begin(), good->begin() + static_cast<long>(n));
    const auto r = decode_server_frame(cut);
    if (!r) {
      ++refused;
      continue;
    }
    const auto& back = std::get<TeamState>(*r);
    REQUIRE(back.drones.size() == 1);
    CHECK(back.drones[0].id == "drone0");
  }
  CHECK(refused >= good->size() - 4);
  CHECK(refusal(std::vector<std::uint8_t>(good->begin(), good->begin() + 6)) == "frame of 6 bytes is too short for an envelope");
  CHECK(refusal(std::vector<std::uint8_t>(good->begin(), good->begin() + static_cast<long>(good->size() / 2))) ==
        "the envelope failed verification (truncated or corrupt)");

  std::vector<std::uint8_t> corrupt(*good);
  corrupt[0] = 0xFF;  // the root offset now points outside the buffer
  corrupt[1] = 0xFF;
  CHECK(refusal(corrupt) == "the envelope failed verification (truncated or corrupt)");

  const std::vector<std::uint8_t> text{'h', 'e', 'l', 'l', 'o', ' ', 'w', 'o', 'r', 'l', 'd'};
  CHECK(refusal(text) == "not a FlockXR envelope (identifier FXR1 missing)");
  CHECK(refusal({}) == "frame of 0 bytes is too short for an envelope");
}

TEST_CASE("another version, client messages, an empty envelope and absent tables are refused") {
  flatbuffers::FlatBufferBuilder v;
  const auto later = envelope(v, kProtocolVersion + 1, fb::Message::Pong, fb::CreatePong(v, 1, 0.0, 0.0));
  const auto version = decode_server_frame(later);
  REQUIRE_FALSE(version.ok());
  CHECK(version.error().kind == flockxr::ErrorKind::kUnsupported);
  CHECK(version.error().reason == "protocol version 2, this build speaks 1");

  const auto hello = encode_client(Hello{});
  CHECK(refusal(*hello) == "message type Hello is not one the server sends");
  CHECK(refusal(*encode_client(Ping{1, 0.0})) == "message type Ping is not one the server sends");

  flatbuffers::FlatBufferBuilder n;
  fb::FinishEnvelopeBuffer(n, fb::CreateEnvelope(n, kProtocolVersion));
  CHECK(refusal({n.GetBufferPointer(), n.GetSize()}) == "the envelope holds no message");

  // A union type beyond this build's schema (a newer server's message), with a table.
  flatbuffers::FlatBufferBuilder u;
  const auto table = fb::CreatePong(u, 1, 0.0, 0.0).Union();
  fb::EnvelopeBuilder beyond(u);
  beyond.add_protocol_version(kProtocolVersion);
  beyond.add_message_type(static_cast<fb::Message>(200));
  beyond.add_message(table);
  fb::FinishEnvelopeBuffer(u, beyond.Finish());
  const auto newer = decode_server_frame({u.GetBufferPointer(), u.GetSize()});
  REQUIRE_FALSE(newer.ok());
  CHECK(newer.error().kind == flockxr::ErrorKind::kUnsupported);
  CHECK(newer.error().reason == "message type 200 is beyond this build's schema");

  // The Verifier accepts a union type without its table: the decoder must not read it.
  for (const auto type : {fb::Message::Welcome, fb::Message::TeamState, fb::Message::Members, fb::Message::ReplayStatus}) {
    CAPTURE(fb::EnumNameMessage(type));
    flatbuffers::FlatBufferBuilder b;
    fb::EnvelopeBuilder e(b);
    e.add_protocol_version(kProtocolVersion);
    e.add_message_type(type);
    fb::FinishEnvelopeBuffer(b, e.Finish());
    CHECK(refusal({b.GetBufferPointer(), b.GetSize()}) ==
          std::string("the envelope holds no table for its ") + fb::EnumNameMessage(type) + " message");
  }
}

TEST_CASE("absent fields read as wire.ts reads them, unknown roles are refused") {
  // A team state without its vectors and drones: zeros and no drones.
  flatbuffers::FlatBufferBuilder t;
  const auto bare = decode_server_frame(envelope(t, kProtocolVersion, fb::Message::TeamState, fb::CreateTeamState(t, 2.0)));
  REQUIRE(bare.ok());
  const auto& team = std::get<TeamState>(*bare);
  CHECK(team.time_s == 2.0);
  CHECK(team.barycenter == Vector3d::Zero());
  CHECK(team.drones.empty());
  CHECK(team.commanded.empty());

  // A member with a head position and no orientation shows no head.
  flatbuffers::FlatBufferBuilder m;
  const fb::Vec3 head(0, 0, 1.6f);
  const auto info = fb::CreateMemberInfo(m, 3, m.CreateString("cy"), fb::Role::Admin, &head);
  const auto members = decode_server_frame(
      envelope(m, kProtocolVersion, fb::Message::Members, fb::CreateMembers(m, m.CreateVector(std::vector{info}))));
  REQUIRE(members.ok());
  CHECK_FALSE(std::get<Members>(*members).members.at(0).pose.head.has_value());

  flatbuffers::FlatBufferBuilder w;
  const auto welcome = envelope(w, kProtocolVersion, fb::Message::Welcome,
                                fb::CreateWelcome(w, kProtocolVersion, w.CreateString("paper"), static_cast<fb::Role>(7), 1));
  CHECK(refusal(welcome) == "welcome.role is not a known role (7)");
}
