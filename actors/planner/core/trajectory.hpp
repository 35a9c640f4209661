#pragma once

#include "planner/core/primitive.hpp"

#include <vector>

namespace flockxr::planner {

/// A continuous trajectory made of primitives end to end; time 0 is the plan's start.
class Trajectory {
 public:
  Trajectory() = default;
  explicit Trajectory(std::vector<Primitive> primitives);

  /// State at `t` [s]; before 0 the start state, after the end the end state (the plan is
  /// not extrapolated).
  State at(double t) const;

  double duration_s() const { return duration_s_; }
  bool empty() const { return primitives_.empty(); }
  const std::vector<Primitive>& primitives() const { return primitives_; }

  /// States every `step_s` [s] from 0 to the end inclusive.
  std::vector<State> sample(double step_s) const;

 private:
  std::vector<Primitive> primitives_;
  std::vector<double> start_times_;
  double duration_s_ = 0.0;
};

}  // namespace flockxr::planner
