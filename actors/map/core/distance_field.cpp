#include "map/core/distance_field.hpp"

#include "map/core/occupancy_map.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace flockxr::map {
namespace {

constexpr float kFar = 1e20f;

/// Felzenszwalb-Huttenlocher 1D squared distance transform of `n` samples read from and
/// written to `data` with `stride`. `f`, `v`, `z` are scratch buffers of at least n(+1).
void transform_line(float* data, long stride, int n, float* f, int* v, float* z) {
  for (int q = 0; q < n; ++q) f[q] = data[q * stride];
  int k = 0;
  v[0] = 0;
  z[0] = -kFar;
  z[1] = kFar;
  for (int q = 1; q < n; ++q) {
    if (f[q] >= kFar) continue;  // an empty parabola never enters the envelope
    if (f[v[k]] >= kFar) {       // the envelope only held empty parabolas so far
      v[k] = q;
      continue;
    }
    float s;
    while (true) {
      s = ((f[q] + float(q) * q) - (f[v[k]] + float(v[k]) * v[k])) / (2.0f * (q - v[k]));
      if (s <= z[k] && k > 0) {
        --k;
        continue;
      }
      break;
    }
    if (s <= z[k]) {  // k == 0 and the new parabola dominates everywhere
      v[0] = q;
      z[1] = kFar;
      continue;
    }
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = kFar;
  }
  if (f[v[0]] >= kFar) return;  // no obstacle on this line: leave it far
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (z[k + 1] < q) ++k;
    const float d = float(q - v[k]);
    data[q * stride] = d * d + f[v[k]];
  }
}

}  // namespace

DistanceField DistanceField::build(const OccupancyMap& map, const Eigen::Vector3d& lo_I, const Eigen::Vector3d& hi_I,
                                   Unknown unknown) {
  DistanceField field;
  const VoxelGrid& grid = map.grid();
  field.resolution_m_ = grid.resolution_m;
  field.inv_res_ = 1.0 / grid.resolution_m;
  if (!lo_I.allFinite() || !hi_I.allFinite() || !grid.in_bounds(lo_I) || !grid.in_bounds(hi_I) ||
      (hi_I.array() < lo_I.array()).any())
    return field;  // empty: distance_at() is 0 everywhere, i.e. nothing is safe

  const Eigen::Vector3i lo(grid.cell_of(lo_I.x()), grid.cell_of(lo_I.y()), grid.cell_of(lo_I.z()));
  const Eigen::Vector3i hi(grid.cell_of(hi_I.x()), grid.cell_of(hi_I.y()), grid.cell_of(hi_I.z()));
  field.origin_cell_ = lo;
  field.dims_ = hi - lo + Eigen::Vector3i::Ones();
  const Eigen::Vector3i& n = field.dims_;
  const std::size_t cells = std::size_t(n.x()) * n.y() * n.z();
  std::vector<float> sq(cells, unknown == Unknown::kOccupied ? 0.0f : kFar);

  const auto to_key = [](const Eigen::Vector3i& c) {
    return VoxelKey{static_cast<std::uint16_t>(c.x() + VoxelGrid::kKeyOffset),
                    static_cast<std::uint16_t>(c.y() + VoxelGrid::kKeyOffset),
                    static_cast<std::uint16_t>(c.z() + VoxelGrid::kKeyOffset)};
  };
  const VoxelKey klo = to_key(lo), khi = to_key(hi);
  const auto index_of = [&](const VoxelKey& k) {
    return (std::size_t(k.z - klo.z) * n.y() + (k.y - klo.y)) * n.x() + (k.x - klo.x);
  };
  if (unknown == Unknown::kOccupied) {
    map.index().for_each_known_in(klo, khi, [&](const VoxelKey& k) { sq[index_of(k)] = kFar; });
  }
  map.index().for_each_occupied_in(klo, khi, [&](const VoxelKey& k) { sq[index_of(k)] = 0.0f; });
  field.occupied_cells_ = static_cast<std::size_t>(std::count(sq.begin(), sq.end(), 0.0f));

  const int longest = std::max({n.x(), n.y(), n.z()});
  std::vector<float> f(longest), z(longest + 1);
  std::vector<int> v(longest);
  const long sx = 1, sy = n.x(), sz = long(n.x()) * n.y();
  for (int k = 0; k < n.z(); ++k)
    for (int j = 0; j < n.y(); ++j) transform_line(&sq[k * sz + j * sy], sx, n.x(), f.data(), v.data(), z.data());
  for (int k = 0; k < n.z(); ++k)
    for (int i = 0; i < n.x(); ++i) transform_line(&sq[k * sz + i], sy, n.y(), f.data(), v.data(), z.data());
  for (int j = 0; j < n.y(); ++j)
    for (int i = 0; i < n.x(); ++i) transform_line(&sq[j * sy + i], sz, n.z(), f.data(), v.data(), z.data());

  field.distance_m_.resize(cells);
  const float res = static_cast<float>(grid.resolution_m);
  for (std::size_t c = 0; c < cells; ++c)
    field.distance_m_[c] = sq[c] >= kFar ? std::numeric_limits<float>::infinity() : std::sqrt(sq[c]) * res;
  return field;
}

Eigen::Vector3d DistanceField::gradient_at(const Eigen::Vector3d& p_I) const {
  Eigen::Vector3d g = Eigen::Vector3d::Zero();
  for (int a = 0; a < 3; ++a) {
    Eigen::Vector3d step = Eigen::Vector3d::Zero();
    step[a] = resolution_m_;
    if (!contains(p_I + step) || !contains(p_I - step)) continue;
    const double hi = distance_at(p_I + step), lo = distance_at(p_I - step);
    if (!std::isfinite(hi) || !std::isfinite(lo)) continue;
    g[a] = (hi - lo) / (2 * resolution_m_);
  }
  return g;
}

double DistanceField::surface_distance_at(const Eigen::Vector3d& p, double within_m) const {
  const Eigen::Vector3i c = cell_of(p);
  if ((c.array() < 0).any() || (c.array() >= dims_.array()).any()) return 0.0;
  const double half_diagonal = 0.5 * std::sqrt(3.0) * resolution_m_;
  const double bound = static_cast<double>(distance_m_[static_cast<std::size_t>(linear(c))]) - (p - cell_center(c)).norm() -
                       half_diagonal;
  if (bound >= within_m) return bound;
  // Every cube nearer than within_m meets the box [p - within_m, p + within_m].
  const Eigen::Vector3i lo = cell_of(p - Eigen::Vector3d::Constant(within_m)).cwiseMax(Eigen::Vector3i::Zero());
  const Eigen::Vector3i hi = cell_of(p + Eigen::Vector3d::Constant(within_m)).cwiseMin(dims_ - Eigen::Vector3i::Ones());
  const double half = 0.5 * resolution_m_;
  double best2 = within_m * within_m;
  for (int z = lo.z(); z <= hi.z(); ++z)
    for (int y = lo.y(); y <= hi.y(); ++y)
      for (int x = lo.x(); x <= hi.x(); ++x) {
        const Eigen::Vector3i k(x, y, z);
        if (distance_m_[static_cast<std::size_t>(linear(k))] != 0.0f) continue;
        const Eigen::Vector3d outside = ((p - cell_center(k)).cwiseAbs().array() - half).max(0.0).matrix();
        best2 = std::min(best2, outside.squaredNorm());
      }
  return std::sqrt(best2);
}

}  // namespace flockxr::map
