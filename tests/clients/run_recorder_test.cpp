#include "run_recorder.hpp"

#include <doctest/doctest.h>

#include <cstdio>
#include <fstream>
#include <sstream>

using flockxr::client::RunRecorder;
using Eigen::Vector3d;

namespace {

/// A scenario with one box in the way and the goal 4 m ahead.
flockxr::sim::Scenario scenario() {
  flockxr::sim::Scenario sc;
  sc.goal = Vector3d(4, 0, 1);
  sc.loop.goal_tolerance_m = 0.5;
  sc.planner.robot_radius_m = 0.8;
  sc.world = flockxr::sim::World({flockxr::sim::Box{Vector3d(2, 1.5, 0), Vector3d(3, 2.5, 3)}}, {}, true);
  return sc;
}

}  // namespace

TEST_CASE("a run seen over the wire gives the experiment's metrics and stops at the goal") {
  const auto sc = scenario();
  RunRecorder run(sc);
  // Two drones 1 m apart flying along x at 1 m/s, sampled at 10 Hz from team time 7 s.
  for (int k = 0; k <= 40; ++k) {
    const double x = 0.1 * k;
    run.add(7.0 + 0.1 * k, {Vector3d(x, 0.5, 1), Vector3d(x, -0.5, 1)}, Vector3d(x, 0, 1), Vector3d(x + 0.2, 0, 1),
            Vector3d(x + 1, 0, 1), 2.0);
  }
  CHECK(run.reached_goal());
  const auto samples = run.samples();
  run.add(11.5, {Vector3d(9, 0.5, 1), Vector3d(9, -0.5, 1)}, Vector3d(9, 0, 1), Vector3d(9, 0, 1), Vector3d(9, 0, 1), 0);
  CHECK(run.samples() == samples);  // nothing after the goal
  const auto m = run.metrics();
  CHECK(m.reached_goal == 1.0);
  CHECK(m.time_to_goal_s == doctest::Approx(3.5));  // x = 3.5: the barycentre within 0.5 m of the goal
  CHECK(m.distance_traveled_m == doctest::Approx(3.5));
  CHECK(m.min_inter_agent_distance_m == doctest::Approx(1.0));
  CHECK(m.min_obstacle_distance_m == doctest::Approx(1.0));  // the drone at y 0.5 passes 1 m below the box
  CHECK(m.mean_user_force_n == doctest::Approx(2.0));
  // The planner keeps 0.8 m clear of the barycentre, the drones are 0.5 m from it: a drone may
  // come to 0.3 m; the closest is 1.0 m from the box, 0.7 m more than that.
  CHECK(m.min_clearance_margin_m == doctest::Approx(0.7));

  const std::string path = "run_recorder_test_metrics.csv";
  REQUIRE(run.write_csv(path).ok());
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  CHECK(text.str().rfind("metric,value\ndistance_traveled_m,3.5", 0) == 0);
  CHECK(text.str().find("reached_goal,1\n") != std::string::npos);
  std::remove(path.c_str());
}

TEST_CASE("a run that never reaches the goal reports its duration and 0") {
  const auto sc = scenario();  // the recorder keeps a reference (ASan: stack-use-after-scope)
  RunRecorder run(sc);
  run.add(0.0, {Vector3d(0, 0, 1)}, Vector3d(0, 0, 1), Vector3d(0, 0, 1), Vector3d(0, 0, 1), 0);
  run.add(2.0, {Vector3d(1, 0, 1)}, Vector3d(1, 0, 1), Vector3d(1, 0, 1), Vector3d(1, 0, 1), 0);
  CHECK(!run.reached_goal());
  CHECK(run.metrics().reached_goal == 0.0);
  CHECK(run.metrics().time_to_goal_s == doctest::Approx(2.0));
  CHECK(run.write_csv("/nonexistent-dir/x.csv").error().reason == "cannot write /nonexistent-dir/x.csv");
}
