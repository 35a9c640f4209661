#include "sim/core/plan_autopilot.hpp"
#include "sim/core/plan_following_operator.hpp"
#include "sim/core/route_field.hpp"
#include "sim/core/scene_family.hpp"
#include "sim/scenario/scenario.hpp"

#include <doctest/doctest.h>

#include "paper_world.hpp"

using namespace flockxr::sim;
using Eigen::Vector2d;
using Eigen::Vector3d;

namespace {

using test::paper_world;

}  // namespace

TEST_CASE("the operator model takes lead, leash, speeds, time-out and hold from the scenario's script") {
  const auto loaded = load_scenario(FLOCKXR_SOURCE_DIR "/deploy/scenarios/paper.yaml");
  REQUIRE(loaded.ok());
  const auto c = operator_config_from_script(loaded->operator_script);
  CHECK(c.start_delay_s == 2.0);
  CHECK(c.leash_m == 2.0);
  CHECK(c.lead_m == 1.5);
  CHECK(c.follow_speed_mps == 0.4);
  CHECK(c.suggest_speed_mps == 0.5);
  CHECK(c.suggest_timeout_s == 6.0);
  CHECK(c.hold_s == 2.0);
}

TEST_CASE("the operator model drags along the plan, suggests the safer route at its moment, holds, then follows") {
  GIVEN("the paper's columns, a team that drifts toward the marker and a plan straight to the goal") {
    const World w = paper_world();
    const Vector3d start(0.0, 0.0, 1.0), goal(5.5, -0.1, 1.0);
    const auto [lo, hi] = route_area(start, goal);
    PlanFollowingOperatorConfig c;
    PlanFollowingOperator person(c, w, start, goal, lo, hi);
    REQUIRE(person.safer_route());
    Vector3d p_bar = start;
    const double dt = 0.02;
    double t = 0.0, suggested_at = -1.0, hold_began = -1.0, following_again = -1.0;
    Vector3d held = Vector3d::Zero();
    WHEN("it runs for 20 s") {
      for (int k = 0; k < 1000; ++k, t += dt) {
        const Vector3d plan_point = p_bar + Vector3d(person.current_lead_m(), 0, 0);
        const Vector3d marker = person.update(dt, p_bar, plan_point);
        // THEN the hand never gets farther than the leash ahead of the team.
        CHECK((marker - p_bar).norm() <= c.leash_m + 1e-9);
        if (t < c.start_delay_s - dt) CHECK(marker == p_bar);
        if (person.phase() == PlanFollowingOperator::Phase::kSuggesting && suggested_at < 0) suggested_at = t;
        if (person.phase() == PlanFollowingOperator::Phase::kHolding) {
          if (hold_began < 0) {
            hold_began = t;
            held = marker;
          }
          CHECK(marker == held);  // holding: the marker rests
        }
        if (person.phase() == PlanFollowingOperator::Phase::kFollowingToGoal && following_again < 0) following_again = t;
        // A team that follows the marker at 0.3 m/s (until it meets the columns' faces).
        const Vector3d to = marker - p_bar;
        if (to.norm() > 0.3 * dt) {
          const Vector3d next = p_bar + to.normalized() * 0.3 * dt;
          if (w.distance_to_obstacles(next) > 0.5) p_bar = next;
        }
      }
      THEN("it suggested once the team was within suggest_within_m of the columns, round a column, then followed") {
        REQUIRE(person.suggestion());
        CHECK(suggested_at >= c.start_delay_s);
        CHECK(person.suggested_at_s() == doctest::Approx(suggested_at + dt));
        CHECK(std::abs(person.suggestion()->y() + 0.1) > 1.0);  // off the gap, toward a way round
        CHECK(person.suggestion()->z() == doctest::Approx(1.0));
        REQUIRE(hold_began > suggested_at);
        REQUIRE(following_again > hold_began);
        CHECK(following_again - hold_began == doctest::Approx(c.hold_s).epsilon(0.02));
      }
    }
  }
}

TEST_CASE("without obstacles near the way the operator model never suggests and only follows the plan") {
  const World empty({}, {}, true);
  const Vector3d start(0, 0, 1), goal(6, 0, 1);
  const auto [lo, hi] = route_area(start, goal);
  PlanFollowingOperator person({}, empty, start, goal, lo, hi);
  Vector3d p_bar = start;
  // A plan straight to the goal; the run ends within the goal's tolerance.
  for (int k = 0; k < 5000 && (p_bar - goal).norm() > 0.5; ++k) {
    const Vector3d m = person.update(0.02, p_bar, Vector3d(std::min(p_bar.x() + 1.5, goal.x()), 0, 1));
    CHECK(std::abs(m.y()) < 1e-9);
    p_bar += (m - p_bar) * 0.01;
  }
  CHECK((p_bar - goal).norm() <= 0.5);
  CHECK_FALSE(person.suggestion());
  CHECK(person.leads() == 0);  // a plan that makes progress is followed
  CHECK(person.phase() == PlanFollowingOperator::Phase::kFollowing);
}

namespace {

/// A U open toward the start on the straight line to the goal (8, 0): back wall at x = 4.
World pocket_world() {
  return World({Box{Vector3d(4.0, -1.6, 0), Vector3d(4.3, 1.6, 2.5)}, Box{Vector3d(2.2, -1.6, 0), Vector3d(4.3, -1.3, 2.5)},
                Box{Vector3d(2.2, 1.3, 0), Vector3d(4.3, 1.6, 2.5)}},
               {}, true);
}

/// A team that drifts toward the marker at up to 0.3 m/s but never closer than 0.25 m to a
/// wall: blocked, it slides along x or y alone.
void drift(const World& w, Vector3d& p_bar, const Vector3d& marker, double dt) {
  const Vector3d to = marker - p_bar;
  if (to.norm() < 1e-9) return;
  const Vector3d step = to.normalized() * std::min(to.norm(), 0.3 * dt);
  for (const Vector3d& s : {step, Vector3d(step.x(), 0, 0), Vector3d(0, step.y(), 0)})
    if (w.distance_to_obstacles(p_bar + s) > 0.25) {
      p_bar += s;
      return;
    }
}

/// A local planner's point ahead: straight toward +x from the team, at most 1.5 m and no
/// nearer than 0.5 m to an obstacle, and never past the goal's x.
Vector3d straight_plan_point(const World& w, const Vector3d& p_bar, double goal_x) {
  Vector3d p = p_bar;
  for (double ahead = 0.05; ahead <= 1.5 && p_bar.x() + ahead <= goal_x; ahead += 0.05) {
    const Vector3d q = p_bar + Vector3d(ahead, 0, 0);
    if (w.distance_to_obstacles(q) < 0.5) break;
    p = q;
  }
  return p;
}

}  // namespace

TEST_CASE("the true route field: lengths round a wall, the nearest reached cell from too close, the route toward the goal") {
  const World w({Box{Vector3d(2.0, -3.0, 0), Vector3d(2.3, 1.0, 2.5)}}, {}, true);  // a wall with its end at y = 1
  const ClearanceGrid grid(w, Vector2d(-1, -4), Vector2d(6, 4), 0.05, 1.0);
  const RouteField field(grid, Vector2d(4.5, 0), 0.5);
  // Round the wall's end (1.5, 1.5)-ish: longer than the straight 4.5 m, within the 8-connected grid's 8 %.
  const auto round = field.distance_from(Vector2d(0, 0));
  REQUIRE(round);
  const double corner = (Vector2d(2.15, 1.5) - Vector2d(0, 0)).norm() + (Vector2d(4.5, 0) - Vector2d(2.15, 1.5)).norm();
  CHECK(*round > corner - 0.05);
  CHECK(*round < corner * 1.09);
  CHECK(field.reaches(Vector2d(0, 0)));
  // Too close to the wall: the nearest reached cell within reach, plus the way to it.
  CHECK_FALSE(field.reaches(Vector2d(1.8, -1.0)));
  const auto near = field.distance_from(Vector2d(1.8, -1.0));
  REQUIRE(near);
  CHECK(*near > *field.distance_from(Vector2d(1.5, -1.0)));
  CHECK_FALSE(field.distance_from(Vector2d(1.8, -1.0), 0.1));  // nothing reached within 0.1 m
  // The route from the start heads for the wall's end, not through the wall.
  const auto route = field.route_from(Vector2d(0, 0), 2.0);
  REQUIRE(route.size() > 10);
  CHECK(route.back().y() > 0.3);
  for (const auto& p : route) CHECK(grid.clearance_at(p) >= 0.5 - 1e-9);
  // A goal too close to an obstacle: no cell reaches it.
  const RouteField blocked(grid, Vector2d(2.5, 0), 0.5);
  CHECK_FALSE(blocked.distance_from(Vector2d(0, 0)));
}

TEST_CASE("the operator model leads the team out of a pocket the plan heads into, round it, to the goal") {
  const World w = pocket_world();
  const Vector3d start(0, 0, 1), goal(8, 0, 1);
  const auto [lo, hi] = route_area(start, goal);
  PlanFollowingOperatorConfig c;
  c.suggest_within_m = 0.01;  // no suggestion: the lead alone
  PlanFollowingOperator person(c, w, start, goal, lo, hi);
  Vector3d p_bar = start;
  double t = 0.0, deepest_y = 0.0;
  for (int k = 0; k < 20000 && (p_bar - goal).norm() > 0.5; ++k, t += 0.02) {
    // A local planner's plan: straight toward the goal's x, stopping short of the walls.
    const Vector3d m = person.update(0.02, p_bar, straight_plan_point(w, p_bar, goal.x()));
    CHECK((m - p_bar).norm() <= c.leash_m + 1e-9);
    drift(w, p_bar, m, 0.02);
    deepest_y = std::max(deepest_y, std::abs(p_bar.y()));
  }
  CHECK((p_bar - goal).norm() <= 0.5);  // led round the pocket
  CHECK(person.leads() >= 1);
  CHECK(person.first_led_at_s() > c.start_delay_s);
  CHECK(deepest_y > 1.6);  // round a side wall
  CHECK_FALSE(person.suggestion());
}

TEST_CASE("the operator model leads a team that stops making progress and lets go once the team moves on") {
  const World empty({}, {}, true);
  const Vector3d start(0, 0, 1), goal(6, 0, 1);
  const auto [lo, hi] = route_area(start, goal);
  PlanFollowingOperatorConfig c;
  PlanFollowingOperator person(c, empty, start, goal, lo, hi);
  Vector3d p_bar = start;
  double t = 0.0, led_at = -1.0, released_at = -1.0;
  for (int k = 0; k < 3000 && (p_bar - goal).norm() > 0.5; ++k) {
    const Vector3d m = person.update(0.02, p_bar, Vector3d(std::min(p_bar.x() + 1.5, goal.x()), 0, 1));
    t += 0.02;
    if (person.phase() == PlanFollowingOperator::Phase::kLeading && led_at < 0) led_at = t;
    if (led_at > 0 && released_at < 0 && person.phase() == PlanFollowingOperator::Phase::kFollowing) released_at = t;
    // Stuck until 12 s (the plan leads on, the team does not follow), then it drifts to the marker.
    if (t > 12.0) drift(empty, p_bar, m, 0.02);
  }
  // Following from 2 s, no progress for stall_s: it leads from 8 s.
  CHECK(led_at == doctest::Approx(c.start_delay_s + c.lead.stall_s).epsilon(0.02));
  CHECK(person.leads() >= 1);
  // Released once the team made release_m of progress (0.3 m/s from 12 s) with the plan heading on.
  REQUIRE(released_at > 12.0);
  CHECK(released_at < 12.0 + c.lead.release_m / 0.3 + 1.5);
  CHECK((p_bar - goal).norm() <= 0.5);
}

TEST_CASE("with its ends outside the area the operator model has no safer route and never suggests") {
  const World w = paper_world();
  PlanFollowingOperator person({}, w, Vector3d(0, 0, 1), Vector3d(5.5, -0.1, 1), Vector2d(10, 10), Vector2d(12, 12));
  CHECK_FALSE(person.safer_route());
  Vector3d p_bar(2.0, -0.1, 1.0);  // within suggest_within_m of a column
  for (int k = 0; k < 500; ++k) person.update(0.02, p_bar, p_bar + Vector3d(1, 0, 0));
  CHECK_FALSE(person.suggestion());
}

TEST_CASE("the autopilot of the team alone drags the marker along the plan on its leash and rests without one") {
  PlanAutopilot autopilot(1.5, 0.4, 2.0);
  Vector3d p_bar(0, 0, 1);
  CHECK(autopilot.current_lead_m() == 1.5);
  // No plan yet: the marker rests on the team.
  CHECK(autopilot.update(0.02, p_bar, std::nullopt) == p_bar);
  CHECK(autopilot.velocity().norm() == 0.0);
  // A plan point far ahead: the hand moves at 0.4 m/s and stops at the 2 m leash.
  for (int k = 0; k < 500; ++k) {
    const Vector3d m = autopilot.update(0.02, p_bar, Vector3d(10, 0, 1));
    CHECK((m - p_bar).norm() <= 2.0 + 1e-9);
  }
  CHECK(autopilot.update(0.02, p_bar, Vector3d(10, 0, 1)).x() == doctest::Approx(2.0).epsilon(0.01));
  CHECK(autopilot.velocity().norm() < 1e-9);  // held by the leash
}
