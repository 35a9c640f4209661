// The copies between idlc's C structs and the link core's views (server/dds/wire.cpp): a sample
// whose sequence says it has elements but whose buffer is null reads as empty, never through
// the null pointer.
#include "dds/wire.hpp"

#include <doctest/doctest.h>

using namespace flockxr;
using drone::Refusal;

TEST_CASE("a cloud whose fields and data buffers are null reads as empty and is refused") {
  dds::CloudMsg m{};
  m.height = 1;
  m.width = 10;
  m.point_step = drone::kXyzPointStep;
  m.row_step = 10 * drone::kXyzPointStep;
  m.fields._length = 3;  // claims three fields, holds none
  m.data._length = 120;  // claims 120 bytes, holds none
  std::vector<drone::PointFieldView> fields;
  const auto v = dds::view(m, fields);
  CHECK(v.fields.empty());
  CHECK(v.data.empty());
  CHECK(drone::decode_cloud(v, {}).refusal == Refusal::kBadLayout);
}

TEST_CASE("a command whose points or transforms buffers are null reads as empty and is refused") {
  dds::CommandMsg m{};
  m.points._length = 1;
  auto v = dds::view(m);
  CHECK(v.points == 0);
  CHECK(drone::decode_command(v, {}).refusal == Refusal::kEmptyCommand);

  trajectory_msgs_msg_dds__MultiDOFJointTrajectoryPoint_ point{};
  point.transforms._length = 1;
  point.velocities._length = 1;
  point.accelerations._length = 1;
  m.points = {1, 1, &point, false};
  v = dds::view(m);
  CHECK(v.points == 1);
  CHECK(v.transforms == 0);
  CHECK_FALSE(v.velocity.has_value());
  CHECK_FALSE(v.acceleration.has_value());
  CHECK(drone::decode_command(v, {}).refusal == Refusal::kEmptyCommand);
}
