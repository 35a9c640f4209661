#pragma once

#include "planner/core/trajectory.hpp"

#include <Eigen/Core>

#include <cstddef>
#include <optional>

namespace flockxr::admittance {

/// The point ahead on a path, the one rule of FlockXR for "the plan's point `distance_m`
/// ahead": of the path's `count` points from the current one on, in order (the i-th is
/// `point(i)` [m], asked only as far as needed), the first at least `distance_m` [m] in a
/// straight line from `from` [m]; the last of them when none is that far; none when `count` is 0.
template <class PointAt>
std::optional<Eigen::Vector3d> point_ahead(std::size_t count, const PointAt& point, const Eigen::Vector3d& from,
                                           double distance_m) {
  std::optional<Eigen::Vector3d> last;
  for (std::size_t i = 0; i < count; ++i) {
    const Eigen::Vector3d p = point(i);
    if ((p - from).norm() >= distance_m) return p;
    last = p;
  }
  return last;
}

/// The point of a plan nearest to a given point, with the plan's direction there.
struct PlanPoint {
  double s = 0.0;                                    ///< plan time [s]
  Eigen::Vector3d p = Eigen::Vector3d::Zero();       ///< the plan's position [m]
  Eigen::Vector3d tangent = Eigen::Vector3d::Zero(); ///< unit direction of travel (zero where unknown)
  double distance_m = 0.0;                           ///< from the given point to p [m]
  bool at_end = false;                               ///< p is the plan's end: nothing lies ahead
};

/// The reference p_r of the admittance controller: the barycentre projected onto the
/// planned path, advancing along it (never backwards, so a team that lags or overshoots
/// sideways does not pull the reference back). A new plan starts where the team is: the
/// projection restarts near its beginning.
class PathReference {
 public:
  /// How far ahead of the current point the projection looks per update [s of plan time].
  explicit PathReference(double lookahead_s = 2.0, double search_step_s = 0.02)
      : lookahead_s_(lookahead_s), step_s_(search_step_s) {}

  /// Follows `path` from now on and projects `p_bar` onto it from its start.
  void set_path(const planner::Trajectory& path, const Eigen::Vector3d& p_bar);

  /// Advances the projection of `p_bar` [m]; returns p_r [m]. Without a path, p_r = p_bar.
  Eigen::Vector3d update(const Eigen::Vector3d& p_bar);

  /// Re-anchors p_r at the projection of `p` [m], the one case where p_r may move back: within
  /// the look-ahead on either side of the current p_r. For resuming at the migration point
  /// where the team was held (a team that braked past it moved p_r ahead), so that eq. 4's
  /// spring does not set the held team moving. Without a path, p_r = p.
  void reanchor(const Eigen::Vector3d& p);

  /// The plan's point nearest to `p` [m] from p_r on, within the look-ahead; none without a
  /// path.
  std::optional<PlanPoint> nearest_ahead(const Eigen::Vector3d& p) const;

  /// p_r [m] (the last update's).
  const Eigen::Vector3d& position() const { return p_r_; }
  /// Unit direction of the plan at p_r: its velocity's, or where the plan moves slower than
  /// kSlowMps (a start or end at rest, where the velocity's direction is noise), the chord to
  /// the first point kChordM ahead. Zero without a path or at an end at rest.
  Eigen::Vector3d direction() const { return tangent_at(s_); }
  /// The first point of the plan at least `distance_m` [m] from p_r (straight line), or the
  /// plan's end; none without a plan. The free point_ahead over the plan sampled every search
  /// step [s of plan time] from p_r on, then at its end.
  std::optional<Eigen::Vector3d> point_ahead(double distance_m) const;
  /// Plan time of p_r [s].
  double plan_time_s() const { return s_; }
  bool has_path() const { return !path_.empty(); }
  const planner::Trajectory& path() const { return path_; }
  /// True when p_r is at the end of the plan.
  bool at_end() const { return has_path() && s_ >= path_.duration_s() - 1e-9; }

 private:
  static constexpr double kSlowMps = 0.05;
  static constexpr double kChordM = 0.3;

  double project(const Eigen::Vector3d& p, double from_s, double to_s) const;
  Eigen::Vector3d tangent_at(double s) const;

  double lookahead_s_;
  double step_s_;
  planner::Trajectory path_;
  double s_ = 0.0;
  Eigen::Vector3d p_r_ = Eigen::Vector3d::Zero();
};

}  // namespace flockxr::admittance
