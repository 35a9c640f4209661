#include "drone/core/drone_inbox.hpp"
#include "drone/core/failsafe.hpp"
#include "drone/core/heading.hpp"
#include "drone/core/link_codec.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <cstring>
#include <limits>

using namespace flockxr;
using drone::Refusal;

namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

drone::PointCloudView xyz_view(const std::vector<std::uint8_t>& data, std::uint32_t width,
                               std::span<const drone::PointFieldView> fields) {
  drone::PointCloudView v;
  v.width = width;
  v.height = 1;
  v.fields = fields;
  v.point_step = drone::kXyzPointStep;
  v.row_step = width * drone::kXyzPointStep;
  v.data = data;
  return v;
}

}  // namespace

TEST_CASE("odometry round-trips: the body-frame twist comes back as the inertial velocity") {
  sim::DroneState s;
  s.p = {1.0, -2.0, 1.5};
  s.v = {0.3, 0.4, -0.1};
  s.yaw_rad = 1.2;
  const auto wire = drone::encode_odometry(s, 10.0);
  CHECK(wire.linear_body.norm() == doctest::Approx(s.v.norm()));
  CHECK(wire.linear_body.x() != doctest::Approx(s.v.x()));  // rotated into the body
  const auto back = drone::decode_odometry(wire, {});
  REQUIRE(back.state);
  CHECK((back.state->p - s.p).norm() < 1e-12);
  CHECK((back.state->v - s.v).norm() < 1e-12);
  CHECK(back.state->yaw_rad == doctest::Approx(1.2));
  CHECK((back.pose.translation() - s.p).norm() < 1e-12);
}

TEST_CASE("odometry with NaN, a bad quaternion or an absurd position is refused with its reason") {
  auto o = drone::encode_odometry({}, 1.0);
  o.position.x() = kNan;
  CHECK(drone::decode_odometry(o, {}).refusal == Refusal::kNonFinite);
  CHECK_FALSE(drone::decode_odometry(o, {}).state);
  o = drone::encode_odometry({}, 1.0);
  o.orientation_xyzw = {0.0, 0.0, 0.0, 0.0};
  CHECK(drone::decode_odometry(o, {}).refusal == Refusal::kBadQuaternion);
  o = drone::encode_odometry({}, 1.0);
  o.position.z() = 1e9;
  CHECK(drone::decode_odometry(o, {}).refusal == Refusal::kOutOfRange);
  o = drone::encode_odometry({}, kNan);
  CHECK(drone::decode_odometry(o, {}).refusal == Refusal::kNonFinite);
}

TEST_CASE("an xyz float32 cloud decodes, and non-finite points are dropped and counted") {
  std::vector<Eigen::Vector3f> pts{{1.f, 2.f, 3.f}, {std::nanf(""), 0.f, 0.f}, {-1.f, 0.5f, 2.f}};
  const auto data = drone::encode_cloud_data(pts);
  const auto fields = drone::xyz_fields();
  const auto r = drone::decode_cloud(xyz_view(data, 3, fields), {});
  REQUIRE(r.points);
  CHECK(r.points->size() == 2);
  CHECK(r.dropped_non_finite == 1);
  CHECK((*r.points)[1] == Eigen::Vector3f(-1.f, 0.5f, 2.f));
}

TEST_CASE("a cloud with padding and extra fields decodes (point_step 16, intensity)") {
  const drone::PointFieldView fields[] = {{"x", 0, drone::kFloat32, 1}, {"y", 4, drone::kFloat32, 1},
                                          {"z", 8, drone::kFloat32, 1}, {"intensity", 12, drone::kFloat32, 1}};
  std::vector<std::uint8_t> data(2 * 16, 0);
  const float p[3] = {0.5f, -0.5f, 1.f};
  std::memcpy(data.data() + 16, p, sizeof p);
  drone::PointCloudView v;
  v.width = 2;
  v.fields = fields;
  v.point_step = 16;
  v.row_step = 32;
  v.data = data;
  const auto r = drone::decode_cloud(v, {});
  REQUIRE(r.points);
  CHECK((*r.points)[1] == Eigen::Vector3f(0.5f, -0.5f, 1.f));
}

TEST_CASE("a cloud of zero width in 2^32 - 1 rows is empty, without walking its rows (found by the DDS fuzzer)") {
  const auto fields = drone::xyz_fields();
  const std::vector<std::uint8_t> no_data;
  auto v = xyz_view(no_data, 0, fields);
  v.height = 0xFFFFFFFFu;
  const auto r = drone::decode_cloud(v, {});
  REQUIRE(r.points);
  CHECK(r.points->empty());
  CHECK(r.dropped_non_finite == 0);
}

TEST_CASE("malformed clouds are refused: sizes, layout, endianness, too many points") {
  std::vector<Eigen::Vector3f> pts(10, Eigen::Vector3f::Ones());
  auto data = drone::encode_cloud_data(pts);
  const auto fields = drone::xyz_fields();

  SUBCASE("data shorter than row_step x height") {
    data.pop_back();
    CHECK(drone::decode_cloud(xyz_view(data, 10, fields), {}).refusal == Refusal::kSizeMismatch);
  }
  SUBCASE("width claims more points than the data holds") {
    auto v = xyz_view(data, 10, fields);
    v.width = 11;
    CHECK(drone::decode_cloud(v, {}).refusal == Refusal::kSizeMismatch);
  }
  SUBCASE("a huge height that would overflow 32 bits") {
    auto v = xyz_view(data, 10, fields);
    v.height = 0xFFFFFFFFu;
    drone::LinkLimits big;
    big.max_cloud_points = std::numeric_limits<std::size_t>::max();
    CHECK(drone::decode_cloud(v, big).refusal == Refusal::kSizeMismatch);
  }
  SUBCASE("a field beyond point_step") {
    const drone::PointFieldView bad[] = {{"x", 0, drone::kFloat32, 1}, {"y", 4, drone::kFloat32, 1}, {"z", 10, drone::kFloat32, 1}};
    CHECK(drone::decode_cloud(xyz_view(data, 10, bad), {}).refusal == Refusal::kBadLayout);
  }
  SUBCASE("float64 fields") {
    const drone::PointFieldView bad[] = {{"x", 0, 8, 1}, {"y", 4, drone::kFloat32, 1}, {"z", 8, drone::kFloat32, 1}};
    CHECK(drone::decode_cloud(xyz_view(data, 10, bad), {}).refusal == Refusal::kBadLayout);
  }
  SUBCASE("no z") {
    CHECK(drone::decode_cloud(xyz_view(data, 10, std::span(fields).first(2)), {}).refusal == Refusal::kBadLayout);
  }
  SUBCASE("big-endian") {
    auto v = xyz_view(data, 10, fields);
    v.is_bigendian = true;
    CHECK(drone::decode_cloud(v, {}).refusal == Refusal::kBadLayout);
  }
  SUBCASE("more points than configured") {
    drone::LinkLimits small;
    small.max_cloud_points = 9;
    CHECK(drone::decode_cloud(xyz_view(data, 10, fields), small).refusal == Refusal::kTooManyPoints);
  }
}

TEST_CASE("a command takes the first point's transform, velocity and acceleration, and empty or NaN is refused") {
  drone::CommandView c;
  c.points = 1;
  c.transforms = 1;
  c.position = {1, 2, 3};
  c.velocity = Eigen::Vector3d(0.1, 0, 0);
  const auto r = drone::decode_command(c, {});
  REQUIRE(r.command);
  CHECK(r.command->p == Eigen::Vector3d(1, 2, 3));
  CHECK(r.command->v == Eigen::Vector3d(0.1, 0, 0));
  CHECK(r.command->a == Eigen::Vector3d::Zero());
  c.velocity->y() = kNan;
  CHECK(drone::decode_command(c, {}).refusal == Refusal::kNonFinite);
  c.transforms = 0;
  CHECK(drone::decode_command(c, {}).refusal == Refusal::kEmptyCommand);
}

TEST_CASE("a command's heading round-trips through the rotation of its transform, the short way round") {
  for (const double yaw : {0.0, 0.5, -1.2, 3.0, -3.1, M_PI}) {
    const Eigen::Vector4d q = drone::yaw_quaternion(yaw);
    CHECK(q.norm() == doctest::Approx(1.0));
    CHECK(q.x() == 0.0);
    CHECK(q.y() == 0.0);
    drone::CommandView c;
    c.points = 1;
    c.transforms = 1;
    c.rotation_xyzw = q;
    const auto r = drone::decode_command(c, {});
    REQUIRE(r.command);
    REQUIRE(r.command->yaw_rad);
    CHECK(std::remainder(*r.command->yaw_rad - yaw, 2.0 * M_PI) == doctest::Approx(0.0).epsilon(1e-12));
  }
  // Eigen's rotation agrees: the body x axis points along the heading.
  const Eigen::Vector4d q = drone::yaw_quaternion(0.7);
  const Eigen::Vector3d x = Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()) * Eigen::Vector3d::UnitX();
  CHECK(std::atan2(x.y(), x.x()) == doctest::Approx(0.7));
  // The heading of a tilted body is the horizontal direction of its x axis.
  const Eigen::Quaterniond tilted = Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitY());
  CHECK(drone::yaw_of({tilted.x(), tilted.y(), tilted.z(), tilted.w()}) == doctest::Approx(0.4));
}

TEST_CASE("a command whose rotation is not a unit quaternion or is NaN is refused") {
  drone::CommandView c;
  c.points = 1;
  c.transforms = 1;
  c.rotation_xyzw = {0.0, 0.0, 0.0, 0.0};
  CHECK(drone::decode_command(c, {}).refusal == Refusal::kBadQuaternion);
  c.rotation_xyzw = {0.0, 0.0, kNan, 1.0};
  CHECK(drone::decode_command(c, {}).refusal == Refusal::kNonFinite);
}

TEST_CASE("the heading rule: toward the commanded motion, held when nearly still, the team law's yaw first") {
  drone::HeadingRule rule(0.1);
  sim::DroneCommand c;
  GIVEN("a drone at heading 1.0 rad that has not been commanded to move") {
    rule.on_odometry(1.0);
    CHECK(rule.heading(c) == doctest::Approx(1.0));
    WHEN("a command moves it along -y") {
      c.v = {0.0, -0.5, 0.2};
      CHECK(rule.heading(c) == doctest::Approx(-M_PI / 2));
      THEN("a nearly still command holds that heading, and odometry no longer moves it") {
        c.v = {0.05, 0.05, 0.0};
        rule.on_odometry(2.0);
        CHECK(rule.heading(c) == doctest::Approx(-M_PI / 2));
      }
      THEN("a climb alone does not turn it") {
        c.v = {0.0, 0.0, 1.0};
        CHECK(rule.heading(c) == doctest::Approx(-M_PI / 2));
      }
      THEN("a yaw given by the team law wins over the motion and is held after") {
        c.yaw_rad = 0.3;
        CHECK(rule.heading(c) == doctest::Approx(0.3));
        c.yaw_rad.reset();
        c.v = Eigen::Vector3d::Zero();
        CHECK(rule.heading(c) == doctest::Approx(0.3));
      }
    }
  }
}

TEST_CASE("a remote stamp moves onto the steady clock by its age") {
  CHECK(drone::to_steady_clock(99.9, 100.0, 5.0) == doctest::Approx(4.9));
  CHECK(drone::to_steady_clock(100.5, 100.0, 5.0) == doctest::Approx(5.0));  // a clock ahead: age 0
}

TEST_CASE("the inbox: joins, pairs clouds with the nearest pose, is lost after silence and rejoins") {
  drone::LinkLimits limits;
  limits.lost_after_s = 0.5;
  drone::DroneInbox inbox(limits);
  const auto fields = drone::xyz_fields();
  const std::vector<Eigen::Vector3f> pts{{1.f, 0.f, 0.f}};
  const auto data = drone::encode_cloud_data(pts);

  GIVEN("no odometry yet") {
    CHECK_FALSE(inbox.on_cloud(xyz_view(data, 1, fields), 10.0));
    CHECK(inbox.counters().refused[static_cast<std::size_t>(Refusal::kNoPose)] == 1);
    CHECK(inbox.check(100.0) == drone::Presence::kUnchanged);  // never seen: not lost
  }
  WHEN("odometry arrives at two poses") {
    sim::DroneState a, b;
    a.p = {0, 0, 1};
    b.p = {1, 0, 1};
    const auto first = inbox.on_odometry(drone::encode_odometry(a, 10.00), 1.00, 10.00);
    REQUIRE(first);
    CHECK(first->presence == drone::Presence::kJoined);
    REQUIRE(inbox.on_odometry(drone::encode_odometry(b, 10.02), 1.02, 10.02));
    THEN("a cloud stamped 10.015 takes the second pose") {
      const auto c = inbox.on_cloud(xyz_view(data, 1, fields), 10.015);
      REQUIRE(c);
      CHECK(c->pose.translation().x() == doctest::Approx(1.0));
    }
    THEN("a cloud far from any pose is refused") {
      CHECK_FALSE(inbox.on_cloud(xyz_view(data, 1, fields), 12.0));
    }
    THEN("silence longer than lost_after_s loses it once; the next odometry rejoins it") {
      CHECK(inbox.check(1.4) == drone::Presence::kUnchanged);
      CHECK(inbox.check(1.53) == drone::Presence::kLost);
      CHECK(inbox.check(1.6) == drone::Presence::kUnchanged);
      CHECK(inbox.lost());
      const auto back = inbox.on_odometry(drone::encode_odometry(a, 20.0), 3.0, 20.0);
      REQUIRE(back);
      CHECK(back->presence == drone::Presence::kRejoined);
      CHECK_FALSE(inbox.lost());
    }
    THEN("bad odometry is counted and does not keep the drone alive") {
      auto bad = drone::encode_odometry(a, 10.1);
      bad.linear_body.x() = kNan;
      CHECK_FALSE(inbox.on_odometry(bad, 1.3, 10.1));
      CHECK(inbox.counters().refused_total() == 1);
      CHECK(inbox.check(1.6) == drone::Presence::kLost);
    }
  }
}

TEST_CASE("the failsafe hovers before the first command and where it was when commands stop") {
  drone::CommandFailsafe fs(0.5);
  sim::DroneState s;
  s.p = {1, 1, 1};
  CHECK(fs.active(0.0, s).p == s.p);
  CHECK(fs.engaged());
  const sim::DroneCommand go{{5, 0, 1}, {1, 0, 0}, {0, 0, 0}, std::nullopt};
  fs.on_command(go, 1.0);
  CHECK(fs.active(1.2, s).p == go.p);
  CHECK_FALSE(fs.engaged());
  s.p = {2, 0, 1};
  const auto hover = fs.active(1.6, s);
  CHECK(fs.engaged());
  CHECK(hover.p == Eigen::Vector3d(2, 0, 1));
  CHECK(hover.v == Eigen::Vector3d::Zero());
  s.p = {2.1, 0, 1};
  CHECK(hover.yaw_rad == s.yaw_rad);  // the heading is held too
  CHECK(fs.active(1.8, s).p == Eigen::Vector3d(2, 0, 1));  // latched, does not creep
  CHECK(fs.engagements() == 1);
  fs.on_command(go, 2.0);
  CHECK(fs.active(2.0, s).p == go.p);
}
