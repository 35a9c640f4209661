#include "planner/core/reachable_space.hpp"

#include <cmath>
#include <limits>

namespace flockxr::planner {

ReachableSpace::ReachableSpace(const map::DistanceField& field, const Eigen::Vector3d& start, const Limits& limits)
    : field_(field) {
  const Eigen::Vector3i n = field.dims();
  const std::size_t cells = std::size_t(n.x()) * n.y() * n.z();
  mark_.assign(cells, 0);
  const Eigen::Vector3i s = field.cell_of(start);
  if (cells == 0 || (s.array() < 0).any() || (s.array() >= n.array()).any()) return;

  const double clear = limits.robot_radius_m + 0.5 * field.resolution_m();
  const double reach2 = limits.reach_m * limits.reach_m;
  // A start too close to an obstacle may still leave through cells no closer than itself.
  const double start_distance = field.distance_at(start);
  const double escape2 = (clear + field.resolution_m()) * (clear + field.resolution_m());
  auto passable = [&](const Eigen::Vector3i& c) {
    const Eigen::Vector3d p = field.cell_center(c);
    if (p.z() < limits.z_min_m || p.z() > limits.z_max_m) return false;
    const double r2 = (p - start).squaredNorm();
    if (r2 > reach2) return false;
    const double d = field.distance_at_cell(c);
    return d >= clear || (r2 <= escape2 && d >= start_distance);
  };
  const long sx = 1, sy = n.x(), sz = long(n.x()) * n.y();
  auto cell_of_index = [&](long i) { return Eigen::Vector3i(int(i % sy), int((i / sy) % n.y()), int(i / sz)); };

  reached_.reserve(cells / 4);
  const long start_index = field.linear(s);
  mark_[static_cast<std::size_t>(start_index)] = 1;  // seeded even when the start is too close
  reached_.push_back(static_cast<std::int32_t>(start_index));
  const Eigen::Vector3i steps[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (std::size_t head = 0; head < reached_.size(); ++head) {
    const Eigen::Vector3i c = cell_of_index(reached_[head]);
    for (const Eigen::Vector3i& d : steps) {
      const Eigen::Vector3i q = c + d;
      if ((q.array() < 0).any() || (q.array() >= n.array()).any()) continue;
      const long qi = q.x() * sx + q.y() * sy + q.z() * sz;
      if (mark_[static_cast<std::size_t>(qi)] != 0) continue;
      mark_[static_cast<std::size_t>(qi)] = 2;  // visited; 1 marks reached
      if (!passable(q)) continue;
      mark_[static_cast<std::size_t>(qi)] = 1;
      reached_.push_back(static_cast<std::int32_t>(qi));
    }
  }
}

bool ReachableSpace::reachable(const Eigen::Vector3d& p) const {
  const Eigen::Vector3i c = field_.cell_of(p);
  if ((c.array() < 0).any() || (c.array() >= field_.dims().array()).any()) return false;
  return mark_[static_cast<std::size_t>(field_.linear(c))] == 1;
}

bool ReachableSpace::reachable_within(const Eigen::Vector3d& p, double radius_m) const {
  const double res = field_.resolution_m();
  const int k = static_cast<int>(std::ceil(radius_m / res)) + 1;
  const Eigen::Vector3i c0 = field_.cell_of(p);
  for (int z = -k; z <= k; ++z)
    for (int y = -k; y <= k; ++y)
      for (int x = -k; x <= k; ++x) {
        const Eigen::Vector3i c = c0 + Eigen::Vector3i(x, y, z);
        if ((c.array() < 0).any() || (c.array() >= field_.dims().array()).any()) continue;
        if (mark_[static_cast<std::size_t>(field_.linear(c))] != 1) continue;
        if ((field_.cell_center(c) - p).norm() <= radius_m) return true;
      }
  return false;
}

std::optional<Eigen::Vector3d> ReachableSpace::nearest_reachable(const Eigen::Vector3d& p) const {
  std::optional<Eigen::Vector3d> best;
  double best_d2 = std::numeric_limits<double>::infinity();
  const Eigen::Vector3i n = field_.dims();
  const long sy = n.x(), sz = long(n.x()) * n.y();
  for (const std::int32_t i : reached_) {
    const Eigen::Vector3d c = field_.cell_center(Eigen::Vector3i(int(i % sy), int((i / sy) % n.y()), int(i / sz)));
    const double d2 = (c - p).squaredNorm();
    if (d2 < best_d2) best_d2 = d2, best = c;
  }
  return best;
}

}  // namespace flockxr::planner
