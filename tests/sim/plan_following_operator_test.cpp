#include "sim/core/plan_following_operator.hpp"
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
  REQUIRE(loaded.scenario);
  const auto c = operator_config_from_script(loaded.scenario->operator_script);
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
  for (int k = 0; k < 1500; ++k) {
    const Vector3d m = person.update(0.02, p_bar, p_bar + Vector3d(1.5, 0, 0));
    CHECK(std::abs(m.y()) < 1e-9);
    p_bar += (m - p_bar) * 0.01;
  }
  CHECK_FALSE(person.suggestion());
  CHECK(person.phase() == PlanFollowingOperator::Phase::kFollowing);
}

TEST_CASE("with its ends outside the area the operator model has no safer route and never suggests") {
  const World w = paper_world();
  PlanFollowingOperator person({}, w, Vector3d(0, 0, 1), Vector3d(5.5, -0.1, 1), Vector2d(10, 10), Vector2d(12, 12));
  CHECK_FALSE(person.safer_route());
  Vector3d p_bar(2.0, -0.1, 1.0);  // within suggest_within_m of a column
  for (int k = 0; k < 500; ++k) person.update(0.02, p_bar, p_bar + Vector3d(1, 0, 0));
  CHECK_FALSE(person.suggestion());
}
