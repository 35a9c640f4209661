#pragma once

#include "sim/core/clearance_grid.hpp"

#include <Eigen/Core>

#include <optional>
#include <vector>

namespace flockxr::sim {

/// The length of the shortest route to one goal from every cell of a ClearanceGrid, through
/// cells that keep a clearance (Dijkstra from the goal, 8-connected), and the route itself
/// from any point: what a person who sees the whole room knows of the way to the goal.
/// Pure and deterministic; it keeps a reference to the grid, which must outlive it.
class RouteField {
 public:
  /// Routes to `goal` [m] through cells of at least `min_clearance_m` [m] of `grid`. When the
  /// goal's cell is outside the grid or closer than that to an obstacle, no cell reaches it.
  RouteField(const ClearanceGrid& grid, const Eigen::Vector2d& goal, double min_clearance_m);

  /// The route's length from `p` to the goal [m]. From a point whose cell the field does not
  /// reach (too close to an obstacle, or cut off), the nearest reached cell within `reach_m`
  /// [m] and the straight distance to it; none when there is none.
  std::optional<double> distance_from(const Eigen::Vector2d& p, double reach_m = 1.0) const;
  /// True when the cell of `p` is reached: a route of this field's clearance joins it to the goal.
  bool reaches(const Eigen::Vector2d& p) const;
  /// The route from `p` toward the goal [m], `p` first, then the cell centres one cell apart,
  /// until `length_m` [m] of it or the goal; from an unreached cell it starts at the nearest
  /// reached one within `reach_m` (as distance_from). Only `p` when none is within reach.
  std::vector<Eigen::Vector2d> route_from(const Eigen::Vector2d& p, double length_m, double reach_m = 1.0) const;

  double min_clearance_m() const { return min_clearance_; }

 private:
  /// The reached cell nearest `p` within `reach_m` by cost + straight distance, and that sum.
  std::optional<std::pair<int, double>> entry(const Eigen::Vector2d& p, double reach_m) const;

  const ClearanceGrid& grid_;
  double min_clearance_;
  std::vector<double> cost_m_;  ///< route length to the goal per cell [m]; infinite: not reached
  std::vector<int> next_;       ///< the neighbouring cell one step toward the goal; -1 at the goal
};

}  // namespace flockxr::sim
