// The scenario's drone entries: ids by ROS 2's name rules, link profiles with their names,
// settable topics, cloud frames with their transforms, and refusals with the key and reason.
#include "sim/scenario/ros_names.hpp"
#include "sim/scenario/scenario.hpp"

#include <doctest/doctest.h>

using namespace flockxr::sim;

namespace {

flockxr::Result<Scenario> one_drone(const std::string& entry) {
  return parse_scenario("goal: [1, 2, 3]\ndrones:\n  - {position: [0, 0, 1], " + entry + "}\n");
}

void check_refused(const std::string& entry, const std::string& expected) {
  const auto r = one_drone(entry);
  CHECK_FALSE(r.ok());
  CHECK_MESSAGE(r.error().reason.find(expected) != std::string::npos, r.error().reason);
}

}  // namespace

TEST_CASE("drone ids follow ROS 2's name rules, refused with the key and the reason") {
  CHECK(validate_ros_name_token("drone0").ok());
  CHECK(validate_ros_name_token("_hidden_drone").ok());
  CHECK(validate_ros_name_token("0drone").error().reason == "must not start with a digit");
  check_refused("id: 7up", "drones[0].id: '7up' is not a ROS 2 name: must not start with a digit");
  check_refused("id: a-b", "drones[0].id: 'a-b' is not a ROS 2 name: must contain only letters, digits and '_' (found '-')");
  check_refused("id: a__b", "drones[0].id: 'a__b' is not a ROS 2 name: must not contain \"__\"");
  check_refused("id: \"\"", "drones[0].id: '' is not a ROS 2 name: must not be empty");
  check_refused("id: " + std::string(65, 'a'), "must be at most 64 characters");
}

TEST_CASE("topic names follow rmw's rules for fully qualified names") {
  CHECK(validate_ros_topic_name("/mavros/local_position/odom").ok());
  CHECK_FALSE(validate_ros_topic_name("mavros/odom").ok());  // relative
  CHECK(validate_ros_topic_name("/a//b").error().reason == "must not contain \"//\" or be \"/\"");
  CHECK(validate_ros_topic_name("/a/").error().reason == "must not end with '/'");
  CHECK(validate_ros_topic_name("/a/9b").error().reason == "part '9b' must not start with a digit");
  CHECK_FALSE(validate_ros_topic_name("/a/b c").ok());
  CHECK(validate_ros_namespace("").ok());
}

TEST_CASE("a dds drone's profile sets its names: ros2 by default, mavros, px4, all namespaced by id") {
  auto r = one_drone("id: d0, link: dds");
  REQUIRE_MESSAGE(r.ok(), r.error().reason);
  auto l = r->drones[0].dds;
  CHECK(l.profile == LinkProfile::kRos2);
  CHECK(l.odom_topic == "/d0/odom");
  CHECK(l.cloud_topic == "/d0/cloud");
  CHECK(l.cmd_topic == "/d0/cmd");
  CHECK(l.odom_frame == "map");
  CHECK(l.body_frame == "d0/base_link");

  r = one_drone("id: d0, link: dds, profile: mavros");
  REQUIRE_MESSAGE(r.ok(), r.error().reason);
  l = r->drones[0].dds;
  CHECK(l.odom_topic == "/d0/mavros/local_position/odom");
  CHECK(l.cmd_topic == "/d0/mavros/setpoint_trajectory/local");
  CHECK(l.body_frame == "base_link");

  r = one_drone("id: d0, link: dds, profile: mavros, namespace: \"\"");  // one MAVROS drone, not namespaced
  REQUIRE_MESSAGE(r.ok(), r.error().reason);
  CHECK(r->drones[0].dds.odom_topic == "/mavros/local_position/odom");

  r = one_drone("id: d0, link: dds, profile: px4, namespace: /px4_1, px4_system_id: 2");
  REQUIRE_MESSAGE(r.ok(), r.error().reason);
  l = r->drones[0].dds;
  CHECK(l.odom_topic == "/px4_1/fmu/out/vehicle_odometry");
  CHECK(l.cmd_topic == "/px4_1/fmu/in/trajectory_setpoint");
  CHECK(l.px4_topic("in/offboard_control_mode") == "/px4_1/fmu/in/offboard_control_mode");
  CHECK(l.px4_system_id == 2);
}

TEST_CASE("topics and frames are settable per drone, and a cloud frame carries its transform to the body") {
  const auto r = one_drone(
      "id: d0, link: dds, profile: mavros, topics: {cloud: /d0/camera/depth/color/points}, "
      "frames: {clouds: [{frame_id: camera_depth_optical_frame, translation_m: [0.1, 0, 0.05], rpy_deg: [-90, 0, -90]}]}");
  REQUIRE_MESSAGE(r.ok(), r.error().reason);
  const auto& l = r->drones[0].dds;
  CHECK(l.cloud_topic == "/d0/camera/depth/color/points");
  CHECK(l.odom_topic == "/d0/mavros/local_position/odom");  // the others keep the profile's
  REQUIRE(l.cloud_frames.size() == 1);
  CHECK(l.cloud_frames[0].frame_id == "camera_depth_optical_frame");
  // The optical z axis (forward) is the body's x; a point 2 m ahead of the camera:
  const Eigen::Vector3d p = l.cloud_frames[0].to_body * Eigen::Vector3d(0, 0, 2);
  CHECK((p - Eigen::Vector3d(2.1, 0, 0.05)).norm() < 1e-12);
  CHECK((l.cloud_frames[0].to_body.linear() * Eigen::Vector3d::UnitX() - Eigen::Vector3d(0, -1, 0)).norm() < 1e-12);
}

TEST_CASE("bad link entries are refused with the key path and the reason") {
  check_refused("link: dds, profile: ardupilot", "drones[0].profile: expected ros2, mavros or px4");
  check_refused("link: dds, topics: {odom: odom}", "drones[0].topics.odom: 'odom' is not a ROS 2 topic name: must be absolute");
  check_refused("link: dds, topics: {cmd: /a/0}", "drones[0].topics.cmd: '/a/0' is not a ROS 2 topic name: part '0' must not start with a digit");
  check_refused("link: dds, topics: {imu: /imu}", "drones[0].topics.imu: is not a known key");
  check_refused("link: dds, namespace: x", "drones[0].namespace: 'x' is not a ROS 2 namespace");
  check_refused("profile: mavros", "drones[0].profile: only for link: dds");
  check_refused("link: dds, px4_system_id: 3", "drones[0].px4_system_id: only for profile: px4");
  check_refused("link: dds, profile: px4, px4_system_id: 0", "drones[0].px4_system_id: must be in 1..255");
  check_refused("link: dds, frames: {clouds: [{translation_m: [0, 0, 0]}]}", "drones[0].frames.clouds[0].frame_id: is required");
  check_refused("id: d0, link: dds, frames: {clouds: [{frame_id: d0/base_link}]}",
                "drones[0].frames.clouds[0].frame_id: 'd0/base_link' is the body frame or listed twice");
  check_refused("link: dds, frames: {odom: \"\"}", "drones[0].frames.odom: must not be empty");
}
