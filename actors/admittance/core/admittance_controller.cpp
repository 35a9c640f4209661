#include "admittance/core/admittance_controller.hpp"

#include <cmath>
#include <stdexcept>

namespace flockxr::admittance {

Eigen::Vector3d user_force(const Eigen::Vector3d& p_u, const Eigen::Vector3d& v_u, const Eigen::Vector3d& p_bar,
                           const Eigen::Vector3d& v_bar, const UserForceGains& g) {
  if (!p_u.allFinite() || !v_u.allFinite() || !p_bar.allFinite() || !v_bar.allFinite()) return Eigen::Vector3d::Zero();
  Eigen::Vector3d f = g.kp_n_per_m * (p_u - p_bar) + g.kd_n_s_per_m * (v_u - v_bar);
  const double n = f.norm();
  if (n > g.max_force_n) f *= g.max_force_n / n;
  return f;
}

namespace {
const AdmittanceConfig& checked(const AdmittanceConfig& c) {
  auto positive = [](double x) { return std::isfinite(x) && x > 0.0; };
  if (!positive(c.mass_kg) || !positive(c.stiffness_n_per_m) || !positive(c.damping_min_n_s_per_m) ||
      !positive(c.damping_max_n_s_per_m) || c.damping_max_n_s_per_m < c.damping_min_n_s_per_m ||
      !positive(c.max_speed_mps) || !positive(c.max_accel_mps2) || !positive(c.max_offset_m))
    throw std::invalid_argument("admittance: mass, stiffness, damping (min <= max) and limits must be > 0");
  return c;
}
}  // namespace

AdmittanceController::AdmittanceController(const AdmittanceConfig& config) : config_(checked(config)) {}

void AdmittanceController::reset(const Eigen::Vector3d& p_c, const Eigen::Vector3d& p_r) {
  state_ = {};
  state_.p_c = p_c;
  state_.offset = p_c - p_r;
  state_.damping = config_.damping_min_n_s_per_m;
  p_r_ = p_r;
}

void AdmittanceController::rebase(const Eigen::Vector3d& p_r) {
  state_.offset = state_.p_c - p_r;
  p_r_ = p_r;
}

double AdmittanceController::damping_for(const Eigen::Vector3d& dir, const Eigen::Vector3d& f) const {
  const double lo = config_.damping_min_n_s_per_m, hi = config_.damping_max_n_s_per_m;
  const double nd = dir.norm(), nf = f.norm();
  if (nd < 1e-9 || nf < 1e-9) return lo;
  const double cos_theta = dir.dot(f) / (nd * nf);
  return lo + (hi - lo) * 0.5 * (1.0 - cos_theta);
}

const AdmittanceState& AdmittanceController::step(const Eigen::Vector3d& p_r, const Eigen::Vector3d& path_direction,
                                                  const Eigen::Vector3d& user_force_n,
                                                  const Eigen::Vector3d& repulsion_n, double dt) {
  if (!(dt > 0.0) || !std::isfinite(dt) || !p_r.allFinite()) return state_;
  const Eigen::Vector3d f_usr = user_force_n.allFinite() ? user_force_n : Eigen::Vector3d::Zero();
  const Eigen::Vector3d f_rep = repulsion_n.allFinite() ? repulsion_n : Eigen::Vector3d::Zero();
  const Eigen::Vector3d force = f_usr + f_rep;
  const double M = config_.mass_kg, K = config_.stiffness_n_per_m;
  const double D = damping_for(path_direction.allFinite() ? path_direction : Eigen::Vector3d::Zero(), f_usr);

  const Eigen::Vector3d rate =
      (M * state_.offset_rate + dt * (force - K * state_.offset)) / (M + dt * D + dt * dt * K);
  Eigen::Vector3d offset = state_.offset + dt * rate;
  if (offset.norm() > config_.max_offset_m) offset *= config_.max_offset_m / offset.norm();

  const Eigen::Vector3d v_c = limited_velocity((p_r + offset - state_.p_c) / dt, dt);
  const Eigen::Vector3d p_c = state_.p_c + v_c * dt;
  offset = p_c - p_r;
  state_.offset_rate = (offset - state_.offset) / dt;
  state_.offset = offset;
  state_.p_c = p_c;
  state_.v_c = v_c;
  state_.damping = D;
  p_r_ = p_r;
  return state_;
}

const AdmittanceState& AdmittanceController::hold(double dt) {
  if (!(dt > 0.0) || !std::isfinite(dt)) return state_;
  state_.v_c = limited_velocity(Eigen::Vector3d::Zero(), dt);
  state_.p_c += state_.v_c * dt;
  state_.offset = state_.p_c - p_r_;
  state_.offset_rate = state_.v_c;
  state_.damping = config_.damping_min_n_s_per_m;
  return state_;
}

Eigen::Vector3d AdmittanceController::limited_velocity(const Eigen::Vector3d& wanted, double dt) const {
  Eigen::Vector3d change = wanted - state_.v_c;
  const double max_change = config_.max_accel_mps2 * dt;
  if (change.norm() > max_change) change *= max_change / change.norm();
  Eigen::Vector3d v = state_.v_c + change;
  // The current speed is within the limit, so scaling back keeps the change within it too.
  if (v.norm() > config_.max_speed_mps) v *= config_.max_speed_mps / v.norm();
  return v;
}

}  // namespace flockxr::admittance
