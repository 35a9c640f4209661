#include "planner/core/trajectory.hpp"

#include <algorithm>
#include <cmath>

namespace flockxr::planner {

Trajectory::Trajectory(std::vector<Primitive> primitives) : primitives_(std::move(primitives)) {
  start_times_.reserve(primitives_.size());
  for (const Primitive& m : primitives_) {
    start_times_.push_back(duration_s_);
    duration_s_ += m.duration_s;
  }
}

State Trajectory::at(double t) const {
  if (primitives_.empty()) return {};
  if (!(t > 0.0)) return primitives_.front().at(0.0);
  if (t >= duration_s_) return primitives_.back().end();
  const auto it = std::upper_bound(start_times_.begin(), start_times_.end(), t);
  const std::size_t i = static_cast<std::size_t>(std::distance(start_times_.begin(), it)) - 1;
  return primitives_[i].at(std::min(t - start_times_[i], primitives_[i].duration_s));
}

std::vector<State> Trajectory::sample(double step_s) const {
  std::vector<State> out;
  if (primitives_.empty() || !(step_s > 0.0)) return out;
  const auto n = static_cast<std::size_t>(std::ceil(duration_s_ / step_s - 1e-9));
  out.reserve(n + 1);
  for (std::size_t i = 0; i < n; ++i) out.push_back(at(static_cast<double>(i) * step_s));
  out.push_back(at(duration_s_));
  return out;
}

}  // namespace flockxr::planner
