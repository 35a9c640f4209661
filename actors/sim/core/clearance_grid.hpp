#pragma once

#include "sim/core/world.hpp"

#include <Eigen/Core>

#include <optional>
#include <vector>

namespace flockxr::sim {

/// A route in the horizontal plane and the smallest true clearance along it.
struct ClearanceRoute {
  std::vector<Eigen::Vector2d> points;  ///< from start to goal, corners only [m]
  double clearance_m = 0.0;             ///< smallest distance to an obstacle on the route [m]
  double length_m = 0.0;
};

/// The true clearance (distance to the nearest obstacle surface, floor excluded) of a world
/// sampled on a square grid over a rectangle at one height, with the route searches the
/// scene family and the operator model need. Pure and deterministic.
class ClearanceGrid {
 public:
  /// Samples `world` at height `height_m` [m] on cells of `cell_m` [m] (> 0) over the
  /// rectangle [min, max] [m]. Outside the rectangle counts as impassable.
  ClearanceGrid(const World& world, const Eigen::Vector2d& min, const Eigen::Vector2d& max, double cell_m,
                double height_m);

  /// Clearance at the cell holding `p` [m]; 0 outside the rectangle.
  double clearance_at(const Eigen::Vector2d& p) const;

  /// The shortest 8-connected route from `a` to `b` [m] through cells whose clearance is at
  /// least `min_clearance_m` [m], corners only; none when no such route exists (or an end
  /// lies outside the rectangle or closer than that to an obstacle).
  std::optional<ClearanceRoute> shortest_route(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                               double min_clearance_m) const;

  /// The largest clearance that some route from `a` to `b` keeps everywhere (the bottleneck
  /// of the widest route) [m]; 0 when an end lies outside the rectangle.
  double widest_clearance(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const;

  /// The safest route: the shortest among the routes that keep the largest clearance any
  /// route can keep, that clearance capped at `enough_m` [m] (beyond it more room is not
  /// safer, only longer). None when an end lies outside the rectangle.
  std::optional<ClearanceRoute> safest_route(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                             double enough_m) const;

  /// True when every cell the segment a-b [m] crosses has at least `min_clearance_m` [m].
  bool segment_clear(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double min_clearance_m) const;

  double cell_m() const { return cell_; }
  int width() const { return nx_; }
  int height() const { return ny_; }
  /// The cells as indices iy * width() + ix: the cell holding `p` [m] (none outside the
  /// rectangle), a cell's centre [m] and its clearance [m].
  std::optional<int> cell_of(const Eigen::Vector2d& p) const;
  Eigen::Vector2d centre(int cell) const;
  double clearance_of(int cell) const { return clearance_[static_cast<std::size_t>(cell)]; }

 private:
  int index(int ix, int iy) const { return iy * nx_ + ix; }

  Eigen::Vector2d min_;
  double cell_;
  int nx_ = 0, ny_ = 0;
  std::vector<double> clearance_;
};

}  // namespace flockxr::sim
