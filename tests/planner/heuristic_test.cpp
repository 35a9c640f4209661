#include "planner/core/heuristic.hpp"

#include <doctest/doctest.h>

using flockxr::planner::min_time_1d;
using flockxr::planner::min_time_to_goal;
using Eigen::Vector3d;

TEST_CASE("the one-axis minimum time ramps up and cruises") {
  CHECK(min_time_1d(0.0, 0.0, 1.0, 0.5) == 0.0);
  CHECK(min_time_1d(0.25, 0.0, 1.0, 0.5) == doctest::Approx(1.0));    // never reaches v_max
  CHECK(min_time_1d(2.0, 0.0, 1.0, 0.5) == doctest::Approx(3.0));     // 2 s ramp over 1 m, 1 s cruise
  CHECK(min_time_1d(1.0, 1.0, 1.0, 0.5) == doctest::Approx(1.0));     // already cruising
  CHECK(min_time_1d(1.0, -1.0, 1.0, 0.5) > min_time_1d(1.0, 0.0, 1.0, 0.5));  // moving away first
}

TEST_CASE("the goal heuristic is zero inside the tolerance and bounded by the slowest axis") {
  CHECK(min_time_to_goal(Vector3d(0, 0, 1), Vector3d::Zero(), Vector3d(0.3, 0.3, 1), 0.5, 1.0, 0.5) == 0.0);
  const double t = min_time_to_goal(Vector3d(0, 0, 1), Vector3d::Zero(), Vector3d(3, 1, 1), 0.5, 1.0, 0.5);
  CHECK(t == doctest::Approx(min_time_1d(2.5, 0.0, 1.0, 0.5)));
}
