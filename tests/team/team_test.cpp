#include "team/core/cohesion.hpp"
#include "team/core/control_loop.hpp"
#include "team/core/neighbor_grid.hpp"
#include "team/core/replanning.hpp"
#include "team/core/team_controller.hpp"

#include <doctest/doctest.h>

#include <random>
#include <vector>

using namespace flockxr::team;
using Eigen::Vector3d;

namespace {

/// Drones that follow their commands exactly (the team law's own double integrators).
void follow(std::vector<AgentState>& agents, std::span<const AgentCommand> cmds) {
  for (std::size_t i = 0; i < agents.size(); ++i) agents[i] = {cmds[i].p, cmds[i].v};
}

double distance(const std::vector<AgentState>& a, std::size_t i, std::size_t j) { return (a[i].p - a[j].p).norm(); }

}  // namespace

TEST_CASE("cohesion attracts beyond d_ref, repels inside it and vanishes beyond R") {
  const TeamConfig c;
  CHECK(cohesion(Vector3d(3.0, 0, 0), c).x() > 0.0);
  CHECK(cohesion(Vector3d(1.0, 0, 0), c).x() < 0.0);
  CHECK(cohesion(Vector3d(1.5, 0, 0), c).norm() == doctest::Approx(0.0));
  CHECK(cohesion(Vector3d(5.01, 0, 0), c).isZero());
  CHECK(bump(0.05, 0.1) == 1.0);
  CHECK(bump(1.0, 0.1) == doctest::Approx(0.0));
  CHECK(bump(0.55, 0.1) == doctest::Approx(0.5));
  CHECK(sigma_norm(0.0, 0.08) == 0.0);
}

TEST_CASE("two agents settle at the desired distance") {
  // Cohesion and consensus alone: tracking pulls every agent toward p_c and, at the paper's
  // gains (Kp 2 against alpha 1), compresses the team below d_ref (next test).
  TeamConfig c;
  c.tracking_kp = 0.0;
  c.tracking_kv = 0.0;
  TeamController team(c);
  std::vector<AgentState> agents{{Vector3d(0, 0, 1), Vector3d::Zero()}, {Vector3d(3.5, 0, 1), Vector3d::Zero()}};
  const Vector3d p_c(1.75, 0, 1);
  for (int i = 0; i < 100 * 60; ++i) follow(agents, team.step(agents, p_c, Vector3d::Zero(), {}, 0.01));
  CHECK(distance(agents, 0, 1) == doctest::Approx(1.5).epsilon(0.01));
  CHECK(((agents[0].p + agents[1].p) / 2 - p_c).norm() < 0.01);  // momentum is conserved
}

TEST_CASE("three agents keep their spacing while tracking a moving migration point") {
  TeamController team;
  std::vector<AgentState> agents{{Vector3d(0.87, 0, 1), Vector3d::Zero()}, {Vector3d(-0.43, 0.75, 1), Vector3d::Zero()}, {Vector3d(-0.43, -0.75, 1), Vector3d::Zero()}};
  const double dt = 0.02;
  // The paper's gains: tracking (Kp 2) against cohesion (alpha 1) settles the triangle where
  // Kp r = 2 cos(30 deg) alpha (sigma(d_ref) - sigma(sqrt(3) r)), r the distance to p_c: a side
  // of about 0.95 m (the paper's Table II reports 0.68-0.77 m minimum inter-agent distances).
  double lo = 1e9, hi = 0.0;
  for (int i = 0; i < 50 * 40; ++i) {
    const double t = i * dt;
    const Vector3d p_c(0.2 * t, 0.5 * std::sin(0.1 * t), 1.0), v_c(0.2, 0.05 * std::cos(0.1 * t), 0.0);
    follow(agents, team.step(agents, p_c, v_c, {}, dt));
    if (t > 10.0)
      for (std::size_t a = 0; a < 3; ++a)
        for (std::size_t b = a + 1; b < 3; ++b) {
          lo = std::min(lo, distance(agents, a, b));
          hi = std::max(hi, distance(agents, a, b));
        }
  }
  CHECK(hi - lo < 0.05);  // the spacing is kept while tracking
  CHECK(lo == doctest::Approx(0.95).epsilon(0.05));
  const Vector3d bar = (agents[0].p + agents[1].p + agents[2].p) / 3.0;
  CHECK((bar - Vector3d(0.2 * 40, 0.5 * std::sin(4.0), 1.0)).norm() < 0.3);
}

TEST_CASE("acceleration and speed saturate at every step") {
  TeamConfig c;
  c.max_accel_mps2 = 0.8;
  c.max_speed_mps = 0.5;
  TeamController team(c);
  std::vector<AgentState> agents{{Vector3d(0, 0, 1), Vector3d::Zero()}, {Vector3d(0.3, 0, 1), Vector3d::Zero()}, {Vector3d(0, 0.3, 1), Vector3d::Zero()}};
  for (int i = 0; i < 1000; ++i) {
    const auto cmds = team.step(agents, Vector3d(50, 0, 1), Vector3d::Zero(), {}, 0.02);
    for (const auto& cmd : cmds) {
      CHECK(cmd.a.norm() <= c.max_accel_mps2 + 1e-9);
      CHECK(cmd.v.norm() <= c.max_speed_mps + 1e-9);
    }
    follow(agents, cmds);
  }
}

TEST_CASE("agents farther apart than R do not interact") {
  TeamConfig c;
  c.tracking_kp = 0.0;
  c.tracking_kv = 0.0;
  TeamController team(c);
  const std::vector<AgentState> agents{{Vector3d(0, 0, 1), Vector3d::Zero()}, {Vector3d(5.5, 0, 1), Vector3d(1, 0, 0)}};
  const auto cmds = team.step(agents, Vector3d::Zero(), Vector3d::Zero(), {}, 0.01);
  CHECK(cmds[0].a.isZero());
  std::vector<AgentState> close = agents;
  close[1].p.x() = 4.0;
  TeamController again(c);
  CHECK_FALSE(again.step(close, Vector3d::Zero(), Vector3d::Zero(), {}, 0.01)[0].a.isZero());
}

TEST_CASE("an agent next to a wall is pushed away") {
  TeamController team;
  const std::vector<AgentState> agents{{Vector3d(0, 0, 1), Vector3d::Zero()}};
  const std::vector<Vector3d> repulsion{Vector3d(-3.0, 0, 0)};  // a wall at +x
  const auto cmds = team.step(agents, Vector3d(0, 0, 1), Vector3d::Zero(), repulsion, 0.01);
  CHECK(cmds[0].a.x() < 0.0);
}

TEST_CASE("the neighbour grid finds exactly the agents within the radius") {
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-20.0, 20.0);
  std::vector<Vector3d> p(600);
  for (auto& x : p) x = Vector3d(u(rng), u(rng), 0.2 * u(rng));
  NeighborGrid grid;
  grid.build(p, 5.0);
  for (std::size_t i = 0; i < p.size(); i += 37) {
    std::size_t found = 0, expected = 0;
    grid.for_each_neighbor(i, 5.0, [&](std::size_t j) {
      ++found;
      CHECK((p[j] - p[i]).norm() <= 5.0);
    });
    for (std::size_t j = 0; j < p.size(); ++j) expected += (j != i && (p[j] - p[i]).norm() <= 5.0);
    CHECK(found == expected);
  }
}

TEST_CASE("the control loop holds position without a marker and follows the pull with one") {
  ControlLoop loop;
  std::vector<AgentState> agents{{Vector3d(0.87, 0, 1), Vector3d::Zero()}, {Vector3d(-0.43, 0.75, 1), Vector3d::Zero()}, {Vector3d(-0.43, -0.75, 1), Vector3d::Zero()}};
  for (int i = 0; i < 500; ++i) follow(agents, loop.step(agents, std::nullopt, nullptr, 0.02).commands);
  Vector3d bar = (agents[0].p + agents[1].p + agents[2].p) / 3.0;
  CHECK(bar.norm() < Vector3d(0, 0, 1).norm() + 0.05);
  CHECK((bar - Vector3d(0, 0, 1)).norm() < 0.05);
  ControlStep last;
  for (int i = 0; i < 1500; ++i) {
    last = loop.step(agents, Marker{Vector3d(2.0, 0, 1), Vector3d::Zero()}, nullptr, 0.02);
    follow(agents, last.commands);
  }
  bar = (agents[0].p + agents[1].p + agents[2].p) / 3.0;
  CHECK(bar.x() > 1.0);  // the team moved toward the marker
  CHECK(last.user_force_n.x() < 2.0 * 2.0);
}

TEST_CASE("a replan trigger on the pull fires on a turn or a change, and a zero threshold switches it off") {
  const Vector3d planned(2.0, 0, 0);
  // GIVEN both triggers on (30 deg, 0.5 N)
  CHECK(pull_changed(Vector3d(3.0, 0, 0), planned, 30.0, 0.5));     // 1 N stronger
  CHECK(pull_changed(Vector3d(1.0, 1.0, 0), planned, 30.0, 10.0));  // turned by 45 deg
  CHECK_FALSE(pull_changed(Vector3d(2.1, 0.1, 0), planned, 30.0, 0.5));
  // WHEN a threshold is 0 THEN that trigger never fires (the paper replans on its period only)
  CHECK_FALSE(pull_changed(Vector3d(3.0, 0, 0), planned, 30.0, 0.0));
  CHECK_FALSE(pull_changed(Vector3d(0, 2.0, 0), planned, 0.0, 100.0));
  CHECK_FALSE(pull_changed(Vector3d(-2.0, 3.0, 0), planned, 0.0, 0.0));
}

namespace {

/// A wall of 0.2 m voxels whose surface is the plane x = 1.0 (centres at x = 1.1), y and z in [-2, 3].
std::vector<Vector3d> wall_at_x1() {
  std::vector<Vector3d> voxels;
  for (double y = -1.9; y < 3.0; y += 0.2)
    for (double z = 0.5; z < 2.0; z += 0.2) voxels.emplace_back(1.1, y, z);
  return voxels;
}

/// Flies a triangle that arrives at 0.65 m/s (its leading drone first) at a migration point
/// that has stopped 0.45 m in front of the wall, the way a plan that ends at the planner's
/// clearance stops it; the two trailing drones close up behind the braking leader and eq. 5's
/// cohesion pushes it on. Returns the leader's smallest distance to the wall's surface [m],
/// checking the limits at every step.
double leader_closest_to_wall(const TeamConfig& c) {
  TeamController team(c);
  const auto wall = wall_at_x1();
  const Vector3d v0(0.65, 0, 0);
  std::vector<AgentState> agents{{Vector3d(0.1, 0, 1), v0}, {Vector3d(-0.6, 0.4, 1), v0}, {Vector3d(-0.6, -0.4, 1), v0}};
  const Vector3d p_c(0.55, 0, 1);
  double closest = 1e9;
  for (int k = 0; k < 50 * 10; ++k) {
    std::vector<std::optional<NearestObstacle>> nearest;
    for (const auto& a : agents) nearest.push_back(nearest_obstacle(a.p, wall, 0.2, 0.3, 1.0));
    const auto cmds = team.step(agents, p_c, Vector3d::Zero(), {}, 0.02, nearest);
    for (const auto& cmd : cmds) {
      CHECK(cmd.a.norm() <= c.max_accel_mps2 + 1e-9);
      CHECK(cmd.v.norm() <= c.max_speed_mps + 1e-9);
    }
    follow(agents, cmds);
    for (const auto& a : agents) closest = std::min(closest, 1.0 - a.p.x());
  }
  return closest;
}

}  // namespace

TEST_CASE("the nearest obstacle is the nearest voxel's surface above the floor, within the reach") {
  const std::vector<Vector3d> voxels{{1.1, 0, 1}, {0.5, 0, 0.1}, {0, 2.0, 1}};
  const auto o = nearest_obstacle(Vector3d(0, 0, 1), voxels, 0.2, 0.3, 1.5);
  REQUIRE(o);
  CHECK(o->distance_m == doctest::Approx(1.0));  // the floor voxel at 0.5 m does not count
  CHECK(o->away.isApprox(Vector3d(-1, 0, 0)));
  // A voxel's cube, not its sphere: off its face's centre the face is still as near
  const auto face = nearest_obstacle(Vector3d(0, 0.08, 1.08), voxels, 0.2, 0.3, 1.5);
  REQUIRE(face);
  CHECK(face->distance_m == doctest::Approx(1.0));
  CHECK_FALSE(nearest_obstacle(Vector3d(0, 0, 1), voxels, 0.2, 0.3, 0.9));
}

TEST_CASE("the standoff brakes an approach to stop short, within the acceleration limit, and leaves other motion alone") {
  const NearestObstacle wall_ahead{0.5, Vector3d(-1, 0, 0)};  // the obstacle lies ahead along +x
  // GIVEN an approach at 0.68 m/s, 0.5 m from the obstacle (a stop at 0.75 m/s^2 needs
  // 0.31 m), eq. 5 pushing on at 0.5 m/s^2 and sideways at 0.3 m/s^2
  const Vector3d a = hold_standoff(Vector3d(0.5, 0.3, 0), Vector3d(0.68, 0, 0), wall_ahead, 0.2, 0.75, 1.5, 0.02);
  // THEN it brakes onto the envelope sqrt(2 0.75 0.3) and keeps the sideways part
  CHECK(a.x() < 0.0);
  CHECK(0.68 + a.x() * 0.02 == doctest::Approx(std::sqrt(2.0 * 0.75 * 0.3)));
  CHECK(a.y() == doctest::Approx(0.3));
  // GIVEN an approach at 0.8 m/s, far off the envelope THEN it brakes at the limit, nothing left sideways
  const Vector3d hard = hold_standoff(Vector3d(1.0, 0.3, 0), Vector3d(0.8, 0, 0), wall_ahead, 0.2, 0.75, 1.5, 0.02);
  CHECK(hard.isApprox(Vector3d(-1.5, 0, 0)));
  // GIVEN slow enough to stop in time, or moving away or across THEN nothing changes
  CHECK(hold_standoff(Vector3d(1.0, 0, 0), Vector3d(0.3, 0, 0), wall_ahead, 0.2, 0.75, 1.5, 0.02).isApprox(Vector3d(1.0, 0, 0)));
  CHECK(hold_standoff(Vector3d(-1.0, 0, 0), Vector3d(-0.8, 0, 0), wall_ahead, 0.2, 0.75, 1.5, 0.02).isApprox(Vector3d(-1.0, 0, 0)));
  CHECK(hold_standoff(Vector3d(0, 1.0, 0), Vector3d(0, 0.8, 0), wall_ahead, 0.2, 0.75, 1.5, 0.02).isApprox(Vector3d(0, 1.0, 0)));
  // GIVEN no obstacle known THEN nothing changes
  CHECK(hold_standoff(Vector3d(1.0, 0, 0), Vector3d(0.8, 0, 0), std::nullopt, 0.2, 0.75, 1.5, 0.02).isApprox(Vector3d(1.0, 0, 0)));
}

TEST_CASE("a team closing up behind its braking leader does not push the leader into the wall ahead") {
  TeamConfig c;
  c.max_accel_mps2 = 1.5;
  c.max_speed_mps = 0.8;
  // WITHOUT the standoff eq. 5's cohesion drives the leader to within 0.15 m of the wall (the
  // study's collision, docs/EXPERIMENT.md) ...
  TeamConfig off = c;
  off.obstacle_standoff_m = 0.0;
  CHECK(leader_closest_to_wall(off) < 0.15);
  // ... WITH it the leader stops at the standoff (a step's travel of tolerance)
  CHECK(leader_closest_to_wall(c) >= c.obstacle_standoff_m - 0.02);
}

namespace {

/// Two drones abreast in a 1.3 m gap along x, 0.6 m apart and closing at 0.3 m/s each, the
/// gap's sides pushing each toward the other (F_rep,i of 2 N, what the sides of the gap give
/// a drone 0.25 m from them), the migration point in the gap's middle moving along it at
/// 0.4 m/s. Returns their smallest distance [m] over 10 s, checking the limits at every step
/// and that they move on along the gap.
double closest_in_a_squeeze(const TeamConfig& c) {
  TeamController team(c);
  std::vector<AgentState> agents{{Vector3d(0, 0.3, 1), Vector3d(0.4, -0.3, 0)}, {Vector3d(0, -0.3, 1), Vector3d(0.4, 0.3, 0)}};
  const std::vector<Vector3d> squeeze{Vector3d(0, -2.0, 0), Vector3d(0, 2.0, 0)};
  double closest = 1e9;
  const double dt = 0.02;
  for (int k = 0; k < 500; ++k) {
    const Vector3d p_c(0.4 * k * dt, 0, 1);
    const auto cmds = team.step(agents, p_c, Vector3d(0.4, 0, 0), squeeze, dt);
    for (const auto& cmd : cmds) {
      CHECK(cmd.a.norm() <= c.max_accel_mps2 + 1e-9);
      CHECK(cmd.v.norm() <= c.max_speed_mps + 1e-9);
    }
    follow(agents, cmds);
    closest = std::min(closest, distance(agents, 0, 1));
  }
  CHECK(agents[0].p.x() > 3.0);  // the floor takes only the approach: both went on along the gap
  CHECK(agents[1].p.x() > 3.0);
  return closest;
}

}  // namespace

TEST_CASE("the separation limits keep every approach within its envelope and leave other motion alone") {
  const std::vector<ApproachLimit> limits{{Vector3d(0, 1, 0), 0.2}, {Vector3d(1, 0, 0), 0.0}};
  // GIVEN a velocity toward both hazards THEN after the step it keeps both limits
  const Vector3d v(0.3, 0.5, 0.1);
  const Vector3d a = hold_limits(Vector3d(0.2, 0.2, 0.5), v, limits, 100.0, 0.02);
  const Vector3d after = v + a * 0.02;
  CHECK(after.y() <= 0.2 + 1e-9);
  CHECK(after.x() <= 1e-9);
  CHECK(after.z() == doctest::Approx(0.1 + 0.5 * 0.02));  // across both: untouched
  // GIVEN a velocity within every limit THEN eq. 5's acceleration is unchanged
  CHECK(hold_limits(Vector3d(0.1, 0.1, 0), Vector3d(-0.5, 0.1, 0), limits, 1.5, 0.02).isApprox(Vector3d(0.1, 0.1, 0)));
  // GIVEN more than the limit can brake in one step THEN the acceleration stays within it
  CHECK(hold_limits(Vector3d::Zero(), Vector3d(0.8, 0, 0), limits, 1.5, 0.02).norm() <= 1.5 + 1e-9);
  // The neighbour's envelope: each of two drones at 0.7 m may approach at sqrt(0.75 (0.7 - 0.45))
  CHECK(neighbour_limit(Vector3d(1, 0, 0), 0.7, 0.45, 0.75).allowed_mps == doctest::Approx(std::sqrt(0.75 * 0.25)));
  CHECK(neighbour_limit(Vector3d(1, 0, 0), 0.3, 0.45, 0.75).allowed_mps == 0.0);
}

TEST_CASE("two drones squeezed toward each other in a 1.3 m gap keep the floor, 2 drone radii plus the margin") {
  TeamConfig c;
  c.max_accel_mps2 = 1.5;
  c.max_speed_mps = 0.8;
  // WITHOUT the separation layer the gap's sides and the tracking drive them within two radii
  // of each other: their bodies touch
  TeamConfig off = c;
  off.drone_radius_m = 0.0;
  off.separation_margin_m = 0.0;
  CHECK(closest_in_a_squeeze(off) < 2.0 * c.drone_radius_m);
  // WITH it the commands keep the floor plus the tracking room (a step's travel of tolerance)
  CHECK(closest_in_a_squeeze(c) >= separation_floor_m(c) + c.separation_tracking_m - 0.005);
}
