#include "planner/core/primitive.hpp"

#include <algorithm>
#include <cmath>

namespace flockxr::planner {

State Primitive::at(double t) const {
  State s;
  if (order == ControlOrder::kAcceleration) {
    s.a = input;
    s.v = start.v + input * t;
    s.p = start.p + start.v * t + 0.5 * input * t * t;
  } else {
    s.a = start.a + input * t;
    s.v = start.v + start.a * t + 0.5 * input * t * t;
    s.p = start.p + start.v * t + 0.5 * start.a * t * t + input * (t * t * t / 6.0);
  }
  return s;
}

AxisPeaks axis_peaks(const Primitive& m) {
  AxisPeaks peaks;
  const State e = m.end();
  const double T = m.duration_s;
  for (int k = 0; k < 3; ++k) {
    if (m.order == ControlOrder::kAcceleration) {
      peaks.accel[k] = std::abs(m.input[k]);
      peaks.speed[k] = std::max(std::abs(m.start.v[k]), std::abs(e.v[k]));
    } else {
      peaks.accel[k] = std::max(std::abs(m.start.a[k]), std::abs(e.a[k]));
      double speed = std::max(std::abs(m.start.v[k]), std::abs(e.v[k]));
      // v(t) = v0 + a0 t + j t^2 / 2 turns where a(t) = a0 + j t = 0.
      if (m.input[k] != 0.0) {
        const double t_turn = -m.start.a[k] / m.input[k];
        if (t_turn > 0.0 && t_turn < T) {
          const double v_turn = m.start.v[k] + m.start.a[k] * t_turn + 0.5 * m.input[k] * t_turn * t_turn;
          speed = std::max(speed, std::abs(v_turn));
        }
      }
      peaks.speed[k] = speed;
    }
  }
  return peaks;
}

namespace {
constexpr double kSlack = 1e-9;

bool within(double peak, double start, double end, double limit) {
  if (peak <= limit + kSlack) return true;
  return start > limit && peak <= start + kSlack && end < start;
}
}  // namespace

bool is_feasible(const Primitive& m, double v_max, double a_max) {
  const AxisPeaks peaks = axis_peaks(m);
  const State e = m.end();
  for (int k = 0; k < 3; ++k) {
    if (!within(peaks.speed[k], std::abs(m.start.v[k]), std::abs(e.v[k]), v_max)) return false;
    const double a0 = m.order == ControlOrder::kAcceleration ? std::abs(m.input[k]) : std::abs(m.start.a[k]);
    if (!within(peaks.accel[k], a0, std::abs(e.a[k]), a_max)) return false;
  }
  return true;
}

}  // namespace flockxr::planner
