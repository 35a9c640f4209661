#include "protocol/server_frames.hpp"

#include "flockxr_generated.h"

#include <optional>
#include <string>

namespace flockxr::protocol {
namespace fb = flockxr::wire;

namespace {

Eigen::Vector3d vec(const fb::Vec3* v) { return v ? Eigen::Vector3d(v->x(), v->y(), v->z()) : Eigen::Vector3d::Zero(); }
std::string str(const flatbuffers::String* s) { return s ? std::string(s->c_str(), s->size()) : std::string(); }

std::vector<Eigen::Vector3d> vecs(const flatbuffers::Vector<const fb::Vec3*>* in) {
  std::vector<Eigen::Vector3d> out;
  if (!in) return out;
  out.reserve(in->size());
  for (const auto* v : *in) out.push_back(vec(v));
  return out;
}

std::vector<map::VoxelKey> keys(const flatbuffers::Vector<const fb::VoxelKey*>* in) {
  std::vector<map::VoxelKey> out;
  if (!in) return out;
  out.reserve(in->size());
  for (const auto* k : *in) out.push_back({k->x(), k->y(), k->z()});
  return out;
}

/// The schema's name of a union type, or "unknown type N" beyond the schema's last one.
std::string message_name(fb::Message type) {
  if (type > fb::Message::MAX) return "unknown type " + std::to_string(static_cast<unsigned>(type));
  return fb::EnumNameMessage(type);
}

/// A role the schema knows, or none.
std::optional<session::Role> role_of(fb::Role role) {
  if (flatbuffers::IsOutRange(role, fb::Role::MIN, fb::Role::MAX)) return std::nullopt;
  return static_cast<session::Role>(role);
}

Error unknown_role(const char* field, fb::Role role) {
  return invalid_input(std::string(field) + " is not a known role (" + std::to_string(static_cast<int>(role)) + ")");
}

Result<ServerFrame> decode_welcome(const fb::Welcome& m) {
  const auto role = role_of(m.role());
  if (!role) return unknown_role("welcome.role", m.role());
  return ServerFrame{Welcome{str(m.session()), *role, m.member_id(), m.server_time_s()}};
}

ServerFrame decode_team_state(const fb::TeamState& m) {
  TeamState out;
  out.time_s = m.time_s();
  out.stamp_s = m.stamp_s();
  out.barycenter = vec(m.barycenter());
  out.migration_point = vec(m.migration_point());
  out.user_force_n = vec(m.user_force());
  if (const auto* drones = m.drones()) {
    out.drones.reserve(drones->size());
    for (const auto* d : *drones)
      out.drones.push_back({str(d->drone_id()), vec(d->position()), vec(d->velocity()), d->yaw_rad(), d->lost()});
  }
  out.commanded = vecs(m.commanded());
  return out;
}

ServerFrame decode_control_status(const fb::ControlStatus& m) {
  ControlStatus out;
  if (m.has_holder()) out.lease.holder = m.holder();
  out.lease.epoch = m.epoch();
  if (m.has_request()) out.lease.takeover_requester = m.takeover_requester();
  out.holder_name = str(m.holder_name());
  return out;
}

Result<ServerFrame> decode_members(const fb::Members& m) {
  Members out;
  if (const auto* members = m.members()) {
    out.members.reserve(members->size());
    for (const auto* info : *members) {
      const auto role = role_of(info->role());
      if (!role) return unknown_role("members.role", info->role());
      MemberInfo member{info->member_id(), str(info->name()), *role, {}};
      // A head is shown only with both its position and its orientation (as wire.ts).
      if (const auto* q = info->head_orientation(); q && info->head_position())
        member.pose.head = HeadPose{vec(info->head_position()), Eigen::Vector4d(q->x(), q->y(), q->z(), q->w())};
      if (info->marker()) member.pose.marker = vec(info->marker());
      out.members.push_back(std::move(member));
    }
  }
  return ServerFrame{std::move(out)};
}

/// The message of a verified envelope of this protocol version.
Result<ServerFrame> decode_message(const fb::Envelope& e) {
  if (e.message_type() == fb::Message::NONE) return invalid_input("the envelope holds no message");
  // The Verifier accepts a union whose type is set and whose table is absent.
  if (e.message() == nullptr)
    return invalid_input("the envelope holds no table for its " + message_name(e.message_type()) + " message");
  switch (e.message_type()) {
    case fb::Message::Welcome: return decode_welcome(*e.message_as_Welcome());
    case fb::Message::TeamState: return decode_team_state(*e.message_as_TeamState());
    case fb::Message::OccupancySnapshot: {
      const auto* m = e.message_as_OccupancySnapshot();
      return ServerFrame{OccupancySnapshot{m->version(), m->resolution_m(), keys(m->voxels())}};
    }
    case fb::Message::OccupancyDelta: {
      const auto* m = e.message_as_OccupancyDelta();
      return ServerFrame{
          OccupancyDelta{m->from_version(), m->to_version(), m->resolution_m(), keys(m->added()), keys(m->removed())}};
    }
    case fb::Message::FinalGoal: {
      const auto* m = e.message_as_FinalGoal();
      return ServerFrame{FinalGoal{m->epoch(), vec(m->position())}};
    }
    case fb::Message::PlanPath: {
      const auto* m = e.message_as_PlanPath();
      return ServerFrame{PlanPath{m->version(), m->time_s(), vecs(m->points()), str(m->status())}};
    }
    case fb::Message::ControlStatus: return decode_control_status(*e.message_as_ControlStatus());
    case fb::Message::Error: {
      const auto* m = e.message_as_Error();
      return ServerFrame{ProtocolError{static_cast<ErrorCode>(m->code()), str(m->reason())}};
    }
    case fb::Message::Pong: {
      const auto* m = e.message_as_Pong();
      return ServerFrame{Pong{m->nonce(), m->client_time_s(), m->server_time_s()}};
    }
    case fb::Message::Members: return decode_members(*e.message_as_Members());
    case fb::Message::DroneReport: {
      const auto* m = e.message_as_DroneReport();
      return ServerFrame{DroneReport{str(m->drone_id()), m->time_s(), str(m->text())}};
    }
    case fb::Message::ReplayStatus: {
      const auto* m = e.message_as_ReplayStatus();
      return ServerFrame{ReplayStatus{str(m->recording()), m->start_unix_s(), m->duration_s(), m->position_s(),
                                      m->session_time_s(), m->playing(), m->speed()}};
    }
    default:
      if (e.message_type() > fb::Message::MAX)
        return Error{ErrorKind::kUnsupported, "message type " + std::to_string(static_cast<unsigned>(e.message_type())) +
                                                  " is beyond this build's schema"};
      return invalid_input("message type " + message_name(e.message_type()) + " is not one the server sends");
  }
}

}  // namespace

Result<ServerFrame> decode_server_frame(std::span<const std::uint8_t> bytes) {
  if (bytes.size() < 8)
    return invalid_input("frame of " + std::to_string(bytes.size()) + " bytes is too short for an envelope");
  if (!fb::EnvelopeBufferHasIdentifier(bytes.data())) return invalid_input("not a FlockXR envelope (identifier FXR1 missing)");
  flatbuffers::Verifier verifier(bytes.data(), bytes.size());
  if (!fb::VerifyEnvelopeBuffer(verifier)) return invalid_input("the envelope failed verification (truncated or corrupt)");
  const fb::Envelope* envelope = fb::GetEnvelope(bytes.data());
  if (envelope->protocol_version() != kProtocolVersion)
    return Error{ErrorKind::kUnsupported, "protocol version " + std::to_string(envelope->protocol_version()) +
                                              ", this build speaks " + std::to_string(kProtocolVersion)};
  return decode_message(*envelope);
}

std::string error_code_name(ErrorCode code) {
  const auto wire = static_cast<fb::ErrorCode>(code);
  if (flatbuffers::IsOutRange(wire, fb::ErrorCode::MIN, fb::ErrorCode::MAX))
    return "code " + std::to_string(static_cast<unsigned>(code));
  return fb::EnumNameErrorCode(wire);
}

}  // namespace flockxr::protocol
