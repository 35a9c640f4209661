#pragma once

#include <Eigen/Core>

#include <optional>
#include <vector>

namespace flockxr::sim {

/// An axis-aligned box obstacle [m], inertial frame.
struct Box {
  Eigen::Vector3d min = Eigen::Vector3d::Zero();
  Eigen::Vector3d max = Eigen::Vector3d::Zero();
};

/// A vertical cylinder obstacle [m], inertial frame.
struct Cylinder {
  Eigen::Vector2d center_xy = Eigen::Vector2d::Zero();
  double radius_m = 0.0;
  double z_min_m = 0.0;
  double z_max_m = 0.0;
};

/// The true geometry of a simulated world: boxes, vertical cylinders and an optional floor
/// at z = 0. Drones never read it directly; they see it only through their depth sensors.
/// Metrics (distance to obstacles) are measured against it.
class World {
 public:
  World() = default;
  World(std::vector<Box> boxes, std::vector<Cylinder> cylinders, bool has_floor);

  /// Distance along the unit ray `dir` from `origin` to the first surface, if one is
  /// nearer than `max_range_m` [m].
  std::optional<double> raycast(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir, double max_range_m) const;

  /// Distance from `p` to the nearest obstacle surface, floor excluded [m]; 0 inside an
  /// obstacle; +infinity in a world without obstacles.
  double distance_to_obstacles(const Eigen::Vector3d& p) const;

  /// True when `p` lies inside an obstacle.
  bool inside_obstacle(const Eigen::Vector3d& p) const { return distance_to_obstacles(p) <= 0.0; }

  const std::vector<Box>& boxes() const { return boxes_; }
  const std::vector<Cylinder>& cylinders() const { return cylinders_; }
  bool has_floor() const { return has_floor_; }

 private:
  std::vector<Box> boxes_;
  std::vector<Cylinder> cylinders_;
  bool has_floor_ = true;
};

}  // namespace flockxr::sim
