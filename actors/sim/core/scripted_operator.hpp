#pragma once

#include <Eigen/Core>

#include <vector>

namespace flockxr::sim {

/// One stop of the scripted marker.
struct MarkerWaypoint {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();  ///< [m]
  double speed_mps = 0.3;                        ///< marker speed on the way here [m/s], > 0
  double hold_s = 0.0;                           ///< pause here before the next one [s]
};

/// A person dragging the marker: it starts on the barycentre, waits `start_delay_s`, then
/// moves through the waypoints; like a hand on a leash it waits whenever it is more than
/// `leash_m` ahead of the team's barycentre.
struct OperatorScript {
  std::vector<MarkerWaypoint> waypoints;
  double start_delay_s = 2.0;
  double leash_m = 1.0;
};

/// The scripted operator of the experiment and of headless clients.
class ScriptedOperator {
 public:
  explicit ScriptedOperator(OperatorScript script) : script_(std::move(script)) {}

  /// Advances by `dt_s` [s] given the team's barycentre [m]; returns the marker position.
  /// The first call puts the marker on the barycentre.
  const Eigen::Vector3d& update(double dt_s, const Eigen::Vector3d& p_bar);

  const Eigen::Vector3d& position() const { return p_; }
  /// Marker velocity over the last update [m/s].
  const Eigen::Vector3d& velocity() const { return v_; }
  /// True once the last waypoint was reached.
  bool finished() const { return next_ >= script_.waypoints.size(); }

 private:
  OperatorScript script_;
  Eigen::Vector3d p_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_ = Eigen::Vector3d::Zero();
  bool started_ = false;
  double clock_s_ = 0.0;
  double hold_left_s_ = 0.0;
  std::size_t next_ = 0;
};

}  // namespace flockxr::sim
