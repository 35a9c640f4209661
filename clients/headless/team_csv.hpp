#pragma once

#include "common/core/result.hpp"
#include "protocol/messages.hpp"

#include <Eigen/Core>

#include <fstream>
#include <string>

namespace flockxr::client {

/// --record: one row per TeamState, `t_s,bar_x,bar_y,bar_z,pc_x,pc_y,pc_z,user_force_n,
/// marker_x,marker_y,marker_z`: the team's clock [s], barycentre and migration point [m],
/// |F_usr| [N] and the member's marker [m] (6 significant digits).
class TeamCsv {
 public:
  /// Creates `path` and writes the header; the error when it cannot be written.
  static Result<TeamCsv> open(const std::string& path);

  void write(const protocol::TeamState& team, const Eigen::Vector3d& marker);

 private:
  explicit TeamCsv(std::ofstream out) : out_(std::move(out)) {}
  std::ofstream out_;
};

/// --record-drones: one row per drone of every TeamState, `wall_s,time_s,age_ms,id,x,y,z,lost`:
/// arrival [s, system clock], the team's clock [s], arrival minus the team state's newest drone
/// sample stamp (both on this machine's monotonic clock) [ms], the drone's id, position [m] and
/// 1 when lost (15 significant digits).
class DroneCsv {
 public:
  /// Creates `path` and writes the header; the error when it cannot be written.
  static Result<DroneCsv> open(const std::string& path);

  /// `wall_s`: the arrival [s since 1970]; `age_ms`: arrival minus team.stamp_s [ms].
  void write(const protocol::TeamState& team, double wall_s, double age_ms);

 private:
  explicit DroneCsv(std::ofstream out) : out_(std::move(out)) {}
  std::ofstream out_;
};

}  // namespace flockxr::client
