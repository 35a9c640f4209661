#include "planner/core/cost_terms.hpp"
#include "planner/core/primitive.hpp"
#include "planner/core/trajectory.hpp"

#include <doctest/doctest.h>

#include <cmath>

using namespace flockxr::planner;
using Eigen::Vector3d;

TEST_CASE("an acceleration primitive integrates the constant input exactly") {
  Primitive m{{Vector3d(1, 2, 3), Vector3d(0.5, 0, -0.2), Vector3d::Zero()}, Vector3d(0.4, -0.2, 0), 1.3,
              ControlOrder::kAcceleration};
  const State e = m.end();
  CHECK(e.p.x() == doctest::Approx(1 + 0.5 * 1.3 + 0.5 * 0.4 * 1.69));
  CHECK(e.v.y() == doctest::Approx(-0.26));
  CHECK(e.a.x() == doctest::Approx(0.4));
}

TEST_CASE("feasibility uses the exact extrema, not only the endpoints") {
  // Jerk control: v(t) = 0.5 + 1.0 t - 0.75 t^2 peaks at t = 2/3 with 0.833 m/s, while both
  // endpoints (0.5 and 0.533 m/s at t = 1.3 s) are below a 0.8 m/s limit.
  Primitive m{{Vector3d::Zero(), Vector3d(0.5, 0, 0), Vector3d(1.0, 0, 0)}, Vector3d(-1.5, 0, 0), 1.3,
              ControlOrder::kJerk};
  CHECK(std::abs(m.end().v.x()) < 0.8);
  CHECK(axis_peaks(m).speed.x() == doctest::Approx(0.5 + 1.0 / 3.0));
  CHECK_FALSE(is_feasible(m, 0.8, 2.0));
  CHECK(is_feasible(m, 0.9, 2.0));
  // The acceleration at the end bounds |a|: 1 - 2.0 * 1.3 = -1.6 m/s^2.
  Primitive harsh = m;
  harsh.input.x() = -2.0;
  CHECK(is_feasible(harsh, 5.0, 1.7));
  CHECK_FALSE(is_feasible(harsh, 5.0, 1.2));

  Primitive fast{{Vector3d::Zero(), Vector3d(0.8, 0, 0), Vector3d::Zero()}, Vector3d(0.5, 0, 0), 1.3,
                 ControlOrder::kAcceleration};
  CHECK_FALSE(is_feasible(fast, 1.0, 0.5));  // ends at 1.45 m/s
  CHECK_FALSE(is_feasible(fast, 2.0, 0.4));  // input beyond a_max
}

TEST_CASE("a start beyond the speed limit is allowed only on primitives that slow down") {
  const State over{Vector3d::Zero(), Vector3d(1.3, 0, 0), Vector3d::Zero()};
  CHECK(is_feasible({over, Vector3d(-0.5, 0, 0), 1.3, ControlOrder::kAcceleration}, 1.0, 0.5));
  CHECK_FALSE(is_feasible({over, Vector3d(0, 0, 0), 1.3, ControlOrder::kAcceleration}, 1.0, 0.5));
}

TEST_CASE("the user term vanishes without force and penalises motion against the pull") {
  const Primitive along{{Vector3d::Zero(), Vector3d(0.5, 0, 0), Vector3d::Zero()}, Vector3d::Zero(), 1.3,
                        ControlOrder::kAcceleration};
  const Primitive against{{Vector3d::Zero(), Vector3d(-0.5, 0, 0), Vector3d::Zero()}, Vector3d::Zero(), 1.3,
                          ControlOrder::kAcceleration};
  const Vector3d pull(2.0, 0, 0);
  CHECK(user_alignment(along, 0.0, Vector3d::Zero(), 0.8) == 0.0);
  CHECK(user_alignment(along, 0.0, pull, 0.8) == doctest::Approx(0.0));
  // Against: |F| * 2 * integral_0^1.3 e^(-t/0.8) dt.
  const double expected = 2.0 * 2.0 * 0.8 * (1.0 - std::exp(-1.3 / 0.8));
  CHECK(user_alignment(against, 0.0, pull, 0.8) == doctest::Approx(expected).epsilon(1e-4));
  // Later in the plan the same primitive counts less.
  CHECK(user_alignment(against, 1.3, pull, 0.8) ==
        doctest::Approx(expected * std::exp(-1.3 / 0.8)).epsilon(1e-4));
}

TEST_CASE("the proximity density follows eq. 3's profile") {
  PlannerConfig c;
  CHECK(proximity_density(0.0, c) == doctest::Approx(25.0));
  CHECK(proximity_density(3.0, c) == 0.0);
  CHECK(proximity_density(1.0, c) == doctest::Approx(4.83).epsilon(0.01));
  CHECK(proximity_density(0.5, c) > proximity_density(1.0, c));
}

TEST_CASE("a trajectory evaluates across primitive boundaries and clamps outside its span") {
  const Primitive a{{Vector3d::Zero(), Vector3d::Zero(), Vector3d::Zero()}, Vector3d(0.5, 0, 0), 1.0,
                    ControlOrder::kAcceleration};
  const Primitive b{a.end(), Vector3d(-0.5, 0, 0), 1.0, ControlOrder::kAcceleration};
  const Trajectory t({a, b});
  CHECK(t.duration_s() == doctest::Approx(2.0));
  CHECK(t.at(1.0).p.x() == doctest::Approx(0.25));
  CHECK(t.at(1.5).v.x() == doctest::Approx(0.25));
  CHECK(t.at(5.0).p.x() == doctest::Approx(0.5));
  CHECK(t.at(-1.0).p.x() == doctest::Approx(0.0));
  CHECK(t.sample(0.5).size() == 5);
}
