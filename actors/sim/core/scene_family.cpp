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
    case SceneClass::kPocket: return "pocket";
    case SceneClass::kWideWall: return "wide_wall";
    case SceneClass::kDeadEnd: return "dead_end";
    case SceneClass::kSBend: return "s_bend";
    case SceneClass::kOwnScene: return "own_scene";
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

/// A U open toward the start: a back wall across the way, on or near the straight line, and
/// two side walls reaching back toward the start. The goal lies behind the back wall.
Layout pocket(Draw& d, const Line& line, const SceneFamilyConfig& c) {
  const double x_back = line.start.x() + d.uniform(3.0, 4.0), t = d.uniform(0.2, 0.35);
  const double width = d.uniform(2.8, 3.8), depth = d.uniform(1.4, 2.4), offset = d.uniform(-0.6, 0.6);
  const double centre = line.y_at(x_back) + offset, lo = centre - 0.5 * width, hi = centre + 0.5 * width;
  Layout l;
  l.boxes.push_back(column(x_back, x_back + t, lo, hi, c.obstacle_height_m));
  l.boxes.push_back(column(x_back - depth, x_back + t, lo, lo + t, c.obstacle_height_m));
  l.boxes.push_back(column(x_back - depth, x_back + t, hi - t, hi, c.obstacle_height_m));
  l.description = format("pocket %.2f m wide, %.2f m deep, centre %+.2f m off the line", width, depth, offset) +
                  format(", back wall at %.2f m", x_back - line.start.x());
  return l;
}

/// A wall across the way from beyond one side of the area to an end the planner's horizon to
/// 0.5 m more past the line on the other (wider than the horizon on either side of the line):
/// the way is round that end.
Layout wide_wall(Draw& d, const Line& line, const SceneFamilyConfig& c, double y_lo, double y_hi) {
  const double x0 = line.start.x() + d.uniform(2.4, 3.4), t = d.uniform(0.2, 0.4);
  const double end = d.uniform(c.horizon_m, c.horizon_m + 0.5), side = d.sign();
  const double y_end = line.y_at(x0) + side * end;
  Layout l;
  l.boxes.push_back(side > 0 ? column(x0, x0 + t, y_lo, y_end, c.obstacle_height_m)
                             : column(x0, x0 + t, y_end, y_hi, c.obstacle_height_m));
  l.description = format("wall at %.2f m, its end %+.2f m off the line", x0 - line.start.x(), side * end);
  return l;
}

/// A barrier across the whole area with two corridors through it: the one on the line is
/// closed at its far end, the open one beside it.
Layout dead_end(Draw& d, const Line& line, const SceneFamilyConfig& c, double y_lo, double y_hi) {
  const double x0 = line.start.x() + d.uniform(1.8, 2.4), length = d.uniform(1.4, 2.2);
  const double closed = d.uniform(c.gap_min_m, c.gap_max_m), open = d.uniform(c.gap_min_m, c.gap_max_m);
  const double divider = d.uniform(0.3, 0.6), cap = d.uniform(0.2, 0.3), side = d.sign();
  const double centre = line.y_at(x0 + 0.5 * length) + d.uniform(-0.3, 0.3);
  // Lateral edges of the closed corridor, then the divider and the open corridor on `side`.
  const double c_lo = centre - 0.5 * closed, c_hi = centre + 0.5 * closed;
  const double o_lo = side > 0 ? c_hi + divider : c_lo - divider - open, o_hi = o_lo + open;
  const double x1 = x0 + length, h = c.obstacle_height_m;
  Layout l;
  if (side > 0) {
    l.boxes.push_back(column(x0, x1, y_lo, c_lo, h));
    l.boxes.push_back(column(x0, x1, c_hi, o_lo, h));
    l.boxes.push_back(column(x0, x1, o_hi, y_hi, h));
  } else {
    l.boxes.push_back(column(x0, x1, y_lo, o_lo, h));
    l.boxes.push_back(column(x0, x1, o_hi, c_lo, h));
    l.boxes.push_back(column(x0, x1, c_hi, y_hi, h));
  }
  l.boxes.push_back(column(x1 - cap, x1, c_lo, c_hi, h));
  l.description = format("closed corridor %.2f m, open %.2f m ", closed, open) + (side > 0 ? "left" : "right") +
                  format(", %.2f m long at %.2f m", length, x0 - line.start.x());
  return l;
}

/// Two walls across the way: the first reaches from beyond one side of the area to 0.5-1.5 m
/// past the line on the other, the second, 1.7-2.2 m behind it, the other way round.
Layout s_bend(Draw& d, const Line& line, const SceneFamilyConfig& c, double y_lo, double y_hi) {
  const double x1 = line.start.x() + d.uniform(1.8, 2.3), x2 = x1 + d.uniform(1.7, 2.2);
  const double t1 = d.uniform(0.2, 0.35), t2 = d.uniform(0.2, 0.35);
  const double e1 = d.uniform(0.5, 1.5), e2 = d.uniform(0.5, 1.5), side = d.sign();
  const double h = c.obstacle_height_m;
  // Wall 1 is open on `side`, wall 2 on the other.
  const double end1 = line.y_at(x1) + side * e1, end2 = line.y_at(x2) - side * e2;
  Layout l;
  l.boxes.push_back(side > 0 ? column(x1, x1 + t1, y_lo, end1, h) : column(x1, x1 + t1, end1, y_hi, h));
  l.boxes.push_back(side > 0 ? column(x2, x2 + t2, end2, y_hi, h) : column(x2, x2 + t2, y_lo, end2, h));
  l.description = format("walls at %.2f and %.2f m, ", x1 - line.start.x(), x2 - line.start.x()) +
                  format("ends %+.2f and %+.2f m off the line", side * e1, -side * e2);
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
    // Walls that span the way reach 2 m beyond the area the routes are searched in.
    const double lo_y = scene.area_min.y() - 2.0, hi_y = scene.area_max.y() + 2.0;
    Layout layout;
    switch (scene.kind) {
      case SceneClass::kTwoColumns: layout = two_columns(d, line, config); break;
      case SceneClass::kColumnRow: layout = column_row(d, line, config); break;
      case SceneClass::kDoorway: layout = doorway(d, line, config, lo_y, hi_y); break;
      case SceneClass::kClutter: layout = clutter(d, line, config); break;
      case SceneClass::kPocket: layout = pocket(d, line, config); break;
      case SceneClass::kWideWall: layout = wide_wall(d, line, config, lo_y, hi_y); break;
      case SceneClass::kDeadEnd: layout = dead_end(d, line, config, lo_y, hi_y); break;
      case SceneClass::kSBend: layout = s_bend(d, line, config, lo_y, hi_y); break;
      case SceneClass::kOwnScene: break;  // never drawn: kSceneClasses does not hold it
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
