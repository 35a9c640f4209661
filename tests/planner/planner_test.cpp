#include "map/core/occupancy_map.hpp"
#include "planner/core/planner.hpp"
#include "scenes.hpp"
#include "sim/core/world.hpp"
#include "support/scans.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <limits>

using namespace flockxr;
using namespace flockxr::planner;
using Eigen::Vector3d;

namespace {

/// The default configuration without its wall-clock budget (100 ms), which a slow build (the
/// sanitizers) or a loaded machine can exhaust: the expansion limit stays the bound. Every
/// test starts from it.
PlannerConfig untimed() {
  PlannerConfig c;
  c.max_time_ms = 60'000.0;
  return c;
}

PlanRequest from_rest(const Vector3d& start, const Vector3d& goal, const Vector3d& force = Vector3d::Zero()) {
  PlanRequest r;
  r.start.p = start;
  r.final_goal = goal;
  r.user_force_n = force;
  return r;
}

/// Checks the limits on every primitive, analytically and on a dense sampling.
void check_limits(const Trajectory& t, const PlannerConfig& c) {
  for (const Primitive& m : t.primitives()) {
    CHECK(is_feasible(m, c.v_max_mps, c.a_max_mps2));
    for (int i = 0; i <= 100; ++i) {
      const State s = m.at(m.duration_s * i / 100.0);
      CHECK(s.v.cwiseAbs().maxCoeff() <= c.v_max_mps + 1e-9);
      CHECK(s.a.cwiseAbs().maxCoeff() <= c.a_max_mps2 + 1e-9);
    }
  }
}

/// Smallest distance from the trajectory to the world's obstacles [m].
double clearance(const Trajectory& t, const sim::World& world) {
  double best = std::numeric_limits<double>::infinity();
  for (const State& s : t.sample(0.02)) best = std::min(best, world.distance_to_obstacles(s.p));
  return best;
}

bool same_primitives(const Trajectory& a, const Trajectory& b) {
  if (a.primitives().size() != b.primitives().size()) return false;
  for (std::size_t i = 0; i < a.primitives().size(); ++i)
    if (!a.primitives()[i].input.isApprox(b.primitives()[i].input, 1e-12) &&
        !(a.primitives()[i].input.isZero() && b.primitives()[i].input.isZero()))
      return false;
  return true;
}

double max_abs_y(const Trajectory& t) {
  double best = 0.0;
  for (const State& s : t.sample(0.05)) best = std::max(best, std::abs(s.p.y()));
  return best;
}

double mean_y(const Trajectory& t) {
  double sum = 0.0;
  const auto samples = t.sample(0.05);
  for (const State& s : samples) sum += s.p.y();
  return sum / static_cast<double>(samples.size());
}

}  // namespace

TEST_CASE("in free space the plan is the straight, shortest-time lattice path") {
  map::OccupancyMap map;
  const Planner planner(untimed());
  const auto result = planner.plan(from_rest(Vector3d(0, 0, 1), Vector3d(3, 0, 1)), map);
  REQUIRE(result.ok());
  // From rest with 0.5 m/s^2 for 1.3 s, v reaches 0.65 m/s; 1.3 m/s would break v_max = 1, so
  // the fastest lattice path accelerates once and cruises: 0.42, 1.27, 2.11, 2.96 m after
  // 1 .. 4 primitives. Three cannot come within 0.5 m of x = 3. Two more of one duration take
  // it from 2.96 m at 0.65 m/s to the goal at rest.
  const auto& primitives = result.trajectory.primitives();
  REQUIRE(primitives.size() == 6);
  for (std::size_t i = 0; i < 4; ++i) CHECK(primitives[i].duration_s == doctest::Approx(1.3));
  CHECK(primitives[4].duration_s == doctest::Approx(primitives[5].duration_s));
  CHECK(result.stats.duration_s == doctest::Approx(5.2 + 2.0 * primitives[4].duration_s));
  CHECK(max_abs_y(result.trajectory) == doctest::Approx(0.0));
  for (const State& s : result.trajectory.sample(0.1)) CHECK(s.p.z() == doctest::Approx(1.0));
  CHECK(result.trajectory.at(1e9).p.isApprox(Vector3d(3, 0, 1), 1e-9));
  check_limits(result.trajectory, untimed());
  CHECK(result.stats.user_alignment == 0.0);
  CHECK(result.stats.total_cost == doctest::Approx(result.stats.effort + 1.5 * result.stats.duration_s));
}

TEST_CASE("a plan that reaches the final goal ends at it, at rest, also from a start within the goal's tolerance") {
  map::OccupancyMap map;
  const Planner planner(untimed());
  // GIVEN a wall beside the way, so the tail keeps the clearance too
  sim::World world({sim::Box{Vector3d(0.5, 0.7, 0), Vector3d(2.5, 1.0, 2)}}, {}, false);
  test::scan_around(map, world, Vector3d(0, 0, 1));
  for (const Vector3d& goal : {Vector3d(2.3, 0.1, 1.1), Vector3d(1.2, -0.4, 0.9)}) {
    const auto result = planner.plan(from_rest(Vector3d(0, 0, 1), goal), map);
    REQUIRE(result.ok());
    const State end = result.trajectory.at(1e9);
    CHECK((end.p - goal).norm() < 1e-9);
    CHECK(end.v.norm() < 1e-9);
    check_limits(result.trajectory, untimed());
    CHECK(clearance(result.trajectory, world) >= untimed().robot_radius_m - 0.1);
  }
  // WHEN the team starts 0.4 m from the goal (inside the planner's 0.5 m), moving
  // THEN the plan is not empty: it takes the team to the goal and stops there
  PlanRequest near = from_rest(Vector3d(2.0, 0.0, 1.0), Vector3d(2.3, 0.1, 1.1));
  near.start.v = Vector3d(0.2, -0.1, 0);
  const auto result = planner.plan(near, map);
  REQUIRE(result.has_trajectory());
  CHECK((result.trajectory.at(1e9).p - near.final_goal).norm() < 1e-9);
  CHECK(result.trajectory.at(0).v.isApprox(near.start.v));
  // A far goal (projected on the horizon) keeps the lattice's end: the team replans before it
  const auto far = planner.plan(from_rest(Vector3d(0, 0, 1), Vector3d(30, 0, 1)), map);
  CHECK((far.trajectory.at(1e9).p - far.virtual_goal).norm() > 1e-3);
}

TEST_CASE("without the wall-clock budget only the expansions bound the search: a plan repeats under any load") {
  map::OccupancyMap map;
  sim::World world({sim::Box{Vector3d(1.5, -1.0, 0), Vector3d(1.8, 1.0, 2)}}, {}, false);
  test::scan_around(map, world, Vector3d(0, 0, 1));
  PlannerConfig c = untimed();
  c.max_time_ms = 1e-6;  // any search runs longer than this
  c.wall_clock_budget = false;
  const auto a = Planner(c).plan(from_rest(Vector3d(0, 0, 1), Vector3d(3, 0, 1)), map);
  const auto b = Planner(untimed()).plan(from_rest(Vector3d(0, 0, 1), Vector3d(3, 0, 1)), map);
  REQUIRE(a.ok());
  CHECK(a.stats.expansions == b.stats.expansions);
  CHECK(same_primitives(a.trajectory, b.trajectory));
  // WITH the wall-clock budget the same tiny limit cuts the search short
  c.wall_clock_budget = true;
  CHECK(Planner(c).plan(from_rest(Vector3d(0, 0, 1), Vector3d(3, 0, 1)), map).stats.expansions < a.stats.expansions);
}

TEST_CASE("a far goal is projected onto the horizon") {
  map::OccupancyMap map;
  const Planner planner(untimed());
  const auto result = planner.plan(from_rest(Vector3d(0, 0, 1), Vector3d(30, 0, 1)), map);
  REQUIRE(result.ok());
  CHECK(result.virtual_goal.isApprox(Vector3d(3, 0, 1)));
}

TEST_CASE("a wall across the straight line forces a detour that keeps the robot radius") {
  const sim::World world({sim::Box{Vector3d(1.5, -1.2, 0), Vector3d(1.8, 1.2, 4)}}, {}, true);
  map::OccupancyMap map;
  test::scan_around(map, world, Vector3d(0, 0, 1));
  REQUIRE(map.occupied_count() > 50);
  // The sensor sees the wall up to about z = 1.9 m; above it is unknown. Keep the plan in the
  // observed band so that the detour is sideways.
  PlannerConfig band = untimed();
  band.z_min_m = 0.5;
  band.z_max_m = 1.5;
  const Planner planner(band);
  const auto result = planner.plan(from_rest(Vector3d(0, 0, 1), Vector3d(3, 0, 1)), map);
  REQUIRE_MESSAGE(result.ok(), result.reason);
  CHECK(max_abs_y(result.trajectory) > 1.2);
  CHECK(clearance(result.trajectory, world) >= band.robot_radius_m - 0.1);
  check_limits(result.trajectory, band);

  // With unknown space as obstacles, the full band is usable: it cannot sneak over the
  // unseen top of the wall either.
  PlannerConfig cautious = untimed();
  cautious.unknown_is_free = false;
  const auto careful = Planner(cautious).plan(from_rest(Vector3d(0, 0, 1), Vector3d(3, 0, 1)), map);
  if (careful.ok()) CHECK(clearance(careful.trajectory, world) >= cautious.robot_radius_m - 0.1);
  else CHECK_FALSE(careful.reason.empty());
}

TEST_CASE("the user's pull bends the plan toward its side, and no pull leaves the plain plan") {
  const sim::World world({sim::Box{Vector3d(1.5, -0.6, 0), Vector3d(1.8, 0.6, 4)}}, {}, true);
  map::OccupancyMap map;
  test::scan_around(map, world, Vector3d(0, 0, 1));
  PlannerConfig band = untimed();  // stay in the band the sensor has seen (see the wall test)
  band.z_min_m = 0.5;
  band.z_max_m = 1.5;
  const Planner planner(band);
  const Vector3d start(0, 0, 1), goal(3.5, 0, 1);
  const auto plain = planner.plan(from_rest(start, goal), map);
  const auto left = planner.plan(from_rest(start, goal, Vector3d(0.2, 0.4, 0)), map);
  const auto right = planner.plan(from_rest(start, goal, Vector3d(0.2, -0.4, 0)), map);
  REQUIRE(plain.ok());
  REQUIRE(left.ok());
  REQUIRE(right.ok());
  CHECK(mean_y(left.trajectory) > 0.3);
  CHECK(mean_y(right.trajectory) < -0.3);
  CHECK(left.stats.user_alignment > 0.0);

  // Free space: a sideways pull bends an otherwise straight plan.
  map::OccupancyMap empty;
  const auto straight = planner.plan(from_rest(start, goal), empty);
  const auto bent = planner.plan(from_rest(start, goal, Vector3d(0, 0.5, 0)), empty);
  REQUIRE(bent.ok());
  CHECK(max_abs_y(straight.trajectory) == doctest::Approx(0.0));
  CHECK(mean_y(bent.trajectory) > 0.1);

  // Zero force, or the term switched off, gives exactly the plain plan.
  PlannerConfig off = band;
  off.rho_usr = 0.0;
  const auto ignored = Planner(off).plan(from_rest(start, goal, Vector3d(0, 0.5, 0)), map);
  const auto zero = planner.plan(from_rest(start, goal, Vector3d::Zero()), map);
  REQUIRE(ignored.ok());
  REQUIRE(zero.ok());
  CHECK(same_primitives(zero.trajectory, plain.trajectory));
  CHECK(same_primitives(ignored.trajectory, plain.trajectory));
  CHECK_FALSE(same_primitives(left.trajectory, right.trajectory));
}

TEST_CASE("the start state is honoured so that a replan continues the motion") {
  map::OccupancyMap map;
  const Planner planner(untimed());
  PlanRequest r = from_rest(Vector3d(0.3, -0.2, 1.2), Vector3d(3, 1, 1.2));
  r.start.v = Vector3d(0.4, 0.3, 0.0);
  const auto result = planner.plan(r, map);
  REQUIRE(result.ok());
  const State s0 = result.trajectory.at(0.0);
  CHECK(s0.p.isApprox(r.start.p));
  CHECK(s0.v.isApprox(r.start.v));
  const auto& prims = result.trajectory.primitives();
  for (std::size_t i = 1; i < prims.size(); ++i) {
    CHECK((prims[i].start.p - prims[i - 1].end().p).norm() < 1e-12);
    CHECK((prims[i].start.v - prims[i - 1].end().v).norm() < 1e-12);
  }
  check_limits(result.trajectory, planner.config());
}

TEST_CASE("a start faster than v_max is brought back within the limit") {
  map::OccupancyMap map;
  const Planner planner(untimed());
  PlanRequest r = from_rest(Vector3d(0, 0, 1), Vector3d(3, 0, 1));
  r.start.v = Vector3d(1.2, 0, 0);
  const auto result = planner.plan(r, map);
  REQUIRE(result.ok());
  CHECK(std::abs(result.trajectory.primitives().front().end().v.x()) < 1.2);
  CHECK(std::abs(result.trajectory.at(1e9).v.x()) <= 1.0 + 1e-9);
}

TEST_CASE("jerk control plans within velocity and acceleration limits") {
  map::OccupancyMap map;
  PlannerConfig c = untimed();
  c.control = ControlOrder::kJerk;
  c.j_max_mps3 = 0.3;  // 0.39 m/s^2 after one primitive, within a_max
  const Planner planner(c);
  const auto result = planner.plan(from_rest(Vector3d(0, 0, 1), Vector3d(3, 0.5, 1)), map);
  REQUIRE_MESSAGE(result.ok(), result.reason);
  check_limits(result.trajectory, c);
  CHECK((result.trajectory.at(1e9).p - Vector3d(3, 0.5, 1)).norm() <= 0.5);
}

TEST_CASE("plans stay inside the altitude band and the horizon") {
  map::OccupancyMap map;
  PlannerConfig c = untimed();
  c.z_min_m = 0.8;
  c.z_max_m = 1.2;
  const Planner planner(c);
  const auto result = planner.plan(from_rest(Vector3d(0, 0, 1), Vector3d(2, 0, 5)), map);
  REQUIRE(result.ok());
  CHECK(result.virtual_goal.z() == doctest::Approx(1.2));
  for (const State& s : result.trajectory.sample(0.05)) {
    CHECK(s.p.z() >= 0.8 - 1e-9);
    CHECK(s.p.z() <= 1.2 + 1e-9);
    CHECK(s.p.norm() <= 1.0 + c.horizon_m + c.goal_tolerance_m + 1e-6);
  }
}

TEST_CASE("no path: a clear reason and a bounded search, never a hang") {
  // A closed room of 1.6 m around the start; the goal is outside.
  const sim::World room({sim::Box{Vector3d(-1.0, -1.0, 0), Vector3d(-0.8, 1.0, 3.5)},
                         sim::Box{Vector3d(0.8, -1.0, 0), Vector3d(1.0, 1.0, 3.5)},
                         sim::Box{Vector3d(-1.0, -1.0, 0), Vector3d(1.0, -0.8, 3.5)},
                         sim::Box{Vector3d(-1.0, 0.8, 0), Vector3d(1.0, 1.0, 3.5)},
                         sim::Box{Vector3d(-1.0, -1.0, 3.0), Vector3d(1.0, 1.0, 3.5)}},
                        {}, true);
  map::OccupancyMap map;
  test::scan_around(map, room, Vector3d(0, 0, 1), 12);
  PlannerConfig c = untimed();
  c.max_expansions = 5000;
  c.z_min_m = 0.5;  // the tops of the walls are unseen: stay in the band the sensor saw
  c.z_max_m = 1.3;
  const Planner planner(c);
  const auto result = planner.plan(from_rest(Vector3d(0, 0, 1), Vector3d(3, 0, 1)), map);
  CHECK_FALSE(result.ok());
  CHECK(result.status == PlanStatus::kNoPath);
  CHECK(result.reason.find("reachable") != std::string::npos);
  CHECK(result.stats.expansions == 0);  // the flood fill saw the room is closed: no search at all
  CHECK(result.stats.reachable_cells > 0);

}

TEST_CASE("a search out of budget returns its best partial plan with the reason") {
  map::OccupancyMap map;
  PlannerConfig c = untimed();
  c.max_expansions = 3;
  const auto result = Planner(c).plan(from_rest(Vector3d(0, 0, 1), Vector3d(3, 0, 1)), map);
  CHECK(result.status == PlanStatus::kPartial);
  CHECK_FALSE(result.ok());
  REQUIRE(result.has_trajectory());
  CHECK(result.stats.expansions == 3);
  CHECK(result.reason.find("3 expansions") != std::string::npos);
  const double end_gap = (result.trajectory.at(1e9).p - result.virtual_goal).norm();
  CHECK(end_gap < 3.0);  // it made progress toward the goal
  CHECK(result.reason.find("partial plan ends") != std::string::npos);
}

TEST_CASE("a virtual goal inside an obstacle moves to the nearest reachable place") {
  const sim::World block({sim::Box{Vector3d(1.2, -1.5, 0), Vector3d(4.0, 1.5, 3.5)}}, {}, true);
  map::OccupancyMap blocked;
  // Scan from inside-out is impossible; fill the block's volume by scanning it from several sides.
  for (double y : {-2.0, 2.0}) test::scan_around(blocked, block, Vector3d(2.0, y, 1.0));
  test::scan_around(blocked, block, Vector3d(0.5, 0.0, 1.0));
  PlannerConfig tight = untimed();
  // The moved goal is a cell centre at the radius from the block's voxels; the lattice's ends
  // from this start lie 0.42 m apart along x, so the nearest end that keeps the radius at the
  // exact point is 0.38 m from it.
  tight.goal_tolerance_m = 0.4;
  tight.z_min_m = 0.5;  // the band the sensors saw: above it the block's faces are unknown
  tight.z_max_m = 1.5;
  const auto inside = Planner(tight).plan(from_rest(Vector3d(-0.5, 0, 1), Vector3d(1.6, 0, 1)), blocked);
  REQUIRE_MESSAGE(inside.ok(), inside.reason);
  CHECK(inside.stats.goal_moved_m > 0.4);
  CHECK(inside.virtual_goal.x() < 1.2 - tight.robot_radius_m);
  // The true surface lies behind the voxels' (up to the 1 cm range noise in front of them)
  CHECK(clearance(inside.trajectory, block) >= tight.robot_radius_m - 0.02);
}

TEST_CASE("plans keep the robot radius from every occupied voxel's surface at the exact point, sampled every 0.05 s") {
  // The planner bench's 25 scenes (the paper's and 24 seeded clutters, mapped by three drones'
  // depth cameras), robot radius 0.3 m. Before the check took the distance from the exact
  // point, 15 of these plans came within 0.20-0.29 m of a voxel's surface (docs/BENCHMARKS.md).
  const PlannerConfig config = untimed();
  REQUIRE(config.robot_radius_m == 0.3);
  const Planner planner(config);
  int plans = 0;
  for (const bench::Scene& scene : bench::planner_scenes(24)) {
    const auto result = planner.plan(from_rest(scene.start, scene.goal, scene.user_force_n), *scene.map);
    if (result.trajectory.empty()) continue;
    ++plans;
    double closest = std::numeric_limits<double>::infinity();
    for (int k = 0; 0.05 * k <= result.trajectory.duration_s() + 1e-9; ++k)
      if (const auto v = scene.map->nearest_occupied(result.trajectory.at(0.05 * k).p, 1.0))
        closest = std::min(closest, v->distance_m);
    CHECK_MESSAGE(closest >= config.robot_radius_m - 1e-9, scene.name);
  }
  CHECK(plans >= 24);
}

TEST_CASE("the distance from a point to the nearest occupied voxel's surface is exact below the bound, a bound above it") {
  map::OccupancyMap m;
  const sim::World wall({sim::Box{Vector3d(1.0, -2.0, 0.0), Vector3d(1.4, 2.0, 2.0)}}, {}, false);
  test::scan_around(m, wall, Vector3d(0.0, 0.0, 1.0));
  const auto field = map::DistanceField::build(m, Vector3d(-1, -1, 0), Vector3d(2, 1, 2));
  for (const Vector3d p : {Vector3d(0.55, 0.03, 1.01), Vector3d(0.71, -0.37, 0.93), Vector3d(0.2, 0.0, 1.0),
                           Vector3d(0.93, 0.11, 1.19)}) {
    const double exact = m.nearest_occupied(p, 2.0)->distance_m;
    const double d = field.surface_distance_at(p, 0.5);
    if (exact < 0.5) CHECK(d == doctest::Approx(exact).epsilon(1e-6));
    else CHECK((d >= 0.5 && d <= exact + 1e-9));
  }
  CHECK(field.surface_distance_at(Vector3d(5.0, 0.0, 1.0), 0.5) == 0.0);  // outside the box: nothing is known safe
}

TEST_CASE("invalid requests and configurations are refused with reasons") {
  map::OccupancyMap map;
  const Planner planner(untimed());
  PlanRequest r = from_rest(Vector3d(0, 0, 1), Vector3d(3, 0, 1));
  r.user_force_n.x() = std::numeric_limits<double>::quiet_NaN();
  auto result = planner.plan(r, map);
  CHECK(result.status == PlanStatus::kInvalidRequest);
  CHECK(result.reason.find("finite") != std::string::npos);
  r = from_rest(Vector3d(0, 0, 10), Vector3d(3, 0, 1));
  result = planner.plan(r, map);
  CHECK(result.status == PlanStatus::kInvalidRequest);
  CHECK(result.reason.find("altitude") != std::string::npos);

  PlannerConfig bad = untimed();
  bad.input_levels = 4;
  CHECK_FALSE(validate(bad).ok());
  CHECK_THROWS_AS(Planner{bad}, std::invalid_argument);
}
