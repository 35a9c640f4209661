#include "planner/core/trajectory.hpp"
#include "team/core/control_loop.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <vector>

using namespace flockxr::team;
using Eigen::Vector3d;
using flockxr::planner::ControlOrder;
using flockxr::planner::Primitive;
using flockxr::planner::Trajectory;

namespace {

/// Drones that follow their commands exactly (the team law's own double integrators).
void follow(std::vector<AgentState>& agents, std::span<const AgentCommand> cmds) {
  for (std::size_t i = 0; i < agents.size(); ++i) agents[i] = {cmds[i].p, cmds[i].v};
}

std::vector<AgentState> triangle_at(const Vector3d& c) {
  return {{c + Vector3d(0.87, 0, 0), Vector3d::Zero()}, {c + Vector3d(-0.43, 0.75, 0), Vector3d::Zero()},
          {c + Vector3d(-0.43, -0.75, 0), Vector3d::Zero()}};
}

Vector3d barycentre(const std::vector<AgentState>& a) {
  Vector3d b = Vector3d::Zero();
  for (const auto& x : a) b += x.p / static_cast<double>(a.size());
  return b;
}

/// The control parameters of deploy/scenarios/paper.yaml (the core tests do not read files).
ControlLoopConfig paper_control() {
  ControlLoopConfig c;
  c.admittance = {2.0, 8.0, 6.0, 40.0, 0.6, 1.0, 1.0};
  c.user = {6.0, 1.0, 10.0};
  c.team.max_accel_mps2 = 1.5;
  c.team.max_speed_mps = 0.8;
  c.plan_clearance_m = 0.5;
  return c;
}

/// Checks, at every step, every command and the migration point against their limits: speed,
/// acceleration, and positions that move by exactly v dt (no jumps).
struct LimitCheck {
  LimitCheck(const ControlLoopConfig& config, double dt_s) : c(config), dt(dt_s) {}
  const ControlLoopConfig& c;
  double dt;
  std::vector<AgentCommand> last;
  Vector3d last_v_c = Vector3d::Zero();
  bool first = true;
  void operator()(const ControlStep& s) {
    REQUIRE(s.commands.size() > 0);
    CHECK(s.v_c.norm() <= c.admittance.max_speed_mps + 1e-9);
    if (!first) CHECK((s.v_c - last_v_c).norm() <= c.admittance.max_accel_mps2 * dt + 1e-9);
    for (std::size_t i = 0; i < s.commands.size(); ++i) {
      const auto& cmd = s.commands[i];
      CHECK(cmd.v.norm() <= c.team.max_speed_mps + 1e-9);
      CHECK(cmd.a.norm() <= c.team.max_accel_mps2 + 1e-9);
      if (!first) {
        CHECK((cmd.v - last[i].v).norm() <= c.team.max_accel_mps2 * dt + 1e-9);
        CHECK((cmd.p - last[i].p - cmd.v * dt).norm() < 1e-9);  // no jumps
      }
    }
    last.assign(s.commands.begin(), s.commands.end());
    last_v_c = s.v_c;
    first = false;
  }
};

/// A wall 0.6 m thick (voxel centres x 2.3-2.7, 0.2 m, z 0.3-2.1, y within 3 m of the door) with a
/// doorway `width_m` wide around y = `centre_y`: the map of a 1.4 m doorway whose faces lie on
/// voxel boundaries, which range noise inflates by a voxel on each side (1.2 m in voxels).
VoxelList doorway(double centre_y, double width_m) {
  std::vector<Vector3d> v;
  for (double x = 2.3; x < 2.8; x += 0.2)
    for (double z = 0.5; z < 2.1; z += 0.2)
      for (int k = 0; k < 15; ++k) {
        v.emplace_back(x, centre_y + 0.5 * width_m + 0.1 + 0.2 * k, z);
        v.emplace_back(x, centre_y - 0.5 * width_m - 0.1 - 0.2 * k, z);
      }
  return VoxelList(std::move(v));
}

/// A replan at the doorway's mouth: from rest at (1.7, 0.9) straight through the doorway along +x,
/// accelerating at 0.3 m/s^2 to 0.6 m/s (a replan starts on the plan at p_r, ahead of a team that
/// lags behind its migration point).
Trajectory plan_through_doorway() {
  const Primitive start{{Vector3d(1.7, 0.9, 1), Vector3d::Zero(), Vector3d::Zero()}, Vector3d(0.3, 0, 0), 2.0, ControlOrder::kAcceleration};
  const Primitive cruise{start.end(), Vector3d::Zero(), 10.0, ControlOrder::kAcceleration};
  return Trajectory({start, cruise});
}

/// Runs the loop with an operator who drags the marker `lead_m` ahead of p_r along the plan;
/// returns the largest x the migration point reached.
double drag_through_gap(ControlLoopConfig config, double seconds, double& closest_p_c, std::vector<AgentState>& agents) {
  ControlLoop loop(config);
  const VoxelList columns = doorway(0.9, 1.2);
  agents = triangle_at(Vector3d(1.4, 0.9, 1));
  loop.set_plan(plan_through_doorway(), barycentre(agents));
  LimitCheck limits(config, 0.02);
  double furthest = -1e9;
  closest_p_c = 1e9;
  for (int k = 0; k < static_cast<int>(seconds * 50); ++k) {
    const Vector3d p_bar = barycentre(agents);
    Vector3d p_u = loop.reference().point_ahead(1.5).value_or(p_bar);
    if ((p_u - p_bar).norm() > 2.0) p_u = p_bar + 2.0 * (p_u - p_bar).normalized();  // the hand's leash
    const ControlStep s = loop.step(agents, Marker{p_u, Vector3d::Zero()}, &columns, 0.02);
    limits(s);
    furthest = std::max(furthest, s.p_c.x());
    std::vector<Vector3d> near;
    columns.occupied_within(s.p_c, 1.0, near);
    for (const auto& v : near) closest_p_c = std::min(closest_p_c, (v - s.p_c).norm() - 0.1);
    follow(agents, s.commands);
  }
  return furthest;
}

}  // namespace

TEST_CASE("the team passes the mouth of a gap off the straight line that its plan runs through") {
  // GIVEN two columns with a 1.4 m gap 0.9 m to the side of the start, a plan through it and an
  // operator dragging the marker along the plan (at most 2 m ahead, |F_usr| <= 10 N)
  double closest = 0.0;
  std::vector<AgentState> agents;
  // WHEN eq. 3 counts fully along the plan (the old reading), THEN p_c stops at the mouth
  ControlLoopConfig old_reading = paper_control();
  old_reading.plan_clearance_m = 0.0;
  CHECK(drag_through_gap(old_reading, 40.0, closest, agents) < 2.5);  // stuck in the mouth (the wall spans x 2.2-2.8)
  // WHEN eq. 3 acts across the plan only, THEN p_c and the team pass through the gap
  CHECK(drag_through_gap(paper_control(), 40.0, closest, agents) > 4.0);
  CHECK(barycentre(agents).x() > 3.5);
  CHECK(std::abs(barycentre(agents).y() - 0.9) < 0.3);
  CHECK(closest > 0.3);  // p_c kept clear of the voxels all the way
}

TEST_CASE("released or lost, the team holds where it is and every command stays within its limits") {
  const ControlLoopConfig config = paper_control();
  ControlLoop loop(config);
  std::vector<AgentState> agents = triangle_at(Vector3d(0, 0, 1));
  const Primitive start{{Vector3d(0, 0, 1), Vector3d::Zero(), Vector3d::Zero()}, Vector3d(0.3, 0, 0), 2.0, ControlOrder::kAcceleration};
  const Primitive cruise{start.end(), Vector3d::Zero(), 30.0, ControlOrder::kAcceleration};
  loop.set_plan(Trajectory({start, cruise}), barycentre(agents));
  LimitCheck limits(config, 0.02);
  // GIVEN a team pulled forward along its plan for 8 s
  for (int k = 0; k < 400; ++k) {
    const ControlStep s = loop.step(agents, Marker{barycentre(agents) + Vector3d(1.5, 0, 0), Vector3d(0.4, 0, 0)}, nullptr, 0.02);
    limits(s);
    follow(agents, s.commands);
  }
  const Vector3d released_at = barycentre(agents);
  double speed = 0.0;
  for (const auto& a : agents) speed = std::max(speed, a.v.norm());
  REQUIRE(speed > 0.3);
  // WHEN the operator lets go (no marker from now on)
  double fastest_after = 0.0, furthest = 0.0, back = 0.0, at_rest_after = -1.0;
  for (int k = 0; k < 1000; ++k) {
    const ControlStep s = loop.step(agents, std::nullopt, nullptr, 0.02);
    limits(s);
    follow(agents, s.commands);
    const Vector3d moved = barycentre(agents) - released_at;
    furthest = std::max(furthest, moved.x());
    back = std::max(back, -moved.x());
    double v = 0.0;
    for (const auto& a : agents) v = std::max(v, a.v.norm());
    fastest_after = std::max(fastest_after, v);
    if (v > 0.02) at_rest_after = (k + 1) * 0.02;
  }
  // THEN the team brakes to rest near where it was let go: no spring back, no glide along the plan
  CHECK(furthest < 0.5);  // measured 0.38 m: p_c brakes in 0.18 m, the drones overshoot it by 0.2 m
  CHECK(back < 0.05);
  CHECK(fastest_after <= speed + 1e-9);
  CHECK(at_rest_after < 5.5);  // measured 4.96 s (the team law's own settling at the paper's gains)
  // WHEN someone takes control again with the marker on the team, THEN nothing jumps
  const Vector3d held = barycentre(agents);
  for (int k = 0; k < 250; ++k) {
    const ControlStep s = loop.step(agents, Marker{barycentre(agents), Vector3d::Zero()}, nullptr, 0.02);
    limits(s);
    follow(agents, s.commands);
  }
  CHECK((barycentre(agents) - held).norm() < 0.1);
}

TEST_CASE("a team that nobody guides never starts moving, whatever its plan") {
  ControlLoop loop(paper_control());
  std::vector<AgentState> agents = triangle_at(Vector3d(0, 0, 1));
  // A plan that starts moving at once, as a replan from a moving team would.
  const Primitive moving{{Vector3d(0, 0, 1), Vector3d(0.5, 0, 0), Vector3d::Zero()}, Vector3d::Zero(), 20.0, ControlOrder::kAcceleration};
  loop.set_plan(Trajectory({moving}), barycentre(agents));
  const Vector3d start = barycentre(agents);
  double farthest = 0.0;
  for (int k = 0; k < 1500; ++k) {
    const ControlStep s = loop.step(agents, std::nullopt, nullptr, 0.02);
    follow(agents, s.commands);
    farthest = std::max(farthest, (barycentre(agents) - start).norm());
  }
  CHECK(farthest < 0.05);
}
