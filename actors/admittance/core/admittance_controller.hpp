#pragma once

#include <Eigen/Core>

namespace flockxr::admittance {

/// Gains of the user force F_usr = Kp (p_u - p_bar) + Kd (v_u - v_bar): the pull from the
/// team's barycentre toward the operator's marker. (The paper prints the opposite sign; as
/// a pull toward the marker it must point from the barycentre to the marker.)
struct UserForceGains {
  double kp_n_per_m = 2.0;     ///< Kp [N/m]
  double kd_n_s_per_m = 0.5;   ///< Kd [N s/m]
  /// |F_usr| is capped here [N]; keep it below the repulsion's F_s so that an obstacle always
  /// outweighs the pull and the migration point is never dragged into it.
  double max_force_n = 10.0;
};

/// F_usr [N] from the marker's and the barycentre's positions [m] and velocities [m/s];
/// zero when any input is not finite.
Eigen::Vector3d user_force(const Eigen::Vector3d& p_u, const Eigen::Vector3d& v_u, const Eigen::Vector3d& p_bar,
                           const Eigen::Vector3d& v_bar, const UserForceGains& gains);

/// Parameters of the variable admittance controller (paper eq. 4).
struct AdmittanceConfig {
  double mass_kg = 2.0;                ///< M (diagonal, the same on each axis) [kg], > 0
  double stiffness_n_per_m = 4.0;      ///< K [N/m], > 0: pulls p_c back to the path
  /// Damping D [N s/m] between these, from the angle theta between the pull and the path's
  /// direction: D = D_min + (D_max - D_min) (1 - cos theta) / 2, so the migration point moves
  /// freely along the plan and is held when pulled across or back. Equal values: constant D.
  double damping_min_n_s_per_m = 4.0;
  double damping_max_n_s_per_m = 16.0;
  /// Speed limit of the migration point [m/s], > 0.
  double max_speed_mps = 1.0;
  /// Acceleration limit of the migration point [m/s^2], > 0: p_c is the team law's tracking
  /// target (with its velocity as feed-forward), so it must never jump in speed; keep it below
  /// the team's own limit to leave the formation room.
  double max_accel_mps2 = 1.0;
  /// Largest distance of p_c from p_r [m], > 0 (a bound on what the pull can do).
  double max_offset_m = 2.5;
};

/// State of the controller after a step.
struct AdmittanceState {
  Eigen::Vector3d p_c = Eigen::Vector3d::Zero();    ///< migration point [m]
  Eigen::Vector3d v_c = Eigen::Vector3d::Zero();    ///< its velocity [m/s]
  Eigen::Vector3d offset = Eigen::Vector3d::Zero(); ///< e = p_c - p_r [m]
  Eigen::Vector3d offset_rate = Eigen::Vector3d::Zero();  ///< de/dt [m/s]
  double damping = 0.0;                             ///< D used in the last step [N s/m]
};

/// The variable admittance controller: the migration point p_c = p_r + e with
///   M e'' + D e' + K e = F_v,   F_v = F_usr + F_rep,
/// which is eq. 4 written in the offset e from the reference p_r on the plan.
///
/// Discretisation: backward (implicit) Euler of the linear system per step, i.e.
///   (M + dt D + dt^2 K) e'_{n+1} = M e'_n + dt (F - K e_n),  e_{n+1} = e_n + dt e'_{n+1},
/// unconditionally stable for any M, D, K > 0 and any step, so 50 Hz and 200 Hz loops (and a
/// late tick) behave alike. Then p_c's offset, acceleration and speed are saturated.
///
/// Without an operator (control released or lost) the controller holds: hold() brings p_c to
/// rest within the acceleration limit and keeps it there, whatever the reference does; eq. 4
/// does not run, so its spring cannot pull the team back toward p_r.
class AdmittanceController {
 public:
  /// Throws std::invalid_argument on a non-positive mass, stiffness, damping or limit.
  explicit AdmittanceController(const AdmittanceConfig& config = {});

  /// Starts at migration point `p_c` with reference `p_r`, at rest.
  void reset(const Eigen::Vector3d& p_c, const Eigen::Vector3d& p_r);

  /// The reference moved (e.g. to a new plan): keeps p_c where it is and re-expresses the
  /// offset from the new reference, so the migration point does not jump.
  void rebase(const Eigen::Vector3d& p_r);

  /// One step of `dt_s` [s] > 0: `p_r` the new reference [m], `path_direction` the plan's
  /// direction there (any length; zero when unknown), forces [N]. Non-finite forces count as
  /// zero.
  const AdmittanceState& step(const Eigen::Vector3d& p_r, const Eigen::Vector3d& path_direction,
                              const Eigen::Vector3d& user_force_n, const Eigen::Vector3d& repulsion_n, double dt_s);

  /// One step of `dt_s` [s] without an operator: p_c decelerates to rest at the acceleration
  /// limit, then stays where it is. Call rebase() with the reference before step() resumes.
  const AdmittanceState& hold(double dt_s);

  const AdmittanceState& state() const { return state_; }
  const AdmittanceConfig& config() const { return config_; }

 private:
  double damping_for(const Eigen::Vector3d& path_direction, const Eigen::Vector3d& user_force_n) const;
  /// The velocity [m/s] closest to `wanted` within the speed limit and reachable from the
  /// current one in `dt_s` within the acceleration limit.
  Eigen::Vector3d limited_velocity(const Eigen::Vector3d& wanted, double dt_s) const;

  AdmittanceConfig config_;
  AdmittanceState state_;
  Eigen::Vector3d p_r_ = Eigen::Vector3d::Zero();
};

}  // namespace flockxr::admittance
