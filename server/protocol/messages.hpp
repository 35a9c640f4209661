#pragma once

#include "common/core/result.hpp"
#include "map/core/change_journal.hpp"
#include "session/core/control_lease.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace flockxr::protocol {

/// The protocol version this build speaks (Envelope.protocol_version).
inline constexpr std::uint16_t kProtocolVersion = 1;

/// Success when a hello of protocol `version` is understood here; otherwise why not (kUnsupported,
/// the reason of a VersionMismatch refusal).
inline Result<void> check_version(std::uint16_t version) {
  if (version == kProtocolVersion) return {};
  return Error{ErrorKind::kUnsupported,
               "protocol version " + std::to_string(version) + " is not the server's " + std::to_string(kProtocolVersion)};
}

/// Error codes on the wire (schema/flockxr.fbs ErrorCode).
enum class ErrorCode : std::uint16_t {
  kBadFrame = 0,
  kUnknownType = 1,
  kVersionMismatch = 2,
  kUnauthorized = 3,
  kNotHolder = 4,
  kStaleEpoch = 5,
  kInvalidValue = 6,
  kOutOfGeofence = 7,
  kRateLimited = 8,
  kOversized = 9,
  kSlowClient = 10,
  kServerShutdown = 11,
  kInternal = 12,
  kTakeoverTimedOut = 13,
};

/// The lease operations of take_control.
enum class ControlAction : std::uint8_t {
  kAcquire = 0,
  kKeepAlive = 1,
  kRelease = 2,
  kRequestTakeover = 3,
  kGrantTakeover = 4,
  kDenyTakeover = 5,
  kForceTake = 6,
};

// What clients send (decoded and validated by decode_client_frame).

struct Hello {
  std::uint16_t protocol_version = kProtocolVersion;
  std::string session;
  session::Role role = session::Role::kSpectator;
  std::string token;
  std::string name;
};

struct TakeControl {
  ControlAction action = ControlAction::kAcquire;
  std::uint64_t epoch = 0;
  std::uint64_t target_member = 0;
};

/// user_target: the marker p_u [m] and its velocity [m/s].
struct UserTarget {
  std::uint64_t epoch = 0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
};

/// final_goal [m].
struct FinalGoal {
  std::uint64_t epoch = 0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
};

struct Ping {
  std::uint64_t nonce = 0;
  double client_time_s = 0.0;
};

/// A member's head (headset or camera) pose [m, unit quaternion x y z w] in frame I.
struct HeadPose {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector4d orientation{0.0, 0.0, 0.0, 1.0};
};

/// member_pose: where a member is and where their marker stands [m], for the others to see.
/// Never moves the team (any role may send it).
struct MemberPose {
  std::optional<HeadPose> head;
  std::optional<Eigen::Vector3d> marker;
};

/// What an admin may ask of a drone's autopilot (schema/flockxr.fbs DroneActionKind).
enum class DroneActionKind : std::uint8_t { kArm = 0, kDisarm = 1, kOffboard = 2, kHold = 3 };

/// drone_action: arm, disarm, offboard or hold for one drone; admins only.
struct DroneAction {
  std::string drone_id;
  DroneActionKind action = DroneActionKind::kHold;
};

/// What a replay's viewer may ask (schema/flockxr.fbs ReplayAction).
enum class ReplayAction : std::uint8_t { kPlay = 0, kPause = 1, kSeek = 2, kSetSpeed = 3 };

/// The replay's speeds a viewer may set (multiples of real time).
inline constexpr double kMinReplaySpeed = 0.25;
inline constexpr double kMaxReplaySpeed = 4.0;

/// replay_control: play, pause, seek to `position_s` [s from the recording's first message] or
/// set `speed` (kMinReplaySpeed to kMaxReplaySpeed); only a replay accepts it.
struct ReplayControl {
  ReplayAction action = ReplayAction::kPause;
  double position_s = 0.0;
  double speed = 1.0;
};

using ClientMessage = std::variant<Hello, TakeControl, UserTarget, FinalGoal, Ping, MemberPose, DroneAction, ReplayControl>;

/// Why a frame was refused: the code and a reason a person can read.
struct ProtocolError {
  ErrorCode code = ErrorCode::kBadFrame;
  std::string reason;
};

/// A decoded client frame, or the error that refused it.
struct DecodedFrame {
  std::variant<ClientMessage, ProtocolError> value;
  bool ok() const { return value.index() == 0; }
  const ClientMessage& message() const { return std::get<0>(value); }
  const ProtocolError& error() const { return std::get<1>(value); }
};

// What the server sends (encoded once, the bytes shared by every client).

/// An encoded frame, shared between the send queues of every client.
using Frame = std::shared_ptr<const std::vector<std::uint8_t>>;

struct DroneState {
  std::string id;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  double yaw_rad = 0.0;
  bool lost = false;
};

struct TeamState {
  double time_s = 0.0;
  double stamp_s = 0.0;  ///< monotonic clock of the newest drone state used [s]
  Eigen::Vector3d barycenter = Eigen::Vector3d::Zero();
  Eigen::Vector3d migration_point = Eigen::Vector3d::Zero();
  Eigen::Vector3d user_force_n = Eigen::Vector3d::Zero();
  std::vector<DroneState> drones;
  std::vector<Eigen::Vector3d> commanded;
};

struct Welcome {
  std::string session;
  session::Role role = session::Role::kSpectator;
  std::uint64_t member_id = 0;
  double server_time_s = 0.0;
};

struct PlanPath {
  std::uint64_t version = 0;
  double time_s = 0.0;
  std::vector<Eigen::Vector3d> points;
  std::string status;
};

struct ControlStatus {
  session::LeaseStatus lease;
  std::string holder_name;
};

/// One member as the others see them (Members frames).
struct MemberInfo {
  std::uint64_t member_id = 0;
  std::string name;
  session::Role role = session::Role::kSpectator;
  MemberPose pose;
};

/// drone_report: what a drone's autopilot answered or reported.
struct DroneReport {
  std::string drone_id;
  double time_s = 0.0;  ///< the session's clock [s]
  std::string text;
};

/// replay_status: where a replay stands (server -> client, in a replay only).
struct ReplayStatus {
  std::string recording;        ///< the recording's file name
  double start_unix_s = 0.0;    ///< wall-clock time of its first message [s since 1970]
  double duration_s = 0.0;      ///< first to last message [s]
  double position_s = 0.0;      ///< where the replay stands [s from the first message]
  double session_time_s = 0.0;  ///< the recorded session's clock there [s]
  bool playing = false;
  double speed = 1.0;           ///< multiple of real time
};

/// A command a member sent that changes the session, as a recording keeps it.
struct RecordedCommand {
  std::uint64_t member_id = 0;
  session::Role role = session::Role::kSpectator;
  std::string member_name;
  bool accepted = false;
  std::string refusal;  ///< why it was refused; empty when accepted
  ClientMessage command;
};

struct Pong {
  std::uint64_t nonce = 0;
  double client_time_s = 0.0;
  double server_time_s = 0.0;
};

}  // namespace flockxr::protocol
