#include "sim/core/clearance_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <utility>

namespace flockxr::sim {
namespace {

constexpr int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
constexpr int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};

double route_length(const std::vector<Eigen::Vector2d>& points) {
  double length = 0.0;
  for (std::size_t i = 1; i < points.size(); ++i) length += (points[i] - points[i - 1]).norm();
  return length;
}

}  // namespace

ClearanceGrid::ClearanceGrid(const World& world, const Eigen::Vector2d& min, const Eigen::Vector2d& max, double cell_m,
                             double height_m)
    : min_(min), cell_(std::max(cell_m, 1e-3)) {
  const Eigen::Vector2d size = (max - min).cwiseMax(0.0);
  nx_ = std::max(1, static_cast<int>(std::ceil(size.x() / cell_)));
  ny_ = std::max(1, static_cast<int>(std::ceil(size.y() / cell_)));
  clearance_.resize(static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_));
  for (int iy = 0; iy < ny_; ++iy)
    for (int ix = 0; ix < nx_; ++ix) {
      const Eigen::Vector2d c = centre(index(ix, iy));
      clearance_[static_cast<std::size_t>(index(ix, iy))] = world.distance_to_obstacles(Eigen::Vector3d(c.x(), c.y(), height_m));
    }
}

std::optional<int> ClearanceGrid::cell_of(const Eigen::Vector2d& p) const {
  const Eigen::Vector2d q = (p - min_) / cell_;
  if (!(q.x() >= 0.0 && q.y() >= 0.0)) return std::nullopt;
  const int ix = static_cast<int>(q.x()), iy = static_cast<int>(q.y());
  if (ix >= nx_ || iy >= ny_) return std::nullopt;
  return index(ix, iy);
}

Eigen::Vector2d ClearanceGrid::centre(int cell) const {
  return min_ + cell_ * Eigen::Vector2d(cell % nx_ + 0.5, cell / nx_ + 0.5);
}

double ClearanceGrid::clearance_at(const Eigen::Vector2d& p) const {
  const auto c = cell_of(p);
  return c ? clearance_[static_cast<std::size_t>(*c)] : 0.0;
}

bool ClearanceGrid::segment_clear(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double min_clearance_m) const {
  const double length = (b - a).norm();
  const int samples = std::max(1, static_cast<int>(std::ceil(length / (0.5 * cell_))));
  for (int k = 0; k <= samples; ++k)
    if (clearance_at(a + (b - a) * (static_cast<double>(k) / samples)) < min_clearance_m) return false;
  return true;
}

std::optional<ClearanceRoute> ClearanceGrid::shortest_route(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                                            double min_clearance_m) const {
  const auto from = cell_of(a), to = cell_of(b);
  if (!from || !to) return std::nullopt;
  auto passable = [&](int cell) { return clearance_[static_cast<std::size_t>(cell)] >= min_clearance_m; };
  if (!passable(*from) || !passable(*to)) return std::nullopt;

  // Dijkstra on the 8-connected grid (steps of 1 and sqrt 2 cells).
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> cost(clearance_.size(), inf);
  std::vector<int> parent(clearance_.size(), -1);
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  cost[static_cast<std::size_t>(*from)] = 0.0;
  open.emplace(0.0, *from);
  while (!open.empty()) {
    const auto [c, u] = open.top();
    open.pop();
    if (c > cost[static_cast<std::size_t>(u)]) continue;
    if (u == *to) break;
    const int ux = u % nx_, uy = u / nx_;
    for (int k = 0; k < 8; ++k) {
      const int x = ux + kDx[k], y = uy + kDy[k];
      if (x < 0 || y < 0 || x >= nx_ || y >= ny_) continue;
      const int v = index(x, y);
      if (!passable(v)) continue;
      const double next = c + (k < 4 ? 1.0 : M_SQRT2);
      if (next < cost[static_cast<std::size_t>(v)]) {
        cost[static_cast<std::size_t>(v)] = next;
        parent[static_cast<std::size_t>(v)] = u;
        open.emplace(next, v);
      }
    }
  }
  if (cost[static_cast<std::size_t>(*to)] == inf) return std::nullopt;

  std::vector<Eigen::Vector2d> cells;
  for (int v = *to; v != -1; v = parent[static_cast<std::size_t>(v)]) cells.push_back(centre(v));
  std::reverse(cells.begin(), cells.end());
  cells.front() = a;
  cells.back() = b;
  // String pulling: keep only the corners, every shortcut as clear as the cells it replaces.
  ClearanceRoute route;
  route.points.push_back(a);
  for (std::size_t i = 0; i + 1 < cells.size();) {
    std::size_t j = cells.size() - 1;
    while (j > i + 1 && !segment_clear(cells[i], cells[j], min_clearance_m)) --j;
    route.points.push_back(cells[j]);
    i = j;
  }
  route.length_m = route_length(route.points);
  route.clearance_m = inf;
  for (std::size_t i = 1; i < route.points.size(); ++i) {
    const double length = (route.points[i] - route.points[i - 1]).norm();
    const int samples = std::max(1, static_cast<int>(std::ceil(length / (0.5 * cell_))));
    for (int k = 0; k <= samples; ++k)
      route.clearance_m = std::min(route.clearance_m, clearance_at(route.points[i - 1] + (route.points[i] - route.points[i - 1]) *
                                                                                            (static_cast<double>(k) / samples)));
  }
  return route;
}

double ClearanceGrid::widest_clearance(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const {
  const auto from = cell_of(a), to = cell_of(b);
  if (!from || !to) return 0.0;
  // Maximin Dijkstra: the best bottleneck with which each cell can be reached.
  std::vector<double> best(clearance_.size(), -1.0);
  std::priority_queue<std::pair<double, int>> open;
  best[static_cast<std::size_t>(*from)] = clearance_[static_cast<std::size_t>(*from)];
  open.emplace(best[static_cast<std::size_t>(*from)], *from);
  while (!open.empty()) {
    const auto [w, u] = open.top();
    open.pop();
    if (w < best[static_cast<std::size_t>(u)]) continue;
    if (u == *to) return w;
    const int ux = u % nx_, uy = u / nx_;
    for (int k = 0; k < 8; ++k) {
      const int x = ux + kDx[k], y = uy + kDy[k];
      if (x < 0 || y < 0 || x >= nx_ || y >= ny_) continue;
      const int v = index(x, y);
      const double through = std::min(w, clearance_[static_cast<std::size_t>(v)]);
      if (through > best[static_cast<std::size_t>(v)]) {
        best[static_cast<std::size_t>(v)] = through;
        open.emplace(through, v);
      }
    }
  }
  return 0.0;
}

std::optional<ClearanceRoute> ClearanceGrid::safest_route(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                                          double enough_m) const {
  if (!cell_of(a) || !cell_of(b)) return std::nullopt;
  return shortest_route(a, b, std::min(enough_m, widest_clearance(a, b)));
}

}  // namespace flockxr::sim
