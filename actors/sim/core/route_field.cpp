#include "sim/core/route_field.hpp"

#include <cmath>
#include <limits>
#include <queue>
#include <utility>

namespace flockxr::sim {
namespace {

constexpr int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
constexpr int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

RouteField::RouteField(const ClearanceGrid& grid, const Eigen::Vector2d& goal, double min_clearance_m)
    : grid_(grid), min_clearance_(min_clearance_m) {
  const int nx = grid.width(), ny = grid.height();
  const auto cells = static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny);
  cost_m_.assign(cells, kInf);
  next_.assign(cells, -1);
  const auto to = grid.cell_of(goal);
  if (!to || grid.clearance_of(*to) < min_clearance_m) return;
  const double cell = grid.cell_m();
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  cost_m_[static_cast<std::size_t>(*to)] = 0.0;
  open.emplace(0.0, *to);
  while (!open.empty()) {
    const auto [c, u] = open.top();
    open.pop();
    if (c > cost_m_[static_cast<std::size_t>(u)]) continue;
    const int ux = u % nx, uy = u / nx;
    for (int k = 0; k < 8; ++k) {
      const int x = ux + kDx[k], y = uy + kDy[k];
      if (x < 0 || y < 0 || x >= nx || y >= ny) continue;
      const int v = y * nx + x;
      if (grid.clearance_of(v) < min_clearance_m) continue;
      const double through = c + cell * (k < 4 ? 1.0 : M_SQRT2);
      if (through < cost_m_[static_cast<std::size_t>(v)]) {
        cost_m_[static_cast<std::size_t>(v)] = through;
        next_[static_cast<std::size_t>(v)] = u;
        open.emplace(through, v);
      }
    }
  }
}

bool RouteField::reaches(const Eigen::Vector2d& p) const {
  const auto c = grid_.cell_of(p);
  return c && std::isfinite(cost_m_[static_cast<std::size_t>(*c)]);
}

std::optional<std::pair<int, double>> RouteField::entry(const Eigen::Vector2d& p, double reach_m) const {
  if (const auto c = grid_.cell_of(p); c && std::isfinite(cost_m_[static_cast<std::size_t>(*c)]))
    return std::make_pair(*c, cost_m_[static_cast<std::size_t>(*c)]);
  // The nearest reached cell within reach, by its cost plus the straight way to it.
  const double cell = grid_.cell_m();
  const int r = static_cast<int>(std::ceil(reach_m / cell));
  const Eigen::Vector2d q = p - grid_.centre(0);
  const int cx = static_cast<int>(std::lround(q.x() / cell)), cy = static_cast<int>(std::lround(q.y() / cell));
  std::optional<std::pair<int, double>> best;
  for (int y = std::max(0, cy - r); y <= std::min(grid_.height() - 1, cy + r); ++y)
    for (int x = std::max(0, cx - r); x <= std::min(grid_.width() - 1, cx + r); ++x) {
      const int v = y * grid_.width() + x;
      const double cost = cost_m_[static_cast<std::size_t>(v)];
      if (!std::isfinite(cost)) continue;
      const double straight = (grid_.centre(v) - p).norm();
      if (straight > reach_m) continue;
      if (!best || cost + straight < best->second) best = std::make_pair(v, cost + straight);
    }
  return best;
}

std::optional<double> RouteField::distance_from(const Eigen::Vector2d& p, double reach_m) const {
  const auto e = entry(p, reach_m);
  if (!e) return std::nullopt;
  return e->second;
}

std::vector<Eigen::Vector2d> RouteField::route_from(const Eigen::Vector2d& p, double length_m, double reach_m) const {
  std::vector<Eigen::Vector2d> route{p};
  const auto e = entry(p, reach_m);
  if (!e) return route;
  double walked = 0.0;
  for (int v = e->first; v != -1 && walked < length_m; v = next_[static_cast<std::size_t>(v)]) {
    const Eigen::Vector2d c = grid_.centre(v);
    walked += (c - route.back()).norm();
    route.push_back(c);
  }
  return route;
}

}  // namespace flockxr::sim
