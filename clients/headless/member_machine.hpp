#pragma once

#include "protocol/server_frames.hpp"
#include "sim/core/marker_operator.hpp"
#include "sim/scenario/scenario.hpp"

#include <Eigen/Core>

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace flockxr::client {

/// What a headless member is to do in its session.
struct MemberPlan {
  protocol::Hello hello;                             ///< sent on every connection
  std::string role_name = "spectator";               ///< the role as the "joined" line names it
  bool take_control = false;                         ///< acquire control after every join and keep it alive
  std::vector<protocol::DroneAction> drone_actions;  ///< asked after every join, in order
  bool quiet = false;                                ///< no control lines, no status lines
};

/// What one step of the member asks of its caller.
struct Reaction {
  std::vector<protocol::ClientMessage> send;  ///< for the server, in order
  std::vector<std::string> lines;             ///< for stdout, in order (without the newline)
};

/// The frames a member saw and what it did (for the summary).
struct MemberCounts {
  std::size_t frames = 0;       ///< every frame received
  std::size_t bad_frames = 0;   ///< of them, refused by decode_server_frame
  std::size_t team_states = 0;
  std::size_t errors = 0;       ///< Error frames
  std::size_t voxels = 0;       ///< the map as the snapshot and deltas made it
};

/// A headless member of a session as a state machine: what it does on each frame of the server
/// (join, take control, keep it alive, play the scenario's operator's marker on the plan, stop at
/// the goal) and as time passes. No socket and no clock of its own: it is given the decoded
/// frames and the time, and answers with the messages to send and the lines to print.
class MemberMachine {
 public:
  using Clock = std::chrono::steady_clock;
  /// How often control is kept alive while held.
  static constexpr std::chrono::milliseconds kKeepAlivePeriod{500};
  /// How often a status line is printed (unless quiet).
  static constexpr std::chrono::seconds kStatusPeriod{1};

  /// `script`: the scenario whose own operator (sim::scenario_operator: its script, or the
  /// operator model when it has none) moves the marker while the member holds control, and
  /// whose goal ends the run (none: no marker); kept by reference, it must outlive the machine. `start`: the run's start, the origin of the status lines' time.
  MemberMachine(MemberPlan plan, const sim::Scenario* script, Clock::time_point start);
  MemberMachine(MemberPlan, sim::Scenario&&, Clock::time_point) = delete;

  /// What to send first on every new connection.
  const protocol::Hello& hello() const { return plan_.hello; }

  /// One frame that decode_server_frame accepted.
  Reaction on_frame(const protocol::ServerFrame& frame);
  /// One frame that decode_server_frame refused: counted, nothing else.
  void on_bad_frame();
  /// Time passed (`now` on the clock of `start`): the keep-alive every kKeepAlivePeriod while
  /// holding control, a status line every kStatusPeriod unless quiet.
  Reaction on_time(Clock::time_point now);
  /// The connection dropped: control went with it, and the next Welcome is a new join.
  void on_connection_lost();
  /// Leaving: the release of control when it is held.
  Reaction on_leave() const;

  bool joined() const { return joined_; }
  bool holding() const { return holding_; }
  std::uint64_t member_id() const { return member_; }
  std::uint64_t epoch() const { return epoch_; }
  /// The team reached the script's goal (within its tolerance) while the member held control.
  bool reached_goal() const { return reached_; }
  /// The server refused the hello: an Unauthorized or VersionMismatch Error before the Welcome.
  const std::optional<protocol::ProtocolError>& refusal() const { return refusal_; }
  /// True when the last TeamState moved the marker (a script, control held).
  bool marker_moved() const { return marker_moved_; }
  /// The marker p_u [m] (zero until the script first moved it).
  const Eigen::Vector3d& marker() const { return marker_; }
  /// The plan last received [m].
  const std::vector<Eigen::Vector3d>& plan() const { return plan_points_; }
  const MemberCounts& counts() const { return counts_; }

  /// The summary line: frames, errors, `reconnections`, the map, and how the run ended (the
  /// goal, a refusal, the server's close when `closed`, or the time).
  std::string summary(std::size_t reconnections, bool closed) const;

 private:
  Reaction on_welcome(const protocol::Welcome& w);
  Reaction on_team_state(const protocol::TeamState& t);
  Reaction on_control_status(const protocol::ControlStatus& s);
  Reaction on_error(const protocol::ProtocolError& e);

  MemberPlan plan_;
  const sim::Scenario* script_;
  std::unique_ptr<sim::MarkerOperator> person_;
  Clock::time_point start_, next_keep_alive_, next_status_;
  bool joined_ = false, holding_ = false, reached_ = false, marker_moved_ = false;
  std::uint64_t member_ = 0, epoch_ = 0;
  std::optional<protocol::ProtocolError> refusal_;
  std::vector<Eigen::Vector3d> plan_points_;
  Eigen::Vector3d bar_ = Eigen::Vector3d::Zero(), marker_ = Eigen::Vector3d::Zero();
  double last_team_t_ = -1.0;
  std::string last_control_;
  MemberCounts counts_;
};

/// The point of `plan` `lead_m` [m] ahead of the plan's point nearest to `p` [m]: the first
/// point from that nearest one on at least `lead_m` from it in a straight line
/// (admittance::point_ahead), or the plan's end; none for an empty plan.
std::optional<Eigen::Vector3d> plan_point(const std::vector<Eigen::Vector3d>& plan, const Eigen::Vector3d& p, double lead_m);

}  // namespace flockxr::client
