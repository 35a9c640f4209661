// The server's DDS link with a tap, on the loopback domain 45 (tap_fixture.hpp): the tap sees
// every sample the link takes and writes with its drone, ROS 2 topic, ROS 2 type, direction
// and time; its bytes (header + CDR) are those the drones' side wrote or took off the wire and
// decode with Cyclone's own deserializer to the sample sent; a refused sample is tapped as
// received and still counted as refused.
#include "dds/cdr.hpp"
#include "dds/px4_wire.hpp"
#include "dds/wire.hpp"
#include "tap_fixture.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <cstring>
#include <map>
#include <string>

using namespace flockxr;
using namespace flockxr::dds;

namespace {

constexpr int kDomain = 45;

/// A C struct of `type` decoded from tapped bytes, freed on destruction.
template <class Msg>
class Decoded {
 public:
  Decoded(const dds_topic_descriptor_t& type, const std::vector<std::uint8_t>& cdr) : type_(type) {
    const auto r = deserialize_cdr(type, cdr, &msg);
    ok_ = r.ok();
    if (!ok_) why_ = r.error().reason;
  }
  ~Decoded() {
    if (ok_) dds_sample_free(&msg, &type_, DDS_FREE_CONTENTS);
  }
  Decoded(const Decoded&) = delete;
  Decoded& operator=(const Decoded&) = delete;
  bool ok() const { return ok_; }
  const std::string& why() const { return why_; }
  Msg msg{};

 private:
  const dds_topic_descriptor_t& type_;
  bool ok_ = false;
  std::string why_;
};

std::vector<const LinkSample*> on(const std::vector<LinkSample>& all, const std::string& topic) {
  std::vector<const LinkSample*> out;
  for (const auto& s : all)
    if (s.topic == topic) out.push_back(&s);
  return out;
}

/// Header 00 01 00 <pad>, padded to a multiple of 4 with <pad> zero bytes.
void check_framing(const LinkSample& s) {
  INFO(s.topic);
  REQUIRE(s.cdr.size() >= 8);
  CHECK(s.cdr.size() % 4 == 0);
  CHECK(s.cdr[0] == 0x00);
  CHECK(s.cdr[1] == 0x01);
  CHECK(s.cdr[2] == 0x00);
  const std::uint8_t pad = s.cdr[3];
  CHECK(pad < 4);
  for (std::size_t k = s.cdr.size() - pad; k < s.cdr.size(); ++k) CHECK(s.cdr[k] == 0);
}

}  // namespace

TEST_CASE("the tap sees every sample the link takes and writes, as CDR that Cyclone decodes back to the sample sent") {
  const auto before = unix_now_ns();
  auto opened = test::TapFixture::open(kDomain);
  REQUIRE_MESSAGE(opened.ok(), (opened.ok() ? "" : opened.error().reason));
  auto& f = **opened;
  const auto exchanged = f.exchange(10.0);
  REQUIRE_MESSAGE(exchanged.ok(), (exchanged.ok() ? "" : exchanged.error().reason));
  f.stop();
  const auto after = unix_now_ns();
  const auto all = f.samples();
  CHECK(all.size() == test::kReceived + test::kWritten);
  std::map<std::string, std::size_t> nth;  // samples seen per topic
  for (const auto& s : all) {
    check_framing(s);
    CHECK(s.unix_ns >= before);
    CHECK(s.unix_ns <= after);
    // The bytes are Cyclone's: what the drones' readers took off the wire from the link's
    // writers, what the drones' writers serialized (the same as serialize_cdr's).
    INFO(s.topic);
    if (s.outgoing) {
      CHECK(s.cdr == f.on_wire(s.topic));
    } else {
      const auto sent = f.sent(s.topic);
      const std::size_t k = nth[s.topic]++;
      REQUIRE(k < sent.size());
      CHECK(s.cdr == sent[k]);
    }
  }

  {
    const auto odom = on(all, "/drone0/odom");
    REQUIRE(odom.size() == 2);
    for (const auto* s : odom) {
      CHECK(s->drone_id == "drone0");
      CHECK(s->type == "nav_msgs/msg/Odometry");
      CHECK_FALSE(s->outgoing);
    }
    const Decoded<OdometryMsg> good(odometry_type(), odom[0]->cdr);
    REQUIRE_MESSAGE(good.ok(), good.why());
    CHECK(good.msg.pose.pose.position.x == test::kOdomPosition.x());
    CHECK(good.msg.pose.pose.position.y == test::kOdomPosition.y());
    CHECK(good.msg.pose.pose.position.z == test::kOdomPosition.z());
    CHECK(std::string(good.msg.header.frame_id) == "map");
    CHECK(std::string(good.msg.child_frame_id) == "drone0/base_link");
    // The refused one is recorded as it came.
    const Decoded<OdometryMsg> refused(odometry_type(), odom[1]->cdr);
    REQUIRE_MESSAGE(refused.ok(), refused.why());
    CHECK(std::isnan(refused.msg.pose.pose.position.x));
    CHECK(refused.msg.pose.pose.position.y == test::kOdomPosition.y());
  }
  {
    const auto cloud = on(all, "/drone0/cloud");
    REQUIRE(cloud.size() == 1);
    CHECK(cloud[0]->type == "sensor_msgs/msg/PointCloud2");
    CHECK_FALSE(cloud[0]->outgoing);
    const Decoded<CloudMsg> c(cloud_type(), cloud[0]->cdr);
    REQUIRE_MESSAGE(c.ok(), c.why());
    CHECK(std::string(c.msg.header.frame_id) == "drone0/base_link");
    CHECK(c.msg.width * c.msg.height == test::kCloudPoints);
    REQUIRE(c.msg.fields._length == 3);
    CHECK(std::string(c.msg.fields._buffer[2].name) == "z");
    REQUIRE(c.msg.data._length == test::kCloudPoints * 12);
    float xyz[3];
    std::memcpy(xyz, c.msg.data._buffer + 5 * 12, sizeof xyz);
    CHECK(xyz[0] == test::cloud_point(5).x());
    CHECK(xyz[1] == test::cloud_point(5).y());
    CHECK(xyz[2] == test::cloud_point(5).z());
  }
  {
    const auto cmd = on(all, "/drone0/cmd");
    REQUIRE(cmd.size() == 1);
    CHECK(cmd[0]->drone_id == "drone0");
    CHECK(cmd[0]->type == "trajectory_msgs/msg/MultiDOFJointTrajectory");
    CHECK(cmd[0]->outgoing);
    const Decoded<CommandMsg> c(command_type(), cmd[0]->cdr);
    REQUIRE_MESSAGE(c.ok(), c.why());
    REQUIRE(c.msg.points._length == 1);
    REQUIRE(c.msg.points._buffer[0].transforms._length == 1);
    const auto& t = c.msg.points._buffer[0].transforms._buffer[0].translation;
    CHECK(t.x == test::kCommandPosition.x());
    CHECK(t.y == test::kCommandPosition.y());
    CHECK(t.z == test::kCommandPosition.z());
    CHECK(c.msg.points._buffer[0].velocities._buffer[0].linear.y == test::kCommandVelocity.y());
    CHECK(std::string(c.msg.joint_names._buffer[0]) == "drone0");
  }
  {
    const auto odom = on(all, "/drone1/fmu/out/vehicle_odometry");
    REQUIRE(odom.size() == 1);
    CHECK(odom[0]->drone_id == "drone1");
    CHECK(odom[0]->type == "px4_msgs/msg/VehicleOdometry");
    CHECK_FALSE(odom[0]->outgoing);
    const Decoded<px4::OdometryMsg> o(px4::odometry_type(), odom[0]->cdr);
    REQUIRE_MESSAGE(o.ok(), o.why());
    CHECK(o.msg.position[0] == test::kPx4Position.x());
    CHECK(o.msg.position[2] == test::kPx4Position.z());
    const auto status = on(all, "/drone1/fmu/out/vehicle_status");
    REQUIRE(status.size() == 1);
    CHECK(status[0]->type == "px4_msgs/msg/VehicleStatus");
    const Decoded<px4::StatusMsg> st(px4::status_type(), status[0]->cdr);
    REQUIRE(st.ok());
    CHECK(st.msg.nav_state == px4::kNavStateOffboard);
    const auto ack = on(all, "/drone1/fmu/out/vehicle_command_ack");
    REQUIRE(ack.size() == 1);
    CHECK(ack[0]->type == "px4_msgs/msg/VehicleCommandAck");
    CHECK_FALSE(ack[0]->outgoing);
  }
  {
    const auto setpoint = on(all, "/drone1/fmu/in/trajectory_setpoint");
    REQUIRE(setpoint.size() == 1);
    CHECK(setpoint[0]->type == "px4_msgs/msg/TrajectorySetpoint");
    CHECK(setpoint[0]->outgoing);
    const Decoded<px4::SetpointMsg> sp(px4::setpoint_type(), setpoint[0]->cdr);
    REQUIRE(sp.ok());
    CHECK(sp.msg.position[0] == doctest::Approx(test::kCommandNed.x()));
    CHECK(sp.msg.position[1] == doctest::Approx(test::kCommandNed.y()));
    CHECK(sp.msg.position[2] == doctest::Approx(test::kCommandNed.z()));
    const auto heartbeat = on(all, "/drone1/fmu/in/offboard_control_mode");
    REQUIRE(heartbeat.size() == 1);
    CHECK(heartbeat[0]->type == "px4_msgs/msg/OffboardControlMode");
    CHECK(heartbeat[0]->outgoing);
    const auto command = on(all, "/drone1/fmu/in/vehicle_command");
    REQUIRE(command.size() == 1);
    CHECK(command[0]->type == "px4_msgs/msg/VehicleCommand");
    CHECK(command[0]->outgoing);
    const Decoded<px4::VehicleCommandMsg> vc(px4::vehicle_command_type(), command[0]->cdr);
    REQUIRE(vc.ok());
    CHECK(vc.msg.command == px4::kCmdComponentArmDisarm);
    CHECK(vc.msg.param1 == 1.0f);
  }
  // The link's validation is unchanged: drone0's NaN odometry is refused, the others accepted.
  const auto totals = f.link().totals();
  CHECK(totals.refused[static_cast<std::size_t>(drone::Refusal::kNonFinite)] == 1);
  CHECK(totals.odometry == 2);
  CHECK(totals.commands == 2);
}
