#pragma once

#include "common/core/result.hpp"

namespace flockxr::team {

/// Parameters of the team law (paper eq. 5-6, Section IV-B defaults).
struct TeamConfig {
  double desired_distance_m = 1.5;    ///< d_ref [m]
  double interaction_radius_m = 5.0;  ///< R [m]: agents farther apart do not interact
  double cohesion_gain = 1.0;         ///< alpha [1/s^2]
  double consensus_gain = 0.3;        ///< beta [1/s]
  double tracking_kp = 2.0;           ///< Kp [1/s^2] toward the migration point
  double tracking_kv = 1.5;           ///< Kv [1/s]
  double sigma_epsilon = 0.08;        ///< epsilon of the sigma-norm
  double bump_h = 0.1;                ///< h of the cutoff rho_h, in (0, 1) (not the planner's horizon)
  double max_accel_mps2 = 2.0;        ///< |a_ref| saturation [m/s^2]
  double max_speed_mps = 1.0;         ///< |v| saturation of the commanded motion [m/s]
  /// Mass [kg] turning the per-agent repulsion force F_rep,i [N] into an acceleration
  /// (the paper's real drone weighs 1.508 kg).
  double agent_mass_kg = 1.5;
  /// A command that drifted farther than this from the measured drone restarts from it [m].
  double max_command_drift_m = 0.5;
  /// No command approaches a known obstacle (an occupied voxel's surface) faster than it can
  /// stop this far from it [m] (hold_standoff); <= 0 switches the standoff off. The study's
  /// collision distance (0.15 m, centre to true surface) plus room for the drone's tracking error.
  double obstacle_standoff_m = 0.2;
  /// The deceleration the standoff plans its stops with [m/s^2], at most max_accel_mps2: the
  /// rest of max_accel_mps2 is left for an obstacle seen late.
  double standoff_brake_mps2 = 0.75;
  /// Radius of one drone's body, propellers included [m]: two drones touch at twice it, centre
  /// to centre. 0.15 m is a compact quadrotor of the paper's class (1.5 kg, 4:1 thrust to
  /// weight, a Jetson and a D455 on a frame about 0.3 m across), and the study's collision
  /// distance from an obstacle (centre to true surface).
  double drone_radius_m = 0.15;
  /// Room kept between two drones' bodies [m]: no two drones come closer than
  /// separation_floor_m() = 2 drone_radius_m + separation_margin_m, centre to centre (the
  /// team law's separation layer, hold_separation). A floor of 0 switches the layer off.
  double separation_margin_m = 0.1;
  /// Room for the drones' tracking error [m]: the separation layer keeps the commands (and the
  /// drones, the nearer pair) separation_floor_m() + this apart, so that the drones, which
  /// overshoot their commands a little, stay at separation_floor_m() or farther (as
  /// obstacle_standoff_m keeps 0.05 m more than the study's collision distance).
  double separation_tracking_m = 0.05;
};

/// The closest two drones may come, centre to centre [m]: 2 drone_radius_m + separation_margin_m.
inline double separation_floor_m(const TeamConfig& c) { return 2.0 * c.drone_radius_m + c.separation_margin_m; }

/// Success when `config` is usable, otherwise the reason it is not (kInvalidInput).
Result<void> validate(const TeamConfig& config);

}  // namespace flockxr::team
