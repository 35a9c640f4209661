// flockxr-dronesim's PX4: arming and offboard only by command, offboard only with the
// heartbeat, and the failsafe when it stops.
#include "px4_vehicle.hpp"

#include <doctest/doctest.h>

using flockxr::dronesim::Px4Vehicle;
using flockxr::sim::DroneCommand;
using flockxr::sim::DroneState;

TEST_CASE("a simulated PX4 arms and enters offboard only when told, and only with the heartbeat") {
  Px4Vehicle px4(0.5, false);
  DroneState s;
  s.p = {1, 2, 1};
  const DroneCommand go{{5, 0, 1}, {1, 0, 0}, {0, 0, 0}, 0.0};
  px4.on_setpoint(go);
  px4.on_heartbeat(0.0);
  GIVEN("set-points and heartbeats but no command") {
    THEN("it stays disarmed and holds") {
      CHECK_FALSE(px4.armed());
      CHECK(px4.active(0.1, s).p == s.p);
      CHECK(px4.nav_state() == 2);
    }
  }
  WHEN("armed, then switched to offboard while the heartbeat streams") {
    CHECK(px4.on_command(400, 1.0f, 0.0f, 0.1).result == 0);
    CHECK(px4.armed());
    CHECK(px4.on_command(176, 1.0f, 6.0f, 0.2).result == 0);
    THEN("it follows the set-points") {
      CHECK(px4.offboard());
      CHECK(px4.nav_state() == 14);
      CHECK(px4.active(0.3, s).p == go.p);
    }
    THEN("when the heartbeat stops it leaves offboard and holds where it is") {
      s.p = {2, 0, 1};
      const auto hold = px4.active(0.6, s);
      CHECK_FALSE(px4.offboard());
      CHECK(px4.nav_state() == 4);
      CHECK(hold.p == s.p);
      CHECK(hold.v == Eigen::Vector3d::Zero());
      CHECK(px4.offboard_losses() == 1);
      AND_THEN("a returning heartbeat does not re-enter offboard by itself") {
        px4.on_heartbeat(1.0);
        CHECK(px4.active(1.0, s).p == s.p);
        CHECK_FALSE(px4.offboard());
      }
    }
  }
  WHEN("offboard is asked for without a fresh heartbeat") {
    px4.on_command(400, 1.0f, 0.0f, 0.1);
    const auto answer = px4.on_command(176, 1.0f, 6.0f, 2.0);
    THEN("it is temporarily rejected") {
      CHECK(answer.result == 1);
      CHECK_FALSE(px4.offboard());
    }
  }
  WHEN("an unknown command arrives") {
    CHECK(px4.on_command(21, 0.0f, 0.0f, 0.1).result == 3);
  }
}

TEST_CASE("with the preflight done, a simulated PX4 enters offboard at the first heartbeat") {
  Px4Vehicle px4(0.5, true);
  CHECK(px4.armed());
  CHECK_FALSE(px4.offboard());
  px4.on_heartbeat(0.0);
  CHECK(px4.offboard());
}
