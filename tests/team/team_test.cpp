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
