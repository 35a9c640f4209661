#include "protocol/codec.hpp"

#include "flockxr_generated.h"

#include <doctest/doctest.h>

#include <cmath>
#include <limits>

using namespace flockxr::protocol;
namespace fb = flockxr::wire;
using Eigen::Vector3d;

namespace {
std::span<const std::uint8_t> bytes(const Frame& f) { return {f->data(), f->size()}; }
}  // namespace

TEST_CASE("every client message survives a round trip") {
  Hello hello;
  hello.session = "lab";
  hello.role = flockxr::session::Role::kOperator;
  hello.token = "secret";
  hello.name = "ada";
  const auto h = decode_client_frame(bytes(encode_client(hello)));
  REQUIRE(h.ok());
  const auto& back = std::get<Hello>(h.message());
  CHECK(back.session == "lab");
  CHECK(back.role == flockxr::session::Role::kOperator);
  CHECK(back.token == "secret");
  CHECK(back.name == "ada");

  const auto t = decode_client_frame(bytes(encode_client(TakeControl{ControlAction::kGrantTakeover, 7, 42})));
  REQUIRE(t.ok());
  CHECK(std::get<TakeControl>(t.message()).action == ControlAction::kGrantTakeover);
  CHECK(std::get<TakeControl>(t.message()).target_member == 42);

  const auto u = decode_client_frame(bytes(encode_client(UserTarget{3, Vector3d(1.5, -2, 1), Vector3d(0.1, 0, 0)})));
  REQUIRE(u.ok());
  CHECK(std::get<UserTarget>(u.message()).position.isApprox(Vector3d(1.5, -2, 1)));
  CHECK(std::get<UserTarget>(u.message()).epoch == 3);

  const auto g = decode_client_frame(bytes(encode_client(FinalGoal{3, Vector3d(5.5, -0.1, 1)})));
  REQUIRE(g.ok());
  CHECK(std::get<FinalGoal>(g.message()).position.x() == doctest::Approx(5.5));

  const auto p = decode_client_frame(bytes(encode_client(Ping{99, 12.5})));
  REQUIRE(p.ok());
  CHECK(std::get<Ping>(p.message()).nonce == 99);
}

TEST_CASE("truncated, corrupt, foreign and oversized frames are refused with a reason") {
  const Frame good = encode_client(UserTarget{1, Vector3d(1, 2, 3), Vector3d::Zero()});
  std::vector<std::uint8_t> truncated(good->begin(), good->begin() + static_cast<long>(good->size() / 2));
  auto r = decode_client_frame(truncated);
  REQUIRE_FALSE(r.ok());
  CHECK(r.error().code == ErrorCode::kBadFrame);

  std::vector<std::uint8_t> corrupt(*good);
  corrupt[0] = 0xFF;  // the root offset now points outside the buffer
  corrupt[1] = 0xFF;
  r = decode_client_frame(corrupt);
  REQUIRE_FALSE(r.ok());
  CHECK(r.error().code == ErrorCode::kBadFrame);

  const std::vector<std::uint8_t> text{'h', 'e', 'l', 'l', 'o', ' ', 'w', 'o', 'r', 'l', 'd'};
  r = decode_client_frame(text);
  CHECK(r.error().reason.find("FXR1") != std::string::npos);

  CHECK(decode_client_frame({}).error().code == ErrorCode::kBadFrame);

  std::vector<std::uint8_t> big(*good);
  big.resize(70 * 1024);
  r = decode_client_frame(big);
  CHECK(r.error().code == ErrorCode::kOversized);
  CHECK(r.error().reason.find("exceeds the limit") != std::string::npos);
}

TEST_CASE("non-finite and absurd values are refused before they reach the drones") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto r = decode_client_frame(bytes(encode_client(UserTarget{1, Vector3d(nan, 0, 1), Vector3d::Zero()})));
  REQUIRE_FALSE(r.ok());
  CHECK(r.error().code == ErrorCode::kInvalidValue);
  CHECK(r.error().reason == "user_target.position is not finite");
  r = decode_client_frame(bytes(encode_client(FinalGoal{1, Vector3d(1e6, 0, 1)})));
  CHECK(r.error().code == ErrorCode::kInvalidValue);
  r = decode_client_frame(bytes(encode_client(UserTarget{1, Vector3d(0, 0, 1), Vector3d(INFINITY, 0, 0)})));
  CHECK(r.error().reason == "user_target.velocity is not finite");
  Hello long_name;
  long_name.name = std::string(1000, 'x');
  CHECK(decode_client_frame(bytes(encode_client(long_name))).error().reason.find("hello.name is longer") == 0);
}

TEST_CASE("server messages, a wrong version and unknown enum values are refused from clients") {
  auto r = decode_client_frame(bytes(encode_error({ErrorCode::kInternal, "x"})));
  REQUIRE_FALSE(r.ok());
  CHECK(r.error().code == ErrorCode::kUnknownType);
  CHECK(r.error().reason.find("Error") != std::string::npos);

  flatbuffers::FlatBufferBuilder b;
  const auto ping = fb::CreatePing(b, 1, 0.0);
  fb::FinishEnvelopeBuffer(b, fb::CreateEnvelope(b, 2, fb::Message::Ping, ping.Union()));
  r = decode_client_frame({b.GetBufferPointer(), b.GetSize()});
  CHECK(r.error().code == ErrorCode::kVersionMismatch);

  flatbuffers::FlatBufferBuilder c;
  const auto take = fb::CreateTakeControl(c, static_cast<fb::ControlAction>(42), 1, 0);
  fb::FinishEnvelopeBuffer(c, fb::CreateEnvelope(c, kProtocolVersion, fb::Message::TakeControl, take.Union()));
  r = decode_client_frame({c.GetBufferPointer(), c.GetSize()});
  CHECK(r.error().code == ErrorCode::kInvalidValue);

  flatbuffers::FlatBufferBuilder e;
  fb::FinishEnvelopeBuffer(e, fb::CreateEnvelope(e, kProtocolVersion));
  CHECK(decode_client_frame({e.GetBufferPointer(), e.GetSize()}).error().reason == "the envelope holds no message");
}

TEST_CASE("server frames carry what was encoded") {
  TeamState s;
  s.time_s = 3.5;
  s.barycenter = Vector3d(1, 2, 1);
  s.drones.push_back({"drone0", Vector3d(1, 0, 1), Vector3d(0.1, 0, 0), 0.3, false});
  s.drones.push_back({"drone1", Vector3d(0, 1, 1), Vector3d::Zero(), 0.0, true});
  s.commanded = {Vector3d(1.1, 0, 1), Vector3d(0, 1.1, 1)};
  const Frame f = encode_team_state(s);
  flatbuffers::Verifier v(f->data(), f->size());
  REQUIRE(fb::VerifyEnvelopeBuffer(v));
  const auto* team = fb::GetEnvelope(f->data())->message_as_TeamState();
  REQUIRE(team != nullptr);
  CHECK(team->time_s() == 3.5);
  CHECK(team->drones()->size() == 2);
  CHECK(team->drones()->Get(1)->lost());
  CHECK(team->drones()->Get(0)->drone_id()->str() == "drone0");
  CHECK(team->commanded()->Get(0)->x() == doctest::Approx(1.1f));

  flockxr::map::MapDelta d;
  d.from_version = 4;
  d.to_version = 6;
  d.added = {{1, 2, 3}};
  d.removed = {{4, 5, 6}, {7, 8, 9}};
  const Frame df = encode_delta(d, 0.2);
  const auto* delta = fb::GetEnvelope(df->data())->message_as_OccupancyDelta();
  REQUIRE(delta != nullptr);
  CHECK(delta->to_version() == 6);
  CHECK(delta->removed()->size() == 2);
  CHECK(delta->added()->Get(0)->z() == 3);

  flockxr::session::LeaseStatus lease;
  lease.holder = 5;
  lease.epoch = 9;
  const Frame cf = encode_control_status({lease, "ada"});
  const auto* status = fb::GetEnvelope(cf->data())->message_as_ControlStatus();
  CHECK(status->has_holder());
  CHECK(status->holder() == 5);
  CHECK_FALSE(status->has_request());
  CHECK(status->holder_name()->str() == "ada");
}

TEST_CASE("member poses survive a round trip and bad ones are refused") {
  MemberPose pose;
  pose.head = HeadPose{Vector3d(0, -2, 1.6), Eigen::Vector4d(0, 0, 0.7071068, 0.7071068)};
  pose.marker = Vector3d(1, 2, 1);
  const auto d = decode_client_frame(bytes(encode_client(pose)));
  REQUIRE(d.ok());
  const auto& back = std::get<MemberPose>(d.message());
  REQUIRE(back.head.has_value());
  CHECK((back.head->position - Vector3d(0, -2, 1.6)).norm() < 1e-6);  // floats on the wire
  CHECK(back.head->orientation.w() == doctest::Approx(0.7071068));
  REQUIRE(back.marker.has_value());
  CHECK(back.marker->isApprox(Vector3d(1, 2, 1)));

  const auto empty = decode_client_frame(bytes(encode_client(MemberPose{})));
  REQUIRE(empty.ok());
  CHECK(!std::get<MemberPose>(empty.message()).head.has_value());
  CHECK(!std::get<MemberPose>(empty.message()).marker.has_value());

  MemberPose skewed;
  skewed.head = HeadPose{Vector3d(0, 0, 1), Eigen::Vector4d(0, 0, 0, 2)};
  const auto q = decode_client_frame(bytes(encode_client(skewed)));
  REQUIRE(!q.ok());
  CHECK(q.error().code == ErrorCode::kInvalidValue);
  CHECK(q.error().reason == "member_pose.head_orientation is not a unit quaternion");

  MemberPose far;
  far.marker = Vector3d(0, std::numeric_limits<double>::quiet_NaN(), 1);
  const auto nan = decode_client_frame(bytes(encode_client(far)));
  REQUIRE(!nan.ok());
  CHECK(nan.error().reason == "member_pose.marker is not finite");
}

TEST_CASE("a members frame lists every member with what they show") {
  MemberInfo ada{1, "ada", flockxr::session::Role::kOperator, {}};
  ada.pose.marker = Vector3d(1, 0, 1);
  const MemberInfo bob{2, "bob", flockxr::session::Role::kSpectator, {}};
  const auto frame = encode_members({ada, bob});
  CHECK(server_message_of(frame) == ServerMessage::kMembers);
  const auto* members = fb::GetEnvelope(frame->data())->message_as_Members()->members();
  REQUIRE(members->size() == 2);
  CHECK(members->Get(0)->name()->str() == "ada");
  REQUIRE(members->Get(0)->marker() != nullptr);
  CHECK(members->Get(0)->marker()->x() == 1.0f);
  CHECK(members->Get(1)->marker() == nullptr);
  CHECK(members->Get(1)->head_position() == nullptr);
  CHECK(members->Get(1)->role() == fb::Role::Spectator);
}

namespace {

std::vector<std::uint8_t> from_hex(const std::string& hex) {
  std::vector<std::uint8_t> out;
  for (std::size_t i = 0; i + 1 < hex.size(); i += 2) out.push_back(static_cast<std::uint8_t>(std::stoi(hex.substr(i, 2), nullptr, 16)));
  return out;
}

/// An envelope whose union type is `type` and whose message table is absent.
std::vector<std::uint8_t> envelope_without_table(fb::Message type) {
  flatbuffers::FlatBufferBuilder b;
  fb::EnvelopeBuilder e(b);
  e.add_message_type(type);
  fb::FinishEnvelopeBuffer(b, e.Finish());
  return {b.GetBufferPointer(), b.GetBufferPointer() + b.GetSize()};
}

}  // namespace

TEST_CASE("the 24-byte hello without its table (issue 11) is refused, not dereferenced") {
  const auto frame = from_hex("100000004658523108000800000007000800000000000001");
  REQUIRE(frame.size() == 24);
  // The Verifier lets it through: the decoder must check the table itself.
  flatbuffers::Verifier verifier(frame.data(), frame.size());
  REQUIRE(fb::VerifyEnvelopeBuffer(verifier));
  REQUIRE(fb::GetEnvelope(frame.data())->message_type() == fb::Message::Hello);
  const auto r = decode_client_frame(frame);
  REQUIRE_FALSE(r.ok());
  CHECK(r.error().code == ErrorCode::kBadFrame);
  CHECK(r.error().reason == "the envelope holds no table for its Hello message");
}

TEST_CASE("every union member with its table absent decodes to an error with a reason") {
  for (auto type = static_cast<int>(fb::Message::MIN) + 1; type <= static_cast<int>(fb::Message::MAX); ++type) {
    const auto message = static_cast<fb::Message>(type);
    CAPTURE(fb::EnumNameMessage(message));
    const auto r = decode_client_frame(envelope_without_table(message));
    REQUIRE_FALSE(r.ok());
    CHECK(r.error().code == ErrorCode::kBadFrame);
    CHECK(r.error().reason.find(fb::EnumNameMessage(message)) != std::string::npos);
  }
  const auto beyond = decode_client_frame(envelope_without_table(static_cast<fb::Message>(200)));
  REQUIRE_FALSE(beyond.ok());
  CHECK(beyond.error().reason == "the envelope holds no table for its unknown type 200 message");
}

TEST_CASE("client tables whose nested structs are absent are refused or read as absent") {
  flatbuffers::FlatBufferBuilder u;
  fb::FinishEnvelopeBuffer(u, fb::CreateEnvelope(u, kProtocolVersion, fb::Message::UserTarget, fb::CreateUserTarget(u, 1).Union()));
  auto r = decode_client_frame({u.GetBufferPointer(), u.GetSize()});
  REQUIRE_FALSE(r.ok());
  CHECK(r.error().reason == "user_target.position is missing");

  flatbuffers::FlatBufferBuilder g;
  fb::FinishEnvelopeBuffer(g, fb::CreateEnvelope(g, kProtocolVersion, fb::Message::FinalGoal, fb::CreateFinalGoal(g, 1).Union()));
  r = decode_client_frame({g.GetBufferPointer(), g.GetSize()});
  REQUIRE_FALSE(r.ok());
  CHECK(r.error().reason == "final_goal.position is missing");

  flatbuffers::FlatBufferBuilder h;
  fb::FinishEnvelopeBuffer(h, fb::CreateEnvelope(h, kProtocolVersion, fb::Message::Hello, fb::CreateHello(h).Union()));
  r = decode_client_frame({h.GetBufferPointer(), h.GetSize()});
  REQUIRE(r.ok());  // no strings: empty session, token and name, refused later by the session
  CHECK(std::get<Hello>(r.message()).session.empty());

  flatbuffers::FlatBufferBuilder p;
  fb::FinishEnvelopeBuffer(p, fb::CreateEnvelope(p, kProtocolVersion, fb::Message::MemberPose, fb::CreateMemberPose(p).Union()));
  r = decode_client_frame({p.GetBufferPointer(), p.GetSize()});
  REQUIRE(r.ok());
  CHECK_FALSE(std::get<MemberPose>(r.message()).head.has_value());
}
