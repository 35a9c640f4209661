#pragma once

#include "planner/core/repulsion_profile.hpp"

#include <cstddef>
#include <string>

namespace flockxr::planner {

/// Order of the constant input of a primitive.
enum class ControlOrder {
  kAcceleration,  ///< constant acceleration over dt: state (p, v)
  kJerk,          ///< constant jerk over dt: state (p, v, a)
};

/// Parameters of the user-in-the-loop motion-primitive planner. Defaults are the paper's
/// (Section IV-B) where it gives them.
struct PlannerConfig {
  /// Planning horizon h [m]: the final goal is projected onto a sphere of this radius around
  /// the start (the virtual goal) and the search stays within h + goal_tolerance of the start.
  double horizon_m = 3.0;
  /// Duration of one primitive dt [s].
  double primitive_duration_s = 1.3;
  /// Input order of the primitives.
  ControlOrder control = ControlOrder::kAcceleration;
  /// Levels of the input grid per axis, odd, >= 3: inputs are -u_max ... u_max evenly spaced.
  int input_levels = 3;
  /// Speed limit per axis [m/s], > 0; checked exactly over every primitive.
  double v_max_mps = 1.0;
  /// Acceleration limit per axis [m/s^2], > 0; checked exactly over every primitive.
  double a_max_mps2 = 0.5;
  /// Jerk limit per axis [m/s^3] (jerk control only), > 0.
  double j_max_mps3 = 1.0;
  /// Weight of the duration, rho [cost/s].
  double rho = 1.5;
  /// Weight of the obstacle proximity term J_c, rho_c.
  double rho_c = 0.05;
  /// Weight of the user alignment term J_usr, rho_usr [cost/(N s)]; 0 switches it off.
  double rho_usr = 35.0;
  /// Decay constant tau of the user influence along the plan [s].
  double tau_s = 0.8;
  /// A primitive end within this distance of the virtual goal reaches it [m].
  double goal_tolerance_m = 0.5;
  /// Radius of the sphere the robot (the team's barycentre) must keep clear [m].
  double robot_radius_m = 0.3;
  /// The profile of the obstacle cost J_c: eq. 3's, of the clearance. A scenario sets it from
  /// its `repulsion:` block, the profile of F_rep on the migration point.
  RepulsionProfile proximity;
  /// Altitude band of the plan [m] (a floor and a ceiling the team must not leave).
  double z_min_m = 0.3;
  double z_max_m = 3.0;
  /// Unknown voxels: true plans through them optimistically (they are re-checked at every
  /// replan as the sensors see them), false treats them as obstacles.
  bool unknown_is_free = true;
  /// Search budgets: the search stops with a reason when either runs out.
  std::size_t max_expansions = 20000;
  double max_time_ms = 100.0;  ///< wall-clock [ms]; only while wall_clock_budget
  /// True: max_time_ms bounds the search too (a server answering in time). False: only
  /// max_expansions does, so a plan depends on its request and map alone and an offline run
  /// (the experiment, the study) repeats bit for bit however loaded the machine is.
  bool wall_clock_budget = true;
};

/// Success when `config` is usable, otherwise the reason it is not (kInvalidInput).
Result<void> validate(const PlannerConfig& config);

}  // namespace flockxr::planner
