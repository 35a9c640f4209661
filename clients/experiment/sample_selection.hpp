#pragma once

// Which team states of a recorded session are the samples of its run, chosen exactly as
// `flockxr-client --script ... --metrics` chooses them over the wire (clients/headless/main.cpp):
// every TeamState while control is held, until the first whose barycentre is within the
// scenario's goal tolerance of the goal (that one included). Pure: decoded frames in, samples
// out; no file, no flatbuffers.

#include "protocol/messages.hpp"

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <variant>
#include <vector>

namespace flockxr::experiment {

/// A member's user_target as a recording keeps it (topic /flockxr/commands).
struct RecordedUserTarget {
  std::uint64_t member_id = 0;
  bool accepted = false;                               ///< the session moved the team's marker there
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< the marker p_u [m]
};

/// What the selection reads of a recording, one message at a time in the order the session
/// acted (the recording's file order).
using RecordedEvent = std::variant<protocol::ControlStatus, protocol::TeamState, RecordedUserTarget>;

/// One team state taken as a sample of the run: what RunRecorder::add takes.
struct WireSample {
  double time_s = 0.0;                                 ///< the team's clock [s]
  std::vector<Eigen::Vector3d> drones;                 ///< positions [m]
  Eigen::Vector3d p_bar = Eigen::Vector3d::Zero();     ///< barycentre [m]
  Eigen::Vector3d p_c = Eigen::Vector3d::Zero();       ///< migration point [m]
  /// The marker in effect [m]: the holder's last accepted user_target before this team state,
  /// or the barycentre while the holder has sent none.
  Eigen::Vector3d marker = Eigen::Vector3d::Zero();
  double user_force_n = 0.0;                           ///< |F_usr| [N]
  std::uint64_t holder = 0;                            ///< the member holding control
};

/// The selection, fed the recording's messages in order.
class SampleSelector {
 public:
  /// `goal` [m] and `goal_tolerance_m` [m]: the scenario's (Scenario::goal, loop.goal_tolerance_m).
  SampleSelector(const Eigen::Vector3d& goal, double goal_tolerance_m);

  /// Reads one message; returns the sample when it is a team state taken. Nothing is taken
  /// once the goal was reached.
  std::optional<WireSample> feed(const RecordedEvent& event);

  /// True once a team state held under control had its barycentre at the goal.
  bool reached_goal() const { return reached_; }
  /// Team states read so far, and those of them read while control was held.
  std::size_t team_states() const { return team_states_; }
  std::size_t held_team_states() const { return held_team_states_; }
  /// True if any ControlStatus read so far had a holder.
  bool control_ever_held() const { return ever_held_; }

 private:
  Eigen::Vector3d goal_;
  double tolerance_m_;
  std::optional<session::MemberId> holder_;
  std::map<std::uint64_t, Eigen::Vector3d> markers_;  ///< each member's last accepted user_target [m]
  bool reached_ = false;
  bool ever_held_ = false;
  std::size_t team_states_ = 0;
  std::size_t held_team_states_ = 0;
};

/// Every sample of `events` (in order), as SampleSelector takes them.
std::vector<WireSample> select_samples(const std::vector<RecordedEvent>& events, const Eigen::Vector3d& goal,
                                       double goal_tolerance_m);

}  // namespace flockxr::experiment
