#pragma once

#include "common/core/result.hpp"
#include "metrics.hpp"
#include "sim/scenario/scenario.hpp"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace flockxr::client {

/// The experiment's run log built from what a client sees over the wire (TeamState frames),
/// so that a run through the real server gives the same Table II metrics as the offline
/// experiment (`flockxr-experiment`). Distances to obstacles are to the scenario's true
/// geometry, as there. Pure: no socket, no flatbuffers.
class RunRecorder {
 public:
  /// Keeps a reference: `scenario` must outlive the recorder.
  explicit RunRecorder(const sim::Scenario& scenario);
  explicit RunRecorder(sim::Scenario&&) = delete;

  /// One team state while the operator holds control: `time_s` the team's clock [s], the
  /// drones' positions, barycentre, migration point and marker [m], |F_usr| [N].
  void add(double time_s, const std::vector<Eigen::Vector3d>& drones, const Eigen::Vector3d& p_bar,
           const Eigen::Vector3d& p_c, const Eigen::Vector3d& marker, double user_force_n);

  bool reached_goal() const { return log_.reached_goal; }
  std::size_t samples() const { return log_.samples.size(); }

  /// The metrics of the run so far (the run's duration as time to goal when not reached).
  experiment::Metrics metrics() const;

  /// Writes `metric,value` rows (the names of table.csv), or fails (kIo) naming the file.
  Result<void> write_csv(const std::string& path) const;

 private:
  const sim::Scenario& scenario_;
  experiment::RunLog log_;
  double start_s_ = -1.0;
};

}  // namespace flockxr::client
