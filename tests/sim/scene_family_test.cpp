#include "sim/core/clearance_grid.hpp"
#include "sim/core/scene_family.hpp"

#include <doctest/doctest.h>

#include "paper_world.hpp"

#include <algorithm>
#include <cmath>
#include <set>

using namespace flockxr::sim;
using Eigen::Vector2d;
using Eigen::Vector3d;

namespace {

using test::paper_world;

double max_lateral(const ClearanceRoute& r) {
  double m = 0.0;
  for (const auto& p : r.points) m = std::max(m, std::abs(p.y() + 0.1));
  return m;
}

/// The smallest true clearance along a route, sampled every 1 cm at the given height.
double true_clearance(const World& w, const ClearanceRoute& r, double z) {
  double best = 1e9;
  for (std::size_t i = 1; i < r.points.size(); ++i) {
    const Vector2d a = r.points[i - 1], b = r.points[i];
    const int n = std::max(1, static_cast<int>((b - a).norm() / 0.01));
    for (int k = 0; k <= n; ++k) {
      const Vector2d p = a + (b - a) * (static_cast<double>(k) / n);
      best = std::min(best, w.distance_to_obstacles(Vector3d(p.x(), p.y(), z)));
    }
  }
  return best;
}

}  // namespace

TEST_CASE("the clearance grid finds the gap, measures its bottleneck and refuses a route too wide for it") {
  const World w = paper_world();
  const ClearanceGrid grid(w, Vector2d(-1.5, -4.1), Vector2d(7.0, 3.9), 0.05, 1.0);
  const Vector2d start(0.0, -0.1), goal(5.5, -0.1);
  const auto through = grid.shortest_route(start, goal, 0.5);
  REQUIRE(through);
  CHECK(max_lateral(*through) < 0.35);  // straight through the gap
  CHECK(through->clearance_m >= 0.5);
  CHECK(true_clearance(w, *through, 1.0) >= 0.5 - 0.05);
  CHECK(through->length_m == doctest::Approx(5.5).epsilon(0.02));
  // The gap keeps at most its half-width, 0.8 m; going round keeps as much as the area allows.
  const ClearanceGrid boxed(w, Vector2d(-1.5, -1.7), Vector2d(7.0, 1.5), 0.05, 1.0);
  CHECK(boxed.widest_clearance(start, goal) == doctest::Approx(0.8).epsilon(0.08));
  CHECK(grid.widest_clearance(start, goal) > 1.5);
  // An end inside an obstacle or outside the area has no route.
  CHECK_FALSE(grid.shortest_route(Vector2d(2.7, 1.0), goal, 0.1));
  CHECK_FALSE(grid.shortest_route(Vector2d(50, 0), goal, 0.1));
  CHECK(grid.widest_clearance(Vector2d(50, 0), goal) == 0.0);
}

TEST_CASE("the safest route goes round the paper's columns when the gap is narrower than enough, else through it") {
  const World w = paper_world();
  const ClearanceGrid grid(w, Vector2d(-1.5, -4.1), Vector2d(7.0, 3.9), 0.05, 1.0);
  const auto round = grid.safest_route(Vector2d(0.0, 0.0), Vector2d(5.5, -0.1), 1.0);
  REQUIRE(round);
  CHECK(max_lateral(*round) > 2.4);  // beyond a column's outer face (1.5 or -1.7) by the clearance
  CHECK(true_clearance(w, *round, 1.0) >= 1.0 - 0.05);
  const auto gap = grid.safest_route(Vector2d(0.0, -0.1), Vector2d(5.5, -0.1), 0.7);
  REQUIRE(gap);
  CHECK(max_lateral(*gap) < 0.35);
}

TEST_CASE("a scene depends only on its family seed and index") {
  const SceneFamilyConfig c;
  const auto a = draw_scene(5, 7, c), b = draw_scene(5, 7, c), other = draw_scene(5, 8, c);
  REQUIRE(a);
  REQUIRE(b);
  REQUIRE(other);
  CHECK(a->start == b->start);
  CHECK(a->goal == b->goal);
  CHECK(a->description == b->description);
  REQUIRE(a->world.boxes().size() == b->world.boxes().size());
  for (std::size_t i = 0; i < a->world.boxes().size(); ++i) CHECK(a->world.boxes()[i].min == b->world.boxes()[i].min);
  CHECK(a->start != other->start);
  // Drawing more scenes does not change the first ones.
  const auto few = draw_family(3, 7, c), more = draw_family(6, 7, c);
  REQUIRE(few.error.empty());
  REQUIRE(more.error.empty());
  for (std::size_t i = 0; i < 3; ++i) CHECK(few.scenes[i].goal == more.scenes[i].goal);
  CHECK(more.scenes[5].goal == a->goal);
}

TEST_CASE("every scene of a family is of its class, within its ranges, clear at both ends and solvable") {
  const SceneFamilyConfig c;
  const auto family = draw_family(40, 1, c);
  REQUIRE(family.error.empty());
  REQUIRE(family.scenes.size() == 40);
  std::set<int> offsets_against_voxels;
  for (const Scene& s : family.scenes) {
    CAPTURE(s.index);
    CAPTURE(s.description);
    CHECK(s.kind == kSceneClasses[s.index % kSceneClassCount]);
    CHECK(s.world.distance_to_obstacles(s.start) >= c.team_radius_m + c.clearance_m);
    CHECK(s.world.distance_to_obstacles(s.goal) >= c.goal_tolerance_m + c.clearance_m);
    CHECK((s.goal - s.start).norm() > 5.0);
    const auto& boxes = s.world.boxes();
    switch (s.kind) {
      case SceneClass::kTwoColumns: {
        REQUIRE(boxes.size() == 2);
        CHECK(s.world.cylinders().empty());
        const double gap = boxes[0].min.y() - boxes[1].max.y();
        CHECK(gap >= c.gap_min_m);
        CHECK(gap <= c.gap_max_m);
        offsets_against_voxels.insert(static_cast<int>(std::floor(std::fmod(boxes[0].min.y() + 100.0, 0.2) / 0.05)));
        break;
      }
      case SceneClass::kColumnRow:
        CHECK(boxes.size() + s.world.cylinders().size() >= 3);
        CHECK(boxes.size() + s.world.cylinders().size() <= 5);
        break;
      case SceneClass::kDoorway: {
        REQUIRE(boxes.size() == 2);
        const double width = boxes[1].min.y() - boxes[0].max.y();
        CHECK(width >= c.gap_min_m);
        CHECK(width <= c.gap_max_m);
        CHECK(boxes[0].min.y() < s.area_min.y());  // the wall spans the area: the doorway is the way
        CHECK(boxes[1].max.y() > s.area_max.y());
        // Off the straight line: the doorway's centre is at least 0.6 m from it.
        const double x = boxes[0].min.x(), t = (x - s.start.x()) / (s.goal.x() - s.start.x());
        const double line_y = s.start.y() + t * (s.goal.y() - s.start.y());
        CHECK(std::abs(0.5 * (boxes[0].max.y() + boxes[1].min.y()) - line_y) >= 0.6);
        break;
      }
      case SceneClass::kClutter:
        CHECK(boxes.size() + s.world.cylinders().size() >= 6);
        CHECK(boxes.size() + s.world.cylinders().size() <= 12);
        break;
      case SceneClass::kPocket: {
        REQUIRE(boxes.size() == 3);
        // The back wall crosses the straight line, open toward the start: the side walls reach
        // back from it toward the start.
        const double x = boxes[0].min.x(), t = (x - s.start.x()) / (s.goal.x() - s.start.x());
        const double line_y = s.start.y() + t * (s.goal.y() - s.start.y());
        CHECK(boxes[0].min.y() < line_y);
        CHECK(boxes[0].max.y() > line_y);
        CHECK(boxes[1].min.x() < boxes[0].min.x() - 1.0);
        CHECK(boxes[2].min.x() < boxes[0].min.x() - 1.0);
        CHECK(boxes[0].max.x() < s.goal.x());
        break;
      }
      case SceneClass::kWideWall: {
        REQUIRE(boxes.size() == 1);
        // Its end is farther than the horizon from the straight line.
        const double x = boxes[0].min.x(), t = (x - s.start.x()) / (s.goal.x() - s.start.x());
        const double line_y = s.start.y() + t * (s.goal.y() - s.start.y());
        CHECK(std::min(std::abs(boxes[0].min.y() - line_y), std::abs(boxes[0].max.y() - line_y)) >= c.horizon_m - 1e-9);
        CHECK((boxes[0].min.y() < s.area_min.y()) != (boxes[0].max.y() > s.area_max.y()));  // open at one end only
        break;
      }
      case SceneClass::kDeadEnd: {
        REQUIRE(boxes.size() == 4);
        CHECK(boxes[0].min.y() < s.area_min.y());
        CHECK(boxes[2].max.y() > s.area_max.y());
        // The cap closes one of the two corridors at the barrier's far face.
        CHECK(boxes[3].max.x() == doctest::Approx(boxes[0].max.x()));
        break;
      }
      case SceneClass::kSBend: {
        REQUIRE(boxes.size() == 2);
        CHECK(boxes[1].min.x() > boxes[0].max.x() + 1.0);
        // Open on opposite sides: one wall reaches below the area, the other above it.
        CHECK((boxes[0].min.y() < s.area_min.y()) == (boxes[1].max.y() > s.area_max.y()));
        CHECK((boxes[0].min.y() < s.area_min.y()) != (boxes[0].max.y() > s.area_max.y()));
        break;
      }
      case SceneClass::kOwnScene: FAIL("a family never draws a scenario's own scene"); break;
    }
    // The classes that defeat a local planner block the straight line with the planner's clearance.
    if (s.kind == SceneClass::kPocket || s.kind == SceneClass::kWideWall || s.kind == SceneClass::kDeadEnd ||
        s.kind == SceneClass::kSBend) {
      double closest = 1e9;
      for (int k = 0; k <= 200; ++k) closest = std::min(closest, s.world.distance_to_obstacles(s.start + (s.goal - s.start) * (k / 200.0)));
      CHECK(closest < c.clearance_m);
    }
    // Solvable, checked again on a finer grid and against the true distances.
    const ClearanceGrid fine(s.world, s.area_min, s.area_max, 0.04, c.flight_height_m);
    const auto route = fine.shortest_route(s.start.head<2>(), s.goal.head<2>(), c.clearance_m);
    REQUIRE(route);
    CHECK(true_clearance(s.world, *route, c.flight_height_m) >= c.clearance_m - 0.04);
    CHECK(s.widest_clearance_m >= c.clearance_m);
  }
  // The gaps' faces fall anywhere against the 0.2 m voxels, not on one phase.
  CHECK(offsets_against_voxels.size() >= 3);
}
