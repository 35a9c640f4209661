#pragma once

#include "map/core/distance_field.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <optional>
#include <vector>

namespace flockxr::planner {

/// The cells of a distance field that the robot can reach from its start through space
/// clear by its radius, inside the altitude band and the horizon ball (6-connected flood
/// fill, O(cells)). The planner uses it to move a virtual goal that lies inside or behind an
/// obstacle to the nearest reachable place before searching, instead of exhausting its
/// budget on an enclosed goal.
class ReachableSpace {
 public:
  struct Limits {
    double robot_radius_m;
    double reach_m;  ///< radius of the ball around the start [m]
    double z_min_m;
    double z_max_m;
  };

  ReachableSpace(const map::DistanceField& field, const Eigen::Vector3d& start, const Limits& limits);

  /// True when the cell holding `p` was reached.
  bool reachable(const Eigen::Vector3d& p) const;
  /// True when a reached cell centre lies within `radius_m` of `p`.
  bool reachable_within(const Eigen::Vector3d& p, double radius_m) const;
  /// The reached cell centre nearest to `p`; none when nothing was reached.
  std::optional<Eigen::Vector3d> nearest_reachable(const Eigen::Vector3d& p) const;

  std::size_t reached_cells() const { return reached_.size(); }

 private:
  const map::DistanceField& field_;
  std::vector<std::uint8_t> mark_;
  std::vector<std::int32_t> reached_;  ///< linear indices of reached cells
};

}  // namespace flockxr::planner
