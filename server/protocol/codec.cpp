#include "protocol/codec.hpp"

#include "flockxr_generated.h"

#include <cmath>
#include <string>

namespace flockxr::protocol {
namespace fb = flockxr::wire;

namespace {

ProtocolError refuse(ErrorCode code, std::string reason) { return {code, std::move(reason)}; }

/// The schema's name of a union type, or "unknown type N" beyond the schema's last one.
std::string message_name(fb::Message type) {
  if (type > fb::Message::MAX) return "unknown type " + std::to_string(static_cast<unsigned>(type));
  return fb::EnumNameMessage(type);
}

/// A Vec3 that is present, finite and within the limit, or the reason it is not.
bool read_vec3(const fb::Vec3* v, const char* field, double limit, Eigen::Vector3d& out, ProtocolError& error) {
  if (v == nullptr) {
    error = refuse(ErrorCode::kInvalidValue, std::string(field) + " is missing");
    return false;
  }
  out = Eigen::Vector3d(v->x(), v->y(), v->z());
  if (!out.allFinite()) {
    error = refuse(ErrorCode::kInvalidValue, std::string(field) + " is not finite");
    return false;
  }
  if (out.cwiseAbs().maxCoeff() > limit) {
    error = refuse(ErrorCode::kInvalidValue,
                   std::string(field) + " is beyond +-" + std::to_string(static_cast<int>(limit)) + " m");
    return false;
  }
  return true;
}

bool read_string(const flatbuffers::String* s, const char* field, std::size_t limit, std::string& out,
                 ProtocolError& error) {
  if (s == nullptr) {
    out.clear();
    return true;
  }
  if (s->size() > limit) {
    error = refuse(ErrorCode::kInvalidValue, std::string(field) + " is longer than " + std::to_string(limit) + " bytes");
    return false;
  }
  out.assign(s->c_str(), s->size());
  return true;
}

DecodedFrame decode_message(const fb::Envelope& envelope, const DecodeLimits& limits) {
  ProtocolError error;
  const double lim = limits.max_abs_coordinate_m;
  // The Verifier accepts a union whose type is set and whose table is absent: every
  // message_as_X() below may only be read once the table is known to be there.
  if (envelope.message_type() != fb::Message::NONE && envelope.message() == nullptr)
    return {refuse(ErrorCode::kBadFrame, "the envelope holds no table for its " + message_name(envelope.message_type()) + " message")};
  switch (envelope.message_type()) {
    case fb::Message::Hello: {
      const auto* m = envelope.message_as_Hello();
      Hello out;
      out.protocol_version = m->protocol_version();
      const auto role = static_cast<std::int8_t>(m->role());
      if (role < 0 || role > 2) return {refuse(ErrorCode::kInvalidValue, "hello.role is not a known role")};
      out.role = static_cast<session::Role>(role);
      if (!read_string(m->session(), "hello.session", limits.max_string_bytes, out.session, error) ||
          !read_string(m->token(), "hello.token", limits.max_string_bytes, out.token, error) ||
          !read_string(m->name(), "hello.name", limits.max_string_bytes, out.name, error))
        return {error};
      return {ClientMessage{out}};
    }
    case fb::Message::TakeControl: {
      const auto* m = envelope.message_as_TakeControl();
      const auto action = static_cast<std::int8_t>(m->action());
      if (action < 0 || action > 6) return {refuse(ErrorCode::kInvalidValue, "take_control.action is not a known action")};
      return {ClientMessage{TakeControl{static_cast<ControlAction>(action), m->epoch(), m->target_member()}}};
    }
    case fb::Message::UserTarget: {
      const auto* m = envelope.message_as_UserTarget();
      UserTarget out;
      out.epoch = m->epoch();
      if (!read_vec3(m->position(), "user_target.position", lim, out.position, error)) return {error};
      if (m->velocity() != nullptr && !read_vec3(m->velocity(), "user_target.velocity", lim, out.velocity, error))
        return {error};
      return {ClientMessage{out}};
    }
    case fb::Message::FinalGoal: {
      const auto* m = envelope.message_as_FinalGoal();
      FinalGoal out;
      out.epoch = m->epoch();
      if (!read_vec3(m->position(), "final_goal.position", lim, out.position, error)) return {error};
      return {ClientMessage{out}};
    }
    case fb::Message::Ping: {
      const auto* m = envelope.message_as_Ping();
      if (!std::isfinite(m->client_time_s())) return {refuse(ErrorCode::kInvalidValue, "ping.client_time_s is not finite")};
      return {ClientMessage{Ping{m->nonce(), m->client_time_s()}}};
    }
    case fb::Message::MemberPose: {
      const auto* m = envelope.message_as_MemberPose();
      MemberPose out;
      if (m->head_position() != nullptr || m->head_orientation() != nullptr) {
        HeadPose head;
        if (!read_vec3(m->head_position(), "member_pose.head_position", lim, head.position, error)) return {error};
        const auto* q = m->head_orientation();
        if (q == nullptr) return {refuse(ErrorCode::kInvalidValue, "member_pose.head_orientation is missing")};
        head.orientation = Eigen::Vector4d(q->x(), q->y(), q->z(), q->w());
        if (!head.orientation.allFinite() || std::abs(head.orientation.norm() - 1.0) > 0.01)
          return {refuse(ErrorCode::kInvalidValue, "member_pose.head_orientation is not a unit quaternion")};
        out.head = head;
      }
      if (m->marker() != nullptr) {
        Eigen::Vector3d marker;
        if (!read_vec3(m->marker(), "member_pose.marker", lim, marker, error)) return {error};
        out.marker = marker;
      }
      return {ClientMessage{out}};
    }
    case fb::Message::DroneAction: {
      const auto* m = envelope.message_as_DroneAction();
      DroneAction out;
      const auto action = static_cast<std::int8_t>(m->action());
      if (action < 0 || action > 3) return {refuse(ErrorCode::kInvalidValue, "drone_action.action is not a known action")};
      out.action = static_cast<DroneActionKind>(action);
      if (!read_string(m->drone_id(), "drone_action.drone_id", limits.max_string_bytes, out.drone_id, error)) return {error};
      if (out.drone_id.empty()) return {refuse(ErrorCode::kInvalidValue, "drone_action.drone_id is missing")};
      return {ClientMessage{out}};
    }
    case fb::Message::ReplayControl: {
      const auto* m = envelope.message_as_ReplayControl();
      const auto action = static_cast<std::int8_t>(m->action());
      if (action < 0 || action > 3) return {refuse(ErrorCode::kInvalidValue, "replay_control.action is not a known action")};
      ReplayControl out{static_cast<ReplayAction>(action), m->position_s(), m->speed()};
      if (!std::isfinite(out.position_s) || out.position_s < 0.0)
        return {refuse(ErrorCode::kInvalidValue, "replay_control.position_s is not a finite time from the start")};
      if (out.action == ReplayAction::kSetSpeed && !(out.speed >= kMinReplaySpeed && out.speed <= kMaxReplaySpeed))
        return {refuse(ErrorCode::kInvalidValue, "replay_control.speed is not within 0.25 to 4")};
      return {ClientMessage{out}};
    }
    case fb::Message::NONE:
      return {refuse(ErrorCode::kBadFrame, "the envelope holds no message")};
    default:
      if (envelope.message_type() > fb::Message::MAX)
        return {refuse(ErrorCode::kUnknownType, "message " + message_name(envelope.message_type()) + " is not in the schema")};
      return {refuse(ErrorCode::kUnknownType, "message type " + message_name(envelope.message_type()) +
                                                  " is sent by the server, not accepted from clients")};
  }
}

fb::Vec3 vec3(const Eigen::Vector3d& v) {
  return fb::Vec3(static_cast<float>(v.x()), static_cast<float>(v.y()), static_cast<float>(v.z()));
}

template <typename T>
Frame finish(flatbuffers::FlatBufferBuilder& b, fb::Message type, flatbuffers::Offset<T> message) {
  const auto envelope = fb::CreateEnvelope(b, kProtocolVersion, type, message.Union());
  fb::FinishEnvelopeBuffer(b, envelope);
  return std::make_shared<const std::vector<std::uint8_t>>(b.GetBufferPointer(), b.GetBufferPointer() + b.GetSize());
}

std::vector<fb::VoxelKey> keys(const std::vector<map::VoxelKey>& in) {
  std::vector<fb::VoxelKey> out;
  out.reserve(in.size());
  for (const auto& k : in) out.emplace_back(k.x, k.y, k.z);
  return out;
}

}  // namespace

DecodedFrame decode_client_frame(std::span<const std::uint8_t> bytes, const DecodeLimits& limits) {
  if (bytes.size() > limits.max_frame_bytes)
    return {refuse(ErrorCode::kOversized, "frame of " + std::to_string(bytes.size()) + " bytes exceeds the limit of " +
                                              std::to_string(limits.max_frame_bytes))};
  if (bytes.size() < 8 || !fb::EnvelopeBufferHasIdentifier(bytes.data()))
    return {refuse(ErrorCode::kBadFrame, "not a FlockXR envelope (identifier FXR1 missing)")};
  flatbuffers::Verifier verifier(bytes.data(), bytes.size(), /*max_depth=*/16, /*max_tables=*/256);
  if (!fb::VerifyEnvelopeBuffer(verifier))
    return {refuse(ErrorCode::kBadFrame, "the envelope failed verification (truncated or corrupt)")};
  const fb::Envelope* envelope = fb::GetEnvelope(bytes.data());
  if (envelope->protocol_version() != kProtocolVersion)
    return {refuse(ErrorCode::kVersionMismatch, "protocol version " + std::to_string(envelope->protocol_version()) +
                                                    " is not the server's " + std::to_string(kProtocolVersion))};
  return decode_message(*envelope, limits);
}

ServerMessage server_message_of(const Frame& frame) {
  if (!frame || frame->size() < 8) return ServerMessage::kOther;
  switch (fb::GetEnvelope(frame->data())->message_type()) {
    case fb::Message::Welcome: return ServerMessage::kWelcome;
    case fb::Message::TeamState: return ServerMessage::kTeamState;
    case fb::Message::OccupancySnapshot: return ServerMessage::kSnapshot;
    case fb::Message::OccupancyDelta: return ServerMessage::kDelta;
    case fb::Message::FinalGoal: return ServerMessage::kFinalGoal;
    case fb::Message::PlanPath: return ServerMessage::kPlan;
    case fb::Message::ControlStatus: return ServerMessage::kControlStatus;
    case fb::Message::Error: return ServerMessage::kError;
    case fb::Message::Pong: return ServerMessage::kPong;
    case fb::Message::Members: return ServerMessage::kMembers;
    case fb::Message::DroneReport: return ServerMessage::kDroneReport;
    case fb::Message::ReplayStatus: return ServerMessage::kReplayStatus;
    default: return ServerMessage::kOther;
  }
}

Frame encode_welcome(const Welcome& m) {
  flatbuffers::FlatBufferBuilder b(128);
  const auto session = b.CreateString(m.session);
  return finish(b, fb::Message::Welcome,
                fb::CreateWelcome(b, kProtocolVersion, session, static_cast<fb::Role>(m.role), m.member_id, m.server_time_s));
}

Frame encode_team_state(const TeamState& m) {
  flatbuffers::FlatBufferBuilder b(256 + 96 * m.drones.size());
  std::vector<flatbuffers::Offset<fb::RobotOdom>> drones;
  drones.reserve(m.drones.size());
  for (const auto& d : m.drones) {
    const auto id = b.CreateString(d.id);
    const fb::Vec3 p = vec3(d.position), v = vec3(d.velocity);
    drones.push_back(fb::CreateRobotOdom(b, id, &p, &v, static_cast<float>(d.yaw_rad), d.lost));
  }
  std::vector<fb::Vec3> commanded;
  for (const auto& c : m.commanded) commanded.push_back(vec3(c));
  const auto drone_vec = b.CreateVector(drones);
  const auto commanded_vec = b.CreateVectorOfStructs(commanded);
  const fb::Vec3 bar = vec3(m.barycenter), pc = vec3(m.migration_point), f = vec3(m.user_force_n);
  return finish(b, fb::Message::TeamState, fb::CreateTeamState(b, m.time_s, m.stamp_s, &bar, &pc, &f, drone_vec, commanded_vec));
}

Frame encode_snapshot(std::uint64_t version, double resolution_m, const std::vector<map::VoxelKey>& voxels) {
  flatbuffers::FlatBufferBuilder b(64 + 6 * voxels.size());
  const auto v = b.CreateVectorOfStructs(keys(voxels));
  return finish(b, fb::Message::OccupancySnapshot,
                fb::CreateOccupancySnapshot(b, version, static_cast<float>(resolution_m), v));
}

Frame encode_delta(const map::MapDelta& d, double resolution_m) {
  flatbuffers::FlatBufferBuilder b(64 + 6 * (d.added.size() + d.removed.size()));
  const auto added = b.CreateVectorOfStructs(keys(d.added));
  const auto removed = b.CreateVectorOfStructs(keys(d.removed));
  return finish(b, fb::Message::OccupancyDelta,
                fb::CreateOccupancyDelta(b, d.from_version, d.to_version, static_cast<float>(resolution_m), added, removed));
}

Frame encode_plan(const PlanPath& m) {
  flatbuffers::FlatBufferBuilder b(64 + 12 * m.points.size());
  std::vector<fb::Vec3> points;
  for (const auto& p : m.points) points.push_back(vec3(p));
  const auto pts = b.CreateVectorOfStructs(points);
  const auto status = b.CreateString(m.status);
  return finish(b, fb::Message::PlanPath, fb::CreatePlanPath(b, m.version, m.time_s, pts, status));
}

Frame encode_control_status(const ControlStatus& m) {
  flatbuffers::FlatBufferBuilder b(128);
  const auto name = b.CreateString(m.holder_name);
  const auto& l = m.lease;
  return finish(b, fb::Message::ControlStatus,
                fb::CreateControlStatus(b, l.holder.has_value(), l.holder.value_or(0), name, l.epoch,
                                        l.takeover_requester.has_value(), l.takeover_requester.value_or(0)));
}

Frame encode_final_goal(const FinalGoal& m) {
  flatbuffers::FlatBufferBuilder b(64);
  const fb::Vec3 p = vec3(m.position);
  return finish(b, fb::Message::FinalGoal, fb::CreateFinalGoal(b, m.epoch, &p));
}

Frame encode_error(const ProtocolError& e) {
  flatbuffers::FlatBufferBuilder b(128);
  const auto reason = b.CreateString(e.reason);
  return finish(b, fb::Message::Error, fb::CreateError(b, static_cast<fb::ErrorCode>(e.code), reason));
}

Frame encode_drone_report(const DroneReport& m) {
  flatbuffers::FlatBufferBuilder b(128);
  const auto id = b.CreateString(m.drone_id);
  const auto text = b.CreateString(m.text);
  return finish(b, fb::Message::DroneReport, fb::CreateDroneReport(b, id, m.time_s, text));
}

Frame encode_replay_status(const ReplayStatus& m) {
  flatbuffers::FlatBufferBuilder b(128);
  const auto name = b.CreateString(m.recording);
  return finish(b, fb::Message::ReplayStatus,
                fb::CreateReplayStatus(b, name, m.start_unix_s, m.duration_s, m.position_s, m.session_time_s, m.playing,
                                       static_cast<float>(m.speed)));
}

Frame encode_pong(const Pong& m) {
  flatbuffers::FlatBufferBuilder b(64);
  return finish(b, fb::Message::Pong, fb::CreatePong(b, m.nonce, m.client_time_s, m.server_time_s));
}

namespace {

/// The pose fields of a MemberPose or MemberInfo, built before the table starts.
struct PoseStructs {
  std::optional<fb::Vec3> head_position, marker;
  std::optional<fb::Quat> head_orientation;
  explicit PoseStructs(const MemberPose& p) {
    if (p.head) {
      head_position = vec3(p.head->position);
      const auto& q = p.head->orientation;
      head_orientation = fb::Quat(static_cast<float>(q.x()), static_cast<float>(q.y()), static_cast<float>(q.z()),
                                  static_cast<float>(q.w()));
    }
    if (p.marker) marker = vec3(*p.marker);
  }
  template <typename T>
  static const T* ptr(const std::optional<T>& v) { return v ? &*v : nullptr; }
};

}  // namespace

Frame encode_members(const std::vector<MemberInfo>& members) {
  flatbuffers::FlatBufferBuilder b(64 + 96 * members.size());
  std::vector<flatbuffers::Offset<fb::MemberInfo>> infos;
  infos.reserve(members.size());
  for (const auto& m : members) {
    const auto name = b.CreateString(m.name);
    const PoseStructs pose(m.pose);
    infos.push_back(fb::CreateMemberInfo(b, m.member_id, name, static_cast<fb::Role>(m.role), PoseStructs::ptr(pose.head_position),
                                         PoseStructs::ptr(pose.head_orientation), PoseStructs::ptr(pose.marker)));
  }
  const auto list = b.CreateVector(infos);
  return finish(b, fb::Message::Members, fb::CreateMembers(b, list));
}

namespace {

/// The envelope of a client message, built into `b` (not finished).
flatbuffers::Offset<fb::Envelope> build_client_envelope(flatbuffers::FlatBufferBuilder& b, const ClientMessage& message) {
  const auto envelope = [&](fb::Message type, auto table) { return fb::CreateEnvelope(b, kProtocolVersion, type, table.Union()); };
  return std::visit(
      [&](const auto& m) -> flatbuffers::Offset<fb::Envelope> {
        using T = std::decay_t<decltype(m)>;
        if constexpr (std::is_same_v<T, Hello>) {
          const auto session = b.CreateString(m.session), token = b.CreateString(m.token), name = b.CreateString(m.name);
          return envelope(fb::Message::Hello,
                          fb::CreateHello(b, m.protocol_version, session, static_cast<fb::Role>(m.role), token, name));
        } else if constexpr (std::is_same_v<T, TakeControl>) {
          return envelope(fb::Message::TakeControl,
                          fb::CreateTakeControl(b, static_cast<fb::ControlAction>(m.action), m.epoch, m.target_member));
        } else if constexpr (std::is_same_v<T, UserTarget>) {
          const fb::Vec3 p = vec3(m.position), v = vec3(m.velocity);
          return envelope(fb::Message::UserTarget, fb::CreateUserTarget(b, m.epoch, &p, &v));
        } else if constexpr (std::is_same_v<T, FinalGoal>) {
          const fb::Vec3 p = vec3(m.position);
          return envelope(fb::Message::FinalGoal, fb::CreateFinalGoal(b, m.epoch, &p));
        } else if constexpr (std::is_same_v<T, MemberPose>) {
          const PoseStructs pose(m);
          return envelope(fb::Message::MemberPose,
                          fb::CreateMemberPose(b, PoseStructs::ptr(pose.head_position), PoseStructs::ptr(pose.head_orientation),
                                               PoseStructs::ptr(pose.marker)));
        } else if constexpr (std::is_same_v<T, DroneAction>) {
          const auto id = b.CreateString(m.drone_id);
          return envelope(fb::Message::DroneAction, fb::CreateDroneAction(b, id, static_cast<fb::DroneActionKind>(m.action)));
        } else if constexpr (std::is_same_v<T, ReplayControl>) {
          return envelope(fb::Message::ReplayControl, fb::CreateReplayControl(b, static_cast<fb::ReplayAction>(m.action),
                                                                              m.position_s, static_cast<float>(m.speed)));
        } else {
          return envelope(fb::Message::Ping, fb::CreatePing(b, m.nonce, m.client_time_s));
        }
      },
      message);
}

}  // namespace

Frame encode_client(const ClientMessage& message) {
  flatbuffers::FlatBufferBuilder b(128);
  fb::FinishEnvelopeBuffer(b, build_client_envelope(b, message));
  return std::make_shared<const std::vector<std::uint8_t>>(b.GetBufferPointer(), b.GetBufferPointer() + b.GetSize());
}

std::vector<std::uint8_t> encode_recorded_command(const RecordedCommand& c) {
  flatbuffers::FlatBufferBuilder b(192);
  const auto name = b.CreateString(c.member_name);
  const auto refusal = b.CreateString(c.refusal);
  const auto command = build_client_envelope(b, c.command);
  b.Finish(fb::CreateRecordedCommand(b, c.member_id, static_cast<fb::Role>(c.role), name, c.accepted, refusal, command));
  return {b.GetBufferPointer(), b.GetBufferPointer() + b.GetSize()};
}

}  // namespace flockxr::protocol
