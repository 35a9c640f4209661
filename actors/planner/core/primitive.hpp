#pragma once

#include "planner/core/planner_config.hpp"

#include <Eigen/Core>

namespace flockxr::planner {

/// Kinematic state of the planned point (the team's barycentre), inertial frame.
struct State {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();  ///< position [m]
  Eigen::Vector3d v = Eigen::Vector3d::Zero();  ///< velocity [m/s]
  Eigen::Vector3d a = Eigen::Vector3d::Zero();  ///< acceleration [m/s^2]
};

/// One LQMT motion primitive: a constant input per axis held for `duration_s` from `start`.
/// With acceleration control the input is the acceleration (start.a is ignored and reported
/// as the input); with jerk control it is the jerk.
struct Primitive {
  State start;
  Eigen::Vector3d input = Eigen::Vector3d::Zero();  ///< [m/s^2] or [m/s^3]
  double duration_s = 0.0;
  ControlOrder order = ControlOrder::kAcceleration;

  /// State at `t` [s] after the start, 0 <= t <= duration_s.
  State at(double t) const;
  State end() const { return at(duration_s); }
  /// Position only at `t` [s] (the collision checker's hot path).
  Eigen::Vector3d position_at(double t) const {
    if (order == ControlOrder::kAcceleration) return start.p + (start.v + 0.5 * input * t) * t;
    return start.p + (start.v + (0.5 * start.a + input * (t / 6.0)) * t) * t;
  }
};

/// Largest |velocity| and |acceleration| on each axis over the whole primitive, exact
/// (analytic extrema: endpoints, and for jerk control the velocity's turning point).
struct AxisPeaks {
  Eigen::Vector3d speed = Eigen::Vector3d::Zero();  ///< [m/s]
  Eigen::Vector3d accel = Eigen::Vector3d::Zero();  ///< [m/s^2]
};
AxisPeaks axis_peaks(const Primitive& primitive);

/// True when the primitive keeps every axis within v_max and a_max over its whole duration.
/// A start already beyond a limit (e.g. a replan from a fast team) is allowed only on
/// primitives that bring that axis back: the peak is the start's value and the end is lower.
bool is_feasible(const Primitive& primitive, double v_max, double a_max);

}  // namespace flockxr::planner
