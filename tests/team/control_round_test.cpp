#include "team/core/control_round.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <vector>

using namespace flockxr;
using namespace flockxr::team;
using Eigen::Vector3d;

namespace {

/// Three drones in the paper's triangle at 1 m, goal 5 m ahead, the planner's band 0.6-1.4 m.
RoundConfig three_drones() {
  RoundConfig c;
  c.drones = 3;
  c.drone_ids = {"a", "b", "c"};
  c.goal = Vector3d(5, 0, 1);
  c.z_min_m = 0.6;
  c.z_max_m = 1.4;
  c.loop.replan_period_s = 2.0;
  c.loop.replan_force_angle_deg = 0.0;
  c.loop.replan_force_change_n = 0.0;
  return c;
}

const std::vector<Vector3d> kTriangle{Vector3d(0.87, 0, 1), Vector3d(-0.43, 0.75, 1), Vector3d(-0.43, -0.75, 1)};

void report_all(ControlRound& round, const std::vector<Vector3d>& at, double stamp_s = 0.0) {
  for (std::size_t i = 0; i < at.size(); ++i) REQUIRE(round.report(i, DroneOdometry{at[i], Vector3d::Zero(), 0.0}, stamp_s));
}

/// A plan along +x at `speed` [m/s] for `duration` [s] from `from`.
planner::PlanResult straight_plan(const Vector3d& from, double speed, double duration) {
  planner::Primitive m;
  m.start.p = from;
  m.start.v = Vector3d(speed, 0, 0);
  m.duration_s = duration;
  planner::PlanResult r;
  r.status = planner::PlanStatus::kOk;
  r.trajectory = planner::Trajectory({m});
  return r;
}

}  // namespace

TEST_CASE("a round waits for every live drone, at most every half period, and not for a drone that fell silent") {
  ControlRound round(three_drones());
  const double dt = round.period_s();
  CHECK(dt == doctest::Approx(0.02));
  GIVEN("no round yet and two of three drones reported") {
    REQUIRE(round.report(0, DroneOdometry{kTriangle[0], {}, 0.0}, 0.0));
    REQUIRE(round.report(1, DroneOdometry{kTriangle[1], {}, 0.0}, 0.0));
    THEN("the round waits for the third, which is pending, not lost") {
      CHECK_FALSE(round.ready(0.0));
      CHECK_FALSE(round.live(2));
    }
    WHEN("the third reports") {
      REQUIRE(round.report(2, DroneOdometry{kTriangle[2], {}, 0.0}, 0.0));
      THEN("the first round is ready at once") { CHECK(round.ready(0.0)); }
    }
  }
  GIVEN("a first round over three drones") {
    report_all(round, kTriangle);
    REQUIRE(round.begin(dt).live);
    round.control();
    WHEN("all report again") {
      report_all(round, kTriangle);
      THEN("the next round waits half a period, not more") {
        CHECK_FALSE(round.ready(0.4 * dt));
        CHECK(round.ready(0.5 * dt));
      }
    }
    WHEN("one drone's link says it is lost and the others report") {
      round.lose(1);
      REQUIRE(round.report(0, DroneOdometry{kTriangle[0], {}, 0.0}, 0.0));
      REQUIRE(round.report(2, DroneOdometry{kTriangle[2], {}, 0.0}, 0.0));
      THEN("the round does not wait for it and steps the two others only") {
        CHECK(round.ready(dt));
        CHECK_FALSE(round.live(1));
        REQUIRE(round.begin(dt).live);
        const auto& result = round.control();
        REQUIRE(result.commands.size() == 2);
        CHECK(result.commands[0].slot == 0);
        CHECK(result.commands[1].slot == 2);
        CHECK(result.step.p_bar.isApprox((kTriangle[0] + kTriangle[2]) / 2));
        const auto report = round.report();
        REQUIRE(report.drones.size() == 3);
        CHECK(report.drones[1].lost);
        CHECK_FALSE(report.drones[0].lost);
        CHECK(report.drones[1].id == "b");
        CHECK(report.commanded.size() == 2);
      }
    }
    WHEN("a drone stays silent for longer than drone_timeout_s") {
      const auto rounds = static_cast<int>(std::ceil(round.config().drone_timeout_s / dt)) + 2;
      std::size_t commanded = 0;
      for (int k = 0; k < rounds; ++k) {
        REQUIRE(round.report(0, DroneOdometry{kTriangle[0], {}, 0.0}, 0.0));
        REQUIRE(round.report(1, DroneOdometry{kTriangle[1], {}, 0.0}, 0.0));
        round.begin(dt);
        commanded = round.control().commands.size();
      }
      THEN("it is out of the team; its next odometry brings it back") {
        CHECK_FALSE(round.live(2));
        CHECK(commanded == 2);
        REQUIRE(round.report(2, DroneOdometry{kTriangle[2], {}, 0.0}, 0.0));
        CHECK(round.live(2));
      }
    }
  }
}

TEST_CASE("odometry from a slot that does not exist or with a non-finite value is refused") {
  ControlRound round(three_drones());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CHECK_FALSE(round.report(3, DroneOdometry{Vector3d::Zero(), {}, 0.0}, 0.0));
  CHECK_FALSE(round.report(0, DroneOdometry{Vector3d(nan, 0, 1), {}, 0.0}, 0.0));
  CHECK_FALSE(round.report(0, DroneOdometry{Vector3d::Zero(), Vector3d(0, nan, 0), 0.0}, 0.0));
  CHECK_FALSE(round.report(0, DroneOdometry{Vector3d::Zero(), {}, nan}, 0.0));
  CHECK_FALSE(round.live(0));
  // With nobody in the team a round asks for nothing and commands nobody.
  const auto needs = round.begin(round.period_s());
  CHECK_FALSE(needs.live);
  CHECK_FALSE(needs.plan);
  CHECK(round.control().commands.empty());
}

TEST_CASE("the clock advances by the time since the last round, held within half and twice a period") {
  ControlRound round(three_drones());
  const double dt = round.period_s();
  report_all(round, kTriangle);
  round.begin(123.0);  // the first round runs at 0 whatever the host's clock says
  CHECK(round.clock_s() == 0.0);
  round.begin(10.0);
  CHECK(round.clock_s() == doctest::Approx(2 * dt));
  round.begin(0.0);
  CHECK(round.clock_s() == doctest::Approx(2.5 * dt));
  round.begin(0.013);
  CHECK(round.clock_s() == doctest::Approx(2.5 * dt + 0.013));
}

TEST_CASE("replans: on the period, at once after a new goal, never two in flight, and from the live barycentre") {
  ControlRound round(three_drones());
  const double dt = round.period_s();
  report_all(round, {Vector3d(0.87, 0, 0.2), Vector3d(-0.43, 0.75, 0.2), Vector3d(-0.43, -0.75, 0.2)});
  const auto first = round.begin(dt);
  REQUIRE(first.plan);
  THEN("the first request starts at the barycentre, lifted into the planner's band, toward the goal") {
    CHECK(first.plan->start.p.head<2>().isApprox(Eigen::Vector2d(0.01 / 3, 0), 1e-9));
    CHECK(first.plan->start.p.z() == doctest::Approx(0.6));
    CHECK(first.plan->final_goal.isApprox(Vector3d(5, 0, 1)));
    CHECK(first.plan->user_force_n.isZero());  // nobody holds control
  }
  REQUIRE(first.voxels);
  CHECK(first.voxels->radius_m == round.config().voxel_radius_m);
  round.control();

  WHEN("the answer has not come") {
    for (int k = 0; k < 150; ++k) {
      report_all(round, kTriangle);
      const auto needs = round.begin(dt);
      CHECK_FALSE(needs.plan);  // one in flight: even after the period (3 s) no second one
      round.control();
    }
    THEN("a failed request lets the next round ask again") {
      round.plan_failed();
      report_all(round, kTriangle);
      CHECK(round.begin(dt).plan);
    }
  }
  WHEN("a plan arrives") {
    round.accept_plan(straight_plan(Vector3d(0, 0, 1), 0.5, 10.0));
    std::size_t requests = 0;
    double first_request_s = -1.0;
    for (int k = 0; k < 110; ++k) {  // 2.2 s
      report_all(round, kTriangle);
      const auto needs = round.begin(dt);
      if (needs.plan) {
        ++requests;
        if (first_request_s < 0) first_request_s = round.clock_s();
        round.accept_plan(straight_plan(needs.plan->start.p, 0.5, 10.0));
      }
      round.control();
    }
    THEN("the next request comes on the period") {
      CHECK(requests == 1);
      CHECK(first_request_s == doctest::Approx(2.0).epsilon(1e-6));
    }
    THEN("a new goal asks for a plan in the next round") {
      round.set_goal(Vector3d(0, 5, 1));
      report_all(round, kTriangle);
      const auto needs = round.begin(dt);
      REQUIRE(needs.plan);
      CHECK(needs.plan->final_goal.isApprox(Vector3d(0, 5, 1)));
    }
  }
  WHEN("a drone is lost and a plan arrives") {
    // The live drones sit 0.5 m along the plan; the lost one's last odometry is 3 m behind.
    report_all(round, {Vector3d(0.5, 0.5, 1), Vector3d(0.5, -0.5, 1), Vector3d(-2.5, 0, 1)});
    round.begin(dt);
    round.control();
    round.lose(2);
    round.accept_plan(straight_plan(Vector3d(0, 0, 1), 0.5, 10.0));
    THEN("the plan is joined at the barycentre of the live drones, not of all slots") {
      CHECK(round.barycentre().isApprox(Vector3d(0.5, 0, 1)));
      CHECK(round.reference().position().x() == doctest::Approx(0.5).epsilon(0.02));
    }
  }
}

TEST_CASE("a pull that turns replans early only when the trigger is configured") {
  for (const double angle : {0.0, 30.0}) {
    CAPTURE(angle);
    auto config = three_drones();
    config.loop.replan_force_angle_deg = angle;
    ControlRound round(config);
    const double dt = round.period_s();
    report_all(round, kTriangle);
    round.set_marker(Marker{Vector3d(2, 0, 1), Vector3d::Zero()});
    auto needs = round.begin(dt);
    REQUIRE(needs.plan);
    CHECK(needs.plan->user_force_n.x() > 1.0);  // toward the marker
    round.accept_plan(straight_plan(needs.plan->start.p, 0.5, 10.0));
    round.control();
    round.set_marker(Marker{Vector3d(0, 2, 1), Vector3d::Zero()});  // the pull turns by 90 deg
    report_all(round, kTriangle);
    needs = round.begin(dt);
    CHECK(needs.plan.has_value() == (angle > 0.0));
  }
}

TEST_CASE("commands stay within the team's speed and acceleration limits at every round, and reports follow the publish rate") {
  auto config = three_drones();
  config.publish_rate_hz = 25.0;
  ControlRound round(config);
  const double dt = round.period_s();
  const auto& limits = config.control.team;
  std::vector<Vector3d> at = kTriangle;
  std::vector<Vector3d> velocity(3, Vector3d::Zero());
  round.set_marker(Marker{Vector3d(6, 3, 1), Vector3d::Zero()});  // a pull at the cap, sideways of the plan
  std::size_t published = 0;
  const int rounds = 500;  // 10 s
  for (int k = 0; k < rounds; ++k) {
    for (std::size_t i = 0; i < 3; ++i) REQUIRE(round.report(i, DroneOdometry{at[i], velocity[i], 0.0}, k * dt));
    const auto needs = round.begin(dt);
    if (needs.plan) round.accept_plan(straight_plan(needs.plan->start.p, 0.5, 10.0));
    if (needs.voxels) round.accept_voxels({Vector3d(3, 1.5, 1)});  // one obstacle voxel beside the way
    const auto& result = round.control();
    REQUIRE(result.commands.size() == 3);
    published += result.publish;
    for (const auto& c : result.commands) {
      CHECK(c.command.v.norm() <= limits.max_speed_mps + 1e-9);
      CHECK(c.command.a.norm() <= limits.max_accel_mps2 + 1e-9);
      at[c.slot] = c.command.p;  // drones that follow their commands exactly
      velocity[c.slot] = c.command.v;
    }
  }
  CHECK(published == rounds / 2);
  const auto report = round.report();
  CHECK(report.time_s == doctest::Approx((rounds - 1) * dt));
  CHECK(report.stamp_s == doctest::Approx((rounds - 1) * dt));
  CHECK(report.user_force_n.norm() <= config.control.user.max_force_n + 1e-9);
  CHECK(report.p_bar.x() > 1.0);  // the team went along the plan
}
