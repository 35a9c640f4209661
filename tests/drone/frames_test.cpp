// The link's frames: clouds moved from a camera's optical frame into the body, refusals of
// unknown frames, and PX4's NED/FRD against the map's ENU/FLU with known poses, both ways.
#include "drone/core/drone_inbox.hpp"
#include "drone/core/frames.hpp"
#include "drone/core/px4_frames.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <limits>

using namespace flockxr;
using drone::Refusal;

namespace {

/// A forward-looking camera's optical frame (x right, y down, z forward) 0.1 m ahead of and
/// 0.05 m above the body's origin: the rotation of rpy_deg [-90, 0, -90].
Eigen::Isometry3f optical_to_body() {
  Eigen::Isometry3f t = Eigen::Isometry3f::Identity();
  t.translate(Eigen::Vector3f(0.1f, 0.0f, 0.05f));
  t.rotate(Eigen::AngleAxisf(-M_PI / 2, Eigen::Vector3f::UnitZ()) * Eigen::AngleAxisf(-M_PI / 2, Eigen::Vector3f::UnitX()));
  return t;
}

drone::FrameRules rules() {
  drone::FrameRules r;
  r.odom_frame = "map";
  r.odom_child_frame = "base_link";
  r.body_frame = "base_link";
  r.cloud_frames.push_back({"camera_depth_optical_frame", optical_to_body()});
  return r;
}

bool near(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double tol = 1e-9) { return (a - b).norm() < tol; }

}  // namespace

TEST_CASE("a point in a camera's optical frame lands where the body sees it") {
  const Eigen::Isometry3f t = optical_to_body();
  // 2 m straight ahead of the camera (optical +z) is 2.1 m ahead of the body, 0.05 m up.
  CHECK(((t * Eigen::Vector3f(0, 0, 2)) - Eigen::Vector3f(2.1f, 0.0f, 0.05f)).norm() < 1e-6f);
  // The camera's right (+x) is the body's -y; its down (+y) is the body's -z.
  CHECK(((t * Eigen::Vector3f(1, 0, 2)) - Eigen::Vector3f(2.1f, -1.0f, 0.05f)).norm() < 1e-6f);
  CHECK(((t * Eigen::Vector3f(0, 1, 2)) - Eigen::Vector3f(2.1f, 0.0f, -0.95f)).norm() < 1e-6f);
}

TEST_CASE("the inbox moves a cloud from its frame into the body and refuses an unknown frame") {
  drone::LinkLimits limits;
  drone::DroneInbox inbox(limits, rules());
  auto odom = drone::encode_odometry({}, 10.0);
  odom.frame_id = "map";
  odom.child_frame_id = "base_link";
  REQUIRE(inbox.on_odometry(odom, 1.0, 10.0));
  const std::vector<Eigen::Vector3f> pts{{0.f, 0.f, 2.f}};
  const auto data = drone::encode_cloud_data(pts);
  const auto fields = drone::xyz_fields();
  drone::PointCloudView v;
  v.width = 1;
  v.fields = fields;
  v.point_step = drone::kXyzPointStep;
  v.row_step = drone::kXyzPointStep;
  v.data = data;
  GIVEN("a cloud in the optical frame") {
    const auto c = inbox.on_cloud(v, 10.0, "camera_depth_optical_frame");
    REQUIRE(c);
    CHECK((c->points[0] - Eigen::Vector3f(2.1f, 0.f, 0.05f)).norm() < 1e-6f);
  }
  GIVEN("a cloud in the body frame") {
    const auto c = inbox.on_cloud(v, 10.0, "base_link");
    REQUIRE(c);
    CHECK(c->points[0] == Eigen::Vector3f(0.f, 0.f, 2.f));
  }
  GIVEN("a cloud in a frame the scenario does not list") {
    CHECK_FALSE(inbox.on_cloud(v, 10.0, "camera_color_optical_frame"));
    CHECK_FALSE(inbox.on_cloud(v, 10.0, ""));
    CHECK(inbox.counters().refused[static_cast<std::size_t>(Refusal::kUnknownFrame)] == 2);
    CHECK(inbox.last_refusal() == Refusal::kUnknownFrame);
    CHECK(std::string(drone::to_string(Refusal::kUnknownFrame)) == "unknown_frame");
  }
  GIVEN("odometry in another frame or of another body") {
    auto bad = odom;
    bad.frame_id = "odom";
    CHECK_FALSE(inbox.on_odometry(bad, 1.1, 10.1));
    bad = odom;
    bad.child_frame_id = "drone1/base_link";
    CHECK_FALSE(inbox.on_odometry(bad, 1.1, 10.1));
    CHECK(inbox.counters().refused[static_cast<std::size_t>(Refusal::kUnknownFrame)] == 2);
  }
}

TEST_CASE("PX4's NED and the map's ENU swap x and y and flip z, both ways") {
  const Eigen::Vector3d ned(1.0, 2.0, -3.0);  // 1 m north, 2 m east, 3 m up
  CHECK(near(drone::px4::ned_to_enu(ned), Eigen::Vector3d(2.0, 1.0, 3.0)));
  CHECK(near(drone::px4::enu_to_ned(drone::px4::ned_to_enu(ned)), ned));
  // Headings: north is ENU's +90 deg, east is NED's +90 deg.
  CHECK(drone::px4::ned_yaw_to_enu(0.0) == doctest::Approx(M_PI / 2));
  CHECK(drone::px4::ned_yaw_to_enu(M_PI / 2) == doctest::Approx(0.0));
  CHECK(drone::px4::enu_yaw_to_ned(M_PI) == doctest::Approx(-M_PI / 2));  // west
  CHECK(drone::px4::enu_yaw_to_ned(drone::px4::ned_yaw_to_enu(2.5)) == doctest::Approx(2.5));
}

TEST_CASE("a PX4 pose with known heading converts to the map's pose, and back") {
  // A level drone facing east (NED yaw +90 deg) at 1 m north, 2 m east, 3 m up, flying north at 1 m/s.
  drone::px4::OdometryView px4;
  px4.pose_frame = drone::px4::kPoseFrameNed;
  px4.position = {1.0, 2.0, -3.0};
  const Eigen::Quaterniond q_ned_frd(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()));
  px4.q_wxyz = {q_ned_frd.w(), q_ned_frd.x(), q_ned_frd.y(), q_ned_frd.z()};
  px4.velocity_frame = drone::px4::kVelocityFrameNed;
  px4.velocity = {1.0, 0.0, 0.0};
  const auto r = drone::px4::to_enu(px4, 7.0);
  REQUIRE(r.odometry);
  const auto decoded = drone::decode_odometry(*r.odometry, {});
  REQUIRE(decoded.state);
  CHECK(near(decoded.state->p, Eigen::Vector3d(2.0, 1.0, 3.0)));
  CHECK(decoded.state->yaw_rad == doctest::Approx(0.0).epsilon(1e-12));  // east is ENU's yaw 0
  CHECK(near(decoded.state->v, Eigen::Vector3d(0.0, 1.0, 0.0)));        // north is ENU's +y
  // In the body (facing east, flying north): the motion is to the left, FLU +y.
  CHECK(near(r.odometry->linear_body, Eigen::Vector3d(0.0, 1.0, 0.0)));
  // The FLU body's up is the map's up.
  const Eigen::Vector4d& q = r.odometry->orientation_xyzw;
  CHECK(near(Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()) * Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitZ()));

  WHEN("the map's state goes back to PX4") {
    const auto back = drone::px4::from_state(*decoded.state);
    CHECK(back.pose_frame == drone::px4::kPoseFrameNed);
    CHECK(near(back.position, px4.position));
    CHECK(near(back.velocity, px4.velocity));
    // The same rotation (q or -q).
    CHECK(std::abs(Eigen::Vector4d(back.q_wxyz).dot(px4.q_wxyz)) == doctest::Approx(1.0));
  }
}

TEST_CASE("a pitched PX4 body keeps its tilt through the conversion") {
  // Nose 10 deg up in NED/FRD (pitch +10 deg about FRD's y, the right wing) while facing north.
  drone::px4::OdometryView px4;
  px4.pose_frame = drone::px4::kPoseFrameNed;
  px4.velocity_frame = drone::px4::kVelocityFrameBodyFrd;
  const Eigen::Quaterniond q(Eigen::AngleAxisd(10.0 * M_PI / 180.0, Eigen::Vector3d::UnitY()));
  px4.q_wxyz = {q.w(), q.x(), q.y(), q.z()};
  px4.velocity = {1.0, 0.5, 0.0};  // forward and to the right, in the FRD body
  const auto r = drone::px4::to_enu(px4, 1.0);
  REQUIRE(r.odometry);
  const Eigen::Vector4d& o = r.odometry->orientation_xyzw;
  const Eigen::Vector3d nose = Eigen::Quaterniond(o.w(), o.x(), o.y(), o.z()) * Eigen::Vector3d::UnitX();
  CHECK(near(nose, Eigen::Vector3d(0.0, std::cos(10.0 * M_PI / 180.0), std::sin(10.0 * M_PI / 180.0))));  // north and up
  CHECK(near(r.odometry->linear_body, Eigen::Vector3d(1.0, -0.5, 0.0)));  // right is FLU -y
}

TEST_CASE("PX4 odometry in an unknown frame or with NaN is refused with its reason") {
  drone::px4::OdometryView px4;
  px4.pose_frame = 0;  // POSE_FRAME_UNKNOWN
  px4.velocity_frame = drone::px4::kVelocityFrameNed;
  CHECK(drone::px4::to_enu(px4, 1.0).refusal == Refusal::kUnknownFrame);
  px4.pose_frame = drone::px4::kPoseFrameFrd;  // a world FRD frame is taken as NED
  CHECK(drone::px4::to_enu(px4, 1.0).odometry);
  px4.velocity_frame = 9;
  CHECK(drone::px4::to_enu(px4, 1.0).refusal == Refusal::kUnknownFrame);
  px4.velocity_frame = drone::px4::kVelocityFrameNed;
  px4.q_wxyz[0] = std::numeric_limits<double>::quiet_NaN();  // PX4's "invalid"
  CHECK(drone::px4::to_enu(px4, 1.0).refusal == Refusal::kNonFinite);
  px4.q_wxyz.setZero();
  CHECK(drone::px4::to_enu(px4, 1.0).refusal == Refusal::kBadQuaternion);
}

TEST_CASE("a command becomes PX4's NED set-point with the heading, and back") {
  const sim::DroneCommand c{{2.0, 1.0, 3.0}, {0.0, 1.0, 0.5}, {0.1, 0.0, 0.0}, M_PI / 2};  // facing north
  const auto sp = drone::px4::to_setpoint(c);
  CHECK(near(sp.position, Eigen::Vector3d(1.0, 2.0, -3.0)));
  CHECK(near(sp.velocity, Eigen::Vector3d(1.0, 0.0, -0.5)));
  CHECK(near(sp.acceleration, Eigen::Vector3d(0.0, 0.1, 0.0)));
  CHECK(sp.yaw_rad == doctest::Approx(0.0));  // north is PX4's yaw 0
  const auto back = drone::px4::from_setpoint(sp, {});
  REQUIRE(back.command);
  CHECK(near(back.command->p, c.p));
  CHECK(near(back.command->v, c.v));
  CHECK(*back.command->yaw_rad == doctest::Approx(M_PI / 2));
  auto bad = sp;
  bad.position.x() = std::numeric_limits<double>::quiet_NaN();
  CHECK(drone::px4::from_setpoint(bad, {}).refusal == Refusal::kNonFinite);
  CHECK(std::isnan(drone::px4::to_setpoint(sim::DroneCommand{}).yaw_rad));  // no heading given: PX4 holds its own
}
