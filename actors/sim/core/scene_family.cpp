#include "sim/core/scene_family.hpp"

#include "sim/core/clearance_grid.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <tuple>

namespace flockxr::sim {

const char* to_string(SceneClass c) {
  switch (c) {
    case SceneClass::kTwoColumns: return "two_columns";
    case SceneClass::kColumnRow: return "column_row";
    case SceneClass::kDoorway: return "doorway";
    case SceneClass::kClutter: return "clutter";
  }
  return "unknown";
}

namespace {

/// Uniform draws that are the same on every standard library (std::uniform_real_distribution is not).
class Draw {
 public:
  Draw(unsigned family_seed, std::size_t index, int attempt) {
    std::seed_seq seq{family_seed, static_cast<unsigned>(index), static_cast<unsigned>(attempt), 0x5ce9eu};
    rng_.seed(seq);
  }
  double uniform(double lo, double hi) { return lo + (hi - lo) * (static_cast<double>(rng_()) / 4294967296.0); }
  int integer(int lo, int hi) { return lo + static_cast<int>(rng_() % static_cast<unsigned>(hi - lo + 1)); }
  bool coin() { return (rng_() & 1u) != 0; }
  double sign() { return coin() ? 1.0 : -1.0; }

 private:
  std::mt19937 rng_;
};

std::string format(const char* pattern, double a, double b = 0.0, double c = 0.0) {
  char buf[160];
  std::snprintf(buf, sizeof buf, pattern, a, b, c);
  return buf;
}

/// A box standing on the floor over [x0, x1] x [y0, y1].
Box column(double x0, double x1, double y0, double y1, double height) {
  return Box{Eigen::Vector3d(x0, y0, 0.0), Eigen::Vector3d(x1, y1, height)};
}

/// The scene's layout before the solvability check.
struct Layout {
  std::vector<Box> boxes;
  std::vector<Cylinder> cylinders;
  std::string description;
};

/// The straight line start -> goal, as y at a given x.
struct Line {
  Eigen::Vector3d start, goal;
  double y_at(double x) const { return start.y() + (x - start.x()) / (goal.x() - start.x()) * (goal.y() - start.y()); }
};

Layout two_columns(Draw& d, const Line& line, const SceneFamilyConfig& c) {
  const double x0 = line.start.x() + d.uniform(2.0, 3.2), depth = d.uniform(0.4, 0.8);
  const double width_left = d.uniform(0.6, 1.2), width_right = d.uniform(0.6, 1.2);
  const double gap = d.uniform(c.gap_min_m, c.gap_max_m), offset = d.uniform(-1.2, 1.2);
  const double centre = line.y_at(x0 + 0.5 * depth) + offset;
  Layout l;
  l.boxes.push_back(column(x0, x0 + depth, centre + 0.5 * gap, centre + 0.5 * gap + width_left, c.obstacle_height_m));
  l.boxes.push_back(column(x0, x0 + depth, centre - 0.5 * gap - width_right, centre - 0.5 * gap, c.obstacle_height_m));
  l.description = format("gap %.2f m, centre %+.2f m off the line, columns at %.2f m", gap, offset, x0 - line.start.x());
  return l;
}

Layout column_row(Draw& d, const Line& line, const SceneFamilyConfig& c) {
  const int n = d.integer(3, 5);
  const double x0 = line.start.x() + d.uniform(2.2, 3.2);
  // Lateral extents first (column widths and gaps), then the row is shifted across the line.
  std::vector<double> widths(static_cast<std::size_t>(n)), gaps(static_cast<std::size_t>(n - 1));
  std::vector<bool> round(static_cast<std::size_t>(n));
  double span = 0.0, narrowest = 1e9;
  for (int i = 0; i < n; ++i) {
    round[static_cast<std::size_t>(i)] = d.coin();
    widths[static_cast<std::size_t>(i)] = round[static_cast<std::size_t>(i)] ? 2.0 * d.uniform(0.2, 0.4) : d.uniform(0.4, 0.8);
    span += widths[static_cast<std::size_t>(i)];
    if (i + 1 < n) {
      gaps[static_cast<std::size_t>(i)] = d.uniform(c.gap_min_m, c.gap_max_m);
      span += gaps[static_cast<std::size_t>(i)];
      narrowest = std::min(narrowest, gaps[static_cast<std::size_t>(i)]);
    }
  }
  const double where = d.uniform(0.2, 0.8);  // where along the row the straight line crosses it
  double y = line.y_at(x0) - where * span;
  Layout l;
  for (int i = 0; i < n; ++i) {
    const double w = widths[static_cast<std::size_t>(i)], x = x0 + d.uniform(-0.4, 0.4);
    if (round[static_cast<std::size_t>(i)]) {
      l.cylinders.push_back(Cylinder{Eigen::Vector2d(x + 0.5 * w, y + 0.5 * w), 0.5 * w, 0.0, c.obstacle_height_m});
    } else {
      l.boxes.push_back(column(x, x + w, y, y + w, c.obstacle_height_m));
    }
    y += w + (i + 1 < n ? gaps[static_cast<std::size_t>(i)] : 0.0);
  }
  l.description = format("%.0f columns, narrowest gap %.2f m, the line crosses the row at %.0f %%", n, narrowest, 100.0 * where);
  return l;
}

Layout doorway(Draw& d, const Line& line, const SceneFamilyConfig& c, double y_lo, double y_hi) {
  const double x0 = line.start.x() + d.uniform(2.2, 3.4), thickness = d.uniform(0.2, 0.4);
  const double width = d.uniform(c.gap_min_m, c.gap_max_m), offset = d.sign() * d.uniform(0.6, 2.2);
  const double centre = line.y_at(x0) + offset;
  Layout l;
  l.boxes.push_back(column(x0, x0 + thickness, y_lo, centre - 0.5 * width, c.obstacle_height_m));
  l.boxes.push_back(column(x0, x0 + thickness, centre + 0.5 * width, y_hi, c.obstacle_height_m));
  l.description = format("doorway %.2f m, centre %+.2f m off the line, wall at %.2f m", width, offset, x0 - line.start.x());
  return l;
}

Layout clutter(Draw& d, const Line& line, const SceneFamilyConfig& c) {
  const int n = d.integer(6, 12);
  const double x_lo = line.start.x() + 1.6, x_hi = line.goal.x() - 1.0;
  Layout l;
  int round = 0;
  for (int i = 0; i < n; ++i) {
    const double x = d.uniform(x_lo, x_hi), y = line.y_at(x) + d.uniform(-2.5, 2.5);
    if (d.coin()) {
      l.cylinders.push_back(Cylinder{Eigen::Vector2d(x, y), d.uniform(0.1, 0.3), 0.0, c.obstacle_height_m});
      ++round;
    } else {
      const double sx = d.uniform(0.2, 0.5), sy = d.uniform(0.2, 0.5);
      l.boxes.push_back(column(x - 0.5 * sx, x + 0.5 * sx, y - 0.5 * sy, y + 0.5 * sy, c.obstacle_height_m));
    }
  }
  l.description = format("%.0f obstacles (%.0f round)", n, round);
  return l;
}

}  // namespace

std::pair<Eigen::Vector2d, Eigen::Vector2d> route_area(const Eigen::Vector3d& start, const Eigen::Vector3d& goal) {
  const Eigen::Vector2d lo = start.head<2>().cwiseMin(goal.head<2>()), hi = start.head<2>().cwiseMax(goal.head<2>());
  return {lo - Eigen::Vector2d(1.5, 4.0), hi + Eigen::Vector2d(1.5, 4.0)};
}

std::optional<Scene> draw_scene(std::size_t index, unsigned family_seed, const SceneFamilyConfig& config) {
  Scene scene;
  scene.index = index;
  scene.kind = kSceneClasses[index % kSceneClasses.size()];
  const int draws = std::max(1, config.max_draws);
  for (int attempt = 0; attempt < draws; ++attempt) {
    Draw d(family_seed, index, attempt);
    Line line;
    line.start = Eigen::Vector3d(d.uniform(-1.0, 1.0), d.uniform(-1.0, 1.0), config.flight_height_m);
    line.goal = line.start + Eigen::Vector3d(d.uniform(5.5, 7.0), d.uniform(-1.0, 1.0), 0.0);
    scene.start = line.start;
    scene.goal = line.goal;
    std::tie(scene.area_min, scene.area_max) = route_area(line.start, line.goal);
    Layout layout;
    switch (scene.kind) {
      case SceneClass::kTwoColumns: layout = two_columns(d, line, config); break;
      case SceneClass::kColumnRow: layout = column_row(d, line, config); break;
      case SceneClass::kDoorway: layout = doorway(d, line, config, scene.area_min.y() - 2.0, scene.area_max.y() + 2.0); break;
      case SceneClass::kClutter: layout = clutter(d, line, config); break;
    }
    scene.world = World(std::move(layout.boxes), std::move(layout.cylinders), true);
    scene.description = std::move(layout.description);
    scene.draws = attempt + 1;

    // The team takes off clear of everything, the goal is reachable within its tolerance ...
    const bool start_clear =
        scene.world.distance_to_obstacles(scene.start) >= config.team_radius_m + config.clearance_m + 0.2;
    const bool goal_clear = scene.world.distance_to_obstacles(scene.goal) >= config.goal_tolerance_m + config.clearance_m;
    if (!start_clear || !goal_clear) continue;
    // ... and a route of the planner's clearance joins them on the true geometry.
    const ClearanceGrid grid(scene.world, scene.area_min, scene.area_max, config.check_cell_m, config.flight_height_m);
    if (!grid.shortest_route(scene.start.head<2>(), scene.goal.head<2>(), config.clearance_m)) continue;
    scene.widest_clearance_m = grid.widest_clearance(scene.start.head<2>(), scene.goal.head<2>());
    return scene;
  }
  return std::nullopt;
}

SceneFamily draw_family(std::size_t count, unsigned family_seed, const SceneFamilyConfig& config) {
  SceneFamily family;
  family.scenes.reserve(count);
  for (std::size_t i = 0; i < count; ++i) {
    auto scene = draw_scene(i, family_seed, config);
    if (!scene) {
      family.error = "scene " + std::to_string(i) + " (" + to_string(kSceneClasses[i % kSceneClasses.size()]) +
                     "): no solvable draw in " + std::to_string(std::max(1, config.max_draws)) + " tries";
      return family;
    }
    family.scenes.push_back(std::move(*scene));
  }
  return family;
}

}  // namespace flockxr::sim
