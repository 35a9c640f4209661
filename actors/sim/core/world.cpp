#include "sim/core/world.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace flockxr::sim {
namespace {

/// Slab test; entry distance of the ray into the box, if within [0, max_t].
std::optional<double> ray_box(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Box& b, double max_t) {
  double t0 = 0.0, t1 = max_t;
  for (int a = 0; a < 3; ++a) {
    if (std::abs(d[a]) < 1e-12) {
      if (o[a] < b.min[a] || o[a] > b.max[a]) return std::nullopt;
      continue;
    }
    const double inv = 1.0 / d[a];
    double near = (b.min[a] - o[a]) * inv, far = (b.max[a] - o[a]) * inv;
    if (near > far) std::swap(near, far);
    t0 = std::max(t0, near);
    t1 = std::min(t1, far);
    if (t0 > t1) return std::nullopt;
  }
  return t0;
}

std::optional<double> ray_cylinder(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Cylinder& c, double max_t) {
  const Eigen::Vector2d oc(o.x() - c.center_xy.x(), o.y() - c.center_xy.y());
  const Eigen::Vector2d dxy(d.x(), d.y());
  const double r2 = c.radius_m * c.radius_m;
  double t_in = 0.0, t_out = max_t;
  const double a = dxy.squaredNorm();
  if (a < 1e-12) {
    if (oc.squaredNorm() > r2) return std::nullopt;
  } else {
    const double b = oc.dot(dxy), cc = oc.squaredNorm() - r2;
    const double disc = b * b - a * cc;
    if (disc < 0) return std::nullopt;
    const double s = std::sqrt(disc);
    t_in = std::max(t_in, (-b - s) / a);
    t_out = std::min(t_out, (-b + s) / a);
  }
  if (std::abs(d.z()) < 1e-12) {
    if (o.z() < c.z_min_m || o.z() > c.z_max_m) return std::nullopt;
  } else {
    double near = (c.z_min_m - o.z()) / d.z(), far = (c.z_max_m - o.z()) / d.z();
    if (near > far) std::swap(near, far);
    t_in = std::max(t_in, near);
    t_out = std::min(t_out, far);
  }
  if (t_in > t_out) return std::nullopt;
  return t_in;
}

double box_distance(const Eigen::Vector3d& p, const Box& b) {
  const Eigen::Vector3d outside = (b.min - p).cwiseMax(p - b.max).cwiseMax(0.0);
  return outside.norm();
}

double cylinder_distance(const Eigen::Vector3d& p, const Cylinder& c) {
  const double radial = std::max(0.0, std::hypot(p.x() - c.center_xy.x(), p.y() - c.center_xy.y()) - c.radius_m);
  const double vertical = std::max({0.0, c.z_min_m - p.z(), p.z() - c.z_max_m});
  return std::hypot(radial, vertical);
}

}  // namespace

World::World(std::vector<Box> boxes, std::vector<Cylinder> cylinders, bool has_floor)
    : boxes_(std::move(boxes)), cylinders_(std::move(cylinders)), has_floor_(has_floor) {}

std::optional<double> World::raycast(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir,
                                     double max_range_m) const {
  double best = max_range_m;
  bool hit = false;
  if (has_floor_ && dir.z() < -1e-12 && origin.z() > 0.0) {
    const double t = -origin.z() / dir.z();
    if (t < best) best = t, hit = true;
  }
  for (const Box& b : boxes_)
    if (auto t = ray_box(origin, dir, b, best)) best = *t, hit = true;
  for (const Cylinder& c : cylinders_)
    if (auto t = ray_cylinder(origin, dir, c, best)) best = *t, hit = true;
  if (!hit) return std::nullopt;
  return best;
}

double World::distance_to_obstacles(const Eigen::Vector3d& p) const {
  double best = std::numeric_limits<double>::infinity();
  for (const Box& b : boxes_) best = std::min(best, box_distance(p, b));
  for (const Cylinder& c : cylinders_) best = std::min(best, cylinder_distance(p, c));
  return best;
}

}  // namespace flockxr::sim
