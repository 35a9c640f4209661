// The link's samples as CDR bytes (dds/cdr.hpp), without DDS traffic: the exact layout of a
// small px4 message written by hand, the padding Cyclone 0.10 adds, both byte orders read,
// and what the reader refuses.
#include "dds/cdr.hpp"
#include "dds/px4_wire.hpp"
#include "dds/wire.hpp"

#include <doctest/doctest.h>

#include <string>
#include <vector>

using namespace flockxr;
using namespace flockxr::dds;

namespace {

/// px4_msgs/OffboardControlMode{timestamp 0x0102030405060708, position, acceleration, actuator}.
px4::OffboardModeMsg heartbeat() {
  px4::OffboardModeMsg m{};
  m.timestamp = 0x0102030405060708ull;
  m.position = true;
  m.acceleration = true;
  m.actuator = true;
  return m;
}

// XCDR1: uint64 (8-aligned from the body's start), six booleans; 14 bytes, 2 of padding.
const std::vector<std::uint8_t> kHeartbeatLittle = {0x00, 0x01, 0x00, 0x02, 0x08, 0x07, 0x06, 0x05, 0x04, 0x03,
                                                    0x02, 0x01, 1,    0,    1,    0,    0,    1,    0,    0};
const std::vector<std::uint8_t> kHeartbeatBig = {0x00, 0x00, 0x00, 0x02, 0x01, 0x02, 0x03, 0x04, 0x05, 0x06,
                                                 0x07, 0x08, 1,    0,    1,    0,    0,    1,    0,    0};

}  // namespace

TEST_CASE("serialize_cdr lays a sample out as XCDR1 little endian behind its header, padded to 4 bytes") {
  const auto m = heartbeat();
  const auto cdr = serialize_cdr(px4::offboard_mode_type(), &m);
  REQUIRE(cdr.ok());
  CHECK(*cdr == kHeartbeatLittle);
}

TEST_CASE("deserialize_cdr reads either byte order back into the C struct") {
  for (const auto* bytes : {&kHeartbeatLittle, &kHeartbeatBig}) {
    px4::OffboardModeMsg m{};
    const auto r = deserialize_cdr(px4::offboard_mode_type(), *bytes, &m);
    REQUIRE(r.ok());
    CHECK(m.timestamp == 0x0102030405060708ull);
    CHECK(m.position);
    CHECK_FALSE(m.velocity);
    CHECK(m.acceleration);
    CHECK(m.actuator);
  }
}

TEST_CASE("a command with strings and sequences goes through serialize_cdr and deserialize_cdr unchanged") {
  CommandOut out("drone3", "map");
  sim::DroneCommand c;
  c.p = {1.0, -2.0, 3.5};
  c.v = {0.5, 0.25, -0.125};
  c.yaw_rad = 1.0;
  const auto cdr = serialize_cdr(command_type(), &out.set(c, 1234.5));
  REQUIRE(cdr.ok());
  CHECK(cdr->size() % 4 == 0);
  CHECK((*cdr)[3] == (4 - (cdr->size() - 4 - (*cdr)[3]) % 4) % 4);
  CommandMsg back{};
  REQUIRE(deserialize_cdr(command_type(), *cdr, &back).ok());
  CHECK(back.header.stamp.sec == 1234);
  CHECK(back.header.stamp.nanosec == 500000000u);
  CHECK(std::string(back.header.frame_id) == "map");
  REQUIRE(back.joint_names._length == 1);
  CHECK(std::string(back.joint_names._buffer[0]) == "drone3");
  REQUIRE(back.points._length == 1);
  CHECK(back.points._buffer[0].transforms._buffer[0].translation.z == 3.5);
  CHECK(back.points._buffer[0].velocities._buffer[0].linear.z == -0.125);
  dds_sample_free(&back, &command_type(), DDS_FREE_CONTENTS);
}

TEST_CASE("deserialize_cdr refuses what is not a valid XCDR1 sample of the type") {
  px4::OffboardModeMsg m{};
  CHECK_FALSE(deserialize_cdr(px4::offboard_mode_type(), std::vector<std::uint8_t>{0x00, 0x01}, &m).ok());
  auto xcdr2 = kHeartbeatLittle;
  xcdr2[1] = 0x07;  // CDR2_LE
  CHECK_FALSE(deserialize_cdr(px4::offboard_mode_type(), xcdr2, &m).ok());
  const std::vector<std::uint8_t> short_body(kHeartbeatLittle.begin(), kHeartbeatLittle.begin() + 14);
  CHECK_FALSE(deserialize_cdr(px4::offboard_mode_type(), short_body, &m).ok());
  auto not_bool = kHeartbeatLittle;
  not_bool[12] = 2;
  CHECK(deserialize_cdr(px4::offboard_mode_type(), not_bool, &m).error().kind == ErrorKind::kInvalidInput);

  CommandOut out("drone3", "map");
  const auto cdr = serialize_cdr(command_type(), &out.set(sim::DroneCommand{}, 1.0));
  REQUIRE(cdr.ok());
  auto long_string = *cdr;
  long_string[14] = 0xff;  // header.frame_id's length, far beyond the sample
  CommandMsg back{};
  CHECK_FALSE(deserialize_cdr(command_type(), long_string, &back).ok());
}
