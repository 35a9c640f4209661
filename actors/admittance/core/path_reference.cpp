#include "admittance/core/path_reference.hpp"

#include <algorithm>
#include <cstddef>
#include <limits>
#include <vector>

namespace flockxr::admittance {

double PathReference::project(const Eigen::Vector3d& p, double from_s, double to_s) const {
  double best_s = from_s, best_d2 = std::numeric_limits<double>::infinity();
  for (double s = from_s; s <= to_s + 1e-12; s += step_s_) {
    const double d2 = (path_.at(s).p - p).squaredNorm();
    if (d2 < best_d2) best_d2 = d2, best_s = s;
  }
  // Refine between the neighbouring samples (the path is smooth at this scale).
  const double lo = std::max(from_s, best_s - step_s_), hi = std::min(to_s, best_s + step_s_);
  for (int i = 0; i <= 10; ++i) {
    const double s = lo + (hi - lo) * i / 10.0;
    const double d2 = (path_.at(s).p - p).squaredNorm();
    if (d2 < best_d2) best_d2 = d2, best_s = s;
  }
  return best_s;
}

void PathReference::set_path(const planner::Trajectory& path, const Eigen::Vector3d& p_bar) {
  path_ = path;
  s_ = 0.0;
  if (path_.empty()) {
    p_r_ = p_bar;
    return;
  }
  s_ = project(p_bar, 0.0, std::min(lookahead_s_, path_.duration_s()));
  p_r_ = path_.at(s_).p;
}

Eigen::Vector3d PathReference::update(const Eigen::Vector3d& p_bar) {
  if (path_.empty()) {
    p_r_ = p_bar;
    return p_r_;
  }
  s_ = project(p_bar, s_, std::min(s_ + lookahead_s_, path_.duration_s()));
  p_r_ = path_.at(s_).p;
  return p_r_;
}

void PathReference::reanchor(const Eigen::Vector3d& p) {
  if (path_.empty()) {
    p_r_ = p;
    return;
  }
  s_ = project(p, std::max(0.0, s_ - lookahead_s_), std::min(s_ + lookahead_s_, path_.duration_s()));
  p_r_ = path_.at(s_).p;
}

std::optional<PlanPoint> PathReference::nearest_ahead(const Eigen::Vector3d& p) const {
  if (path_.empty()) return std::nullopt;
  PlanPoint out;
  out.s = project(p, s_, std::min(s_ + lookahead_s_, path_.duration_s()));
  out.p = path_.at(out.s).p;
  out.tangent = tangent_at(out.s);
  out.distance_m = (p - out.p).norm();
  out.at_end = out.s >= path_.duration_s() - 1e-9;
  return out;
}

std::optional<Eigen::Vector3d> PathReference::point_ahead(double distance_m) const {
  if (path_.empty()) return std::nullopt;
  // The plan every search step from p_r on, then its end; evaluated only as far as needed.
  std::vector<double> times;
  for (double s = s_; s < path_.duration_s(); s += step_s_) times.push_back(s);
  times.push_back(path_.duration_s());
  return admittance::point_ahead(times.size(), [&](std::size_t i) { return path_.at(times[i]).p; }, p_r_, distance_m);
}

Eigen::Vector3d PathReference::tangent_at(double s) const {
  if (path_.empty()) return Eigen::Vector3d::Zero();
  const planner::State here = path_.at(s);
  if (here.v.norm() >= kSlowMps) return here.v.normalized();
  for (double t = s + step_s_; t < path_.duration_s() + step_s_; t += step_s_) {
    const Eigen::Vector3d chord = path_.at(std::min(t, path_.duration_s())).p - here.p;
    if (chord.norm() >= kChordM) return chord.normalized();
  }
  const Eigen::Vector3d chord = path_.at(path_.duration_s()).p - here.p;
  return chord.norm() > 1e-6 ? Eigen::Vector3d(chord.normalized()) : Eigen::Vector3d::Zero();
}

}  // namespace flockxr::admittance
