#pragma once

#include <Eigen/Geometry>

#include <vector>

namespace flockxr::test {

/// Expresses inertial points [m] in the body frame of pose `T_I_B`, as a drone's sensor
/// would report them.
std::vector<Eigen::Vector3f> to_body(const std::vector<Eigen::Vector3d>& points_I, const Eigen::Isometry3d& T_I_B);

/// Points on the plane x = `x_m` with y and z on a grid [m] (a wall facing -x).
std::vector<Eigen::Vector3d> wall_x(double x_m, double y_min, double y_max, double z_min, double z_max, double step_m);

/// A pose [m, rad]: translation and yaw about z, then pitch about the new y.
Eigen::Isometry3d pose(const Eigen::Vector3d& t, double yaw_rad, double pitch_rad = 0.0);

}  // namespace flockxr::test
