#pragma once

#include <Eigen/Core>

#include <optional>

namespace flockxr::sim {

/// A person moving the marker p_u, as a closed loop sees it: each control period it is told
/// where the team is and where the offered plan goes, and answers with the marker.
class MarkerOperator {
 public:
  virtual ~MarkerOperator() = default;

  /// Advances by `dt_s` [s] given the team's barycentre [m] and the point of the current
  /// plan current_lead_m() ahead of the team (none: no plan yet). Returns the marker [m].
  virtual const Eigen::Vector3d& update(double dt_s, const Eigen::Vector3d& p_bar,
                                        const std::optional<Eigen::Vector3d>& plan_point) = 0;
  /// How far ahead on the plan the caller should look for plan_point [m].
  virtual double current_lead_m() const = 0;
  /// Marker velocity over the last update [m/s].
  virtual const Eigen::Vector3d& velocity() const = 0;
};

}  // namespace flockxr::sim
