// The link's ROS 2 type names and the `ros2msg` definitions a recording gives them: each is
// compared with the text rosbag2 (rosbag2_cpp's LocalMessageDefinitionSource) builds from the
// official .msg files, computed outside this code from those files at the commits named in
// server/dds/ros2_msg_texts.cpp (size and 64-bit FNV-1a of the whole text).
#include "dds/px4_wire.hpp"
#include "dds/ros2_definitions.hpp"
#include "dds/ros2_msg_texts.hpp"
#include "dds/wire.hpp"

#include <doctest/doctest.h>

#include <cstdint>
#include <string>
#include <vector>

using namespace flockxr::dds;

namespace {

std::uint64_t fnv1a(std::string_view s) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (const char c : s) h = (h ^ static_cast<unsigned char>(c)) * 0x100000001b3ull;
  return h;
}

struct Expected {
  const char* type;
  std::size_t size;
  std::uint64_t fnv;
};

constexpr Expected kExpected[] = {
    {"nav_msgs/msg/Odometry", 3543, 0xd4a24c6c0b82bfc1ull},
    {"sensor_msgs/msg/PointCloud2", 2423, 0x70cc5e70f9a5c5fdull},
    {"trajectory_msgs/msg/MultiDOFJointTrajectory", 3299, 0x6438e63890a94759ull},
    {"px4_msgs/msg/VehicleOdometry", 1390, 0x5ff48a644919e249ull},
    {"px4_msgs/msg/TrajectorySetpoint", 609, 0x6560f22d9c6199f9ull},
    {"px4_msgs/msg/OffboardControlMode", 175, 0x2215f1ac7372d32dull},
    {"px4_msgs/msg/VehicleCommand", 23175, 0x4e240e35d9b4cd11ull},
    {"px4_msgs/msg/VehicleCommandAck", 1652, 0x279b10e5d4a712e2ull},
    {"px4_msgs/msg/VehicleStatus", 5537, 0x413956bff4dbaaf3ull},
};

/// The "MSG: " lines of a definition, in order.
std::vector<std::string> dependencies(std::string_view text) {
  std::vector<std::string> out;
  const std::string rule = "\n" + std::string(80, '=') + "\nMSG: ";
  for (std::size_t at = text.find(rule); at != std::string_view::npos; at = text.find(rule, at + 1)) {
    const std::size_t start = at + rule.size();
    out.emplace_back(text.substr(start, text.find('\n', start) - start));
  }
  return out;
}

}  // namespace

TEST_CASE("each type of the link has rosbag2's ros2msg definition, byte for byte") {
  for (const auto& e : kExpected) {
    INFO(e.type);
    const auto text = ros2msg_definition(e.type);
    REQUIRE(text.has_value());
    CHECK(text->size() == e.size);
    CHECK(fnv1a(*text) == e.fnv);
  }
}

TEST_CASE("a definition is the type's .msg text, then its dependencies depth first in sorted order") {
  const auto odom = ros2msg_definition("nav_msgs/msg/Odometry");
  REQUIRE(odom.has_value());
  const auto own = msg_text("nav_msgs/Odometry");
  REQUIRE(own.has_value());
  CHECK(odom->substr(0, own->size()) == *own);
  CHECK(dependencies(*odom) ==
        std::vector<std::string>{"geometry_msgs/PoseWithCovariance", "geometry_msgs/Pose", "geometry_msgs/Point",
                                 "geometry_msgs/Quaternion", "geometry_msgs/TwistWithCovariance", "geometry_msgs/Twist",
                                 "geometry_msgs/Vector3", "std_msgs/Header", "builtin_interfaces/Time"});
  const auto cmd = ros2msg_definition("trajectory_msgs/msg/MultiDOFJointTrajectory");
  REQUIRE(cmd.has_value());
  CHECK(dependencies(*cmd) == std::vector<std::string>{"std_msgs/Header", "builtin_interfaces/Time",
                                                       "trajectory_msgs/MultiDOFJointTrajectoryPoint",
                                                       "builtin_interfaces/Duration", "geometry_msgs/Transform",
                                                       "geometry_msgs/Quaternion", "geometry_msgs/Vector3",
                                                       "geometry_msgs/Twist"});
  CHECK(dependencies(*ros2msg_definition("px4_msgs/msg/VehicleStatus")).empty());
  // The short form names the same text; other types have none.
  CHECK(ros2msg_definition("sensor_msgs/PointCloud2") == ros2msg_definition("sensor_msgs/msg/PointCloud2"));
  CHECK_FALSE(ros2msg_definition("sensor_msgs/msg/Image").has_value());
  CHECK_FALSE(ros2msg_definition("").has_value());
}

TEST_CASE("the DDS type names of the link's idlc types become ROS 2's type names") {
  CHECK(ros2_type_name(odometry_type().m_typename) == "nav_msgs/msg/Odometry");
  CHECK(ros2_type_name(cloud_type().m_typename) == "sensor_msgs/msg/PointCloud2");
  CHECK(ros2_type_name(command_type().m_typename) == "trajectory_msgs/msg/MultiDOFJointTrajectory");
  CHECK(ros2_type_name(px4::vehicle_command_type().m_typename) == "px4_msgs/msg/VehicleCommand");
  CHECK(ros2_type_name("a::b_") == "a/b_");
  // Every type the tap names has a definition.
  for (const auto* type : {&odometry_type(), &cloud_type(), &command_type(), &px4::odometry_type(), &px4::setpoint_type(),
                           &px4::offboard_mode_type(), &px4::vehicle_command_type(), &px4::command_ack_type(),
                           &px4::status_type()})
    CHECK(ros2msg_definition(ros2_type_name(type->m_typename)).has_value());
}
