// Every message type add_message_types() announces survives CAF's binary serializer: each is
// put into a message, the message serialized (with the type's registered name) and read back by
// name into an equal value. These are the payloads that cross a process boundary (issue 18):
// a member's hello and commands, the frames to members, the handles in a join; and the join
// refusal error with its renderer.
#define CAF_SUITE message_types
#include "common/message_types.hpp"
#include "common/wire_frame.hpp"
#include "session/session_interface.hpp"

#include <caf/binary_deserializer.hpp>
#include <caf/binary_serializer.hpp>
#include <caf/test/unit_test.hpp>
#define FAIL(msg) CAF_FAIL(msg)
#include <caf/test/dsl.hpp>

#include <cstdint>
#include <memory>
#include <vector>

using namespace flockxr;
using namespace flockxr::actors;

namespace {

struct fixture : test_coordinator_fixture<ActorSystemConfig> {
  /// `x` in a message, through the binary serializer and back.
  template <class T>
  T round_trip(const T& x) {
    auto msg = caf::make_message(x);
    std::vector<char> buf;
    caf::binary_serializer sink{sys, buf};
    if (auto err = sink(msg)) CAF_FAIL("cannot serialize: " << sys.render(err));
    caf::message back;
    caf::binary_deserializer source{sys, buf};
    if (auto err = source(back)) CAF_FAIL("cannot deserialize: " << sys.render(err));
    CAF_REQUIRE(back.match_elements<T>());
    return back.get_as<T>(0);
  }
};

}  // namespace

CAF_TEST_FIXTURE_SCOPE(message_type_tests, fixture)

CAF_TEST(a wire frame round-trips with its bytes and an empty one stays empty) {
  const WireFrame frame{std::make_shared<const std::vector<std::uint8_t>>(std::vector<std::uint8_t>{1, 2, 0, 255, 7})};
  const auto back = round_trip(frame);
  CAF_CHECK(back == frame);
  CAF_CHECK(back.bytes != frame.bytes);  // a new buffer on the receiving side
  CAF_CHECK(round_trip(WireFrame{}) == WireFrame{});
  CAF_CHECK(!(round_trip(WireFrame{}) == frame));
}

CAF_TEST(a hello round-trips with every field) {
  protocol::Hello hello;
  hello.protocol_version = 7;
  hello.session = "lab";
  hello.role = session::Role::kAdmin;
  hello.token = "s3cret";
  hello.name = "ada";
  CAF_CHECK(round_trip(hello) == hello);
}

CAF_TEST(take_control user_target and final_goal round-trip with their epochs and coordinates) {
  const protocol::TakeControl control{protocol::ControlAction::kGrantTakeover, 42, 9};
  CAF_CHECK(round_trip(control) == control);
  const protocol::UserTarget target{3, Eigen::Vector3d(1.5, -2.25, 0.125), Eigen::Vector3d(0.1, 0.2, -0.3)};
  CAF_CHECK(round_trip(target) == target);
  const protocol::FinalGoal goal{4, Eigen::Vector3d(5.5, -0.1, 1.0)};
  CAF_CHECK(round_trip(goal) == goal);
}

CAF_TEST(a member pose round-trips with its head and marker present or absent) {
  protocol::MemberPose pose;
  CAF_CHECK(round_trip(pose) == pose);
  pose.head = protocol::HeadPose{Eigen::Vector3d(0, 1.6, 0), Eigen::Vector4d(0, 0.7071, 0, 0.7071)};
  CAF_CHECK(round_trip(pose) == pose);
  pose.marker = Eigen::Vector3d(1, 2, 3);
  CAF_CHECK(round_trip(pose) == pose);
  pose.head.reset();
  const auto back = round_trip(pose);
  CAF_CHECK(back == pose);
  CAF_CHECK(!back.head.has_value());
}

CAF_TEST(drone_action and replay_control round-trip) {
  const protocol::DroneAction action{"drone2", protocol::DroneActionKind::kOffboard};
  CAF_CHECK(round_trip(action) == action);
  const protocol::ReplayControl replay{protocol::ReplayAction::kSeek, 12.5, 2.0};
  CAF_CHECK(round_trip(replay) == replay);
}

CAF_TEST(a member handle round-trips to the same actor) {
  member_actor member = sys.spawn([]() -> member_actor::behavior_type { return {[](deliver_atom, const WireFrame&) {}}; });
  CAF_CHECK(round_trip(member) == member);
  anon_send_exit(member, caf::exit_reason::user_shutdown);
  sched.run();
}

CAF_TEST(a join refusal keeps its code and reason and renders with both) {
  const auto refused = join_refused(make_error(join_refusal::unauthorized, "the token is wrong"));
  CAF_REQUIRE(refused.has_value());
  CAF_CHECK_EQUAL(static_cast<int>(refused->refusal), static_cast<int>(join_refusal::unauthorized));
  CAF_CHECK_EQUAL(refused->reason, "the token is wrong");
  CAF_CHECK_EQUAL(error_code_of(join_refusal::version_mismatch), protocol::ErrorCode::kVersionMismatch);
  CAF_CHECK_EQUAL(sys.render(make_error(join_refusal::unauthorized, "the token is wrong")),
                  "join refused: unauthorized (the token is wrong)");
  CAF_CHECK(!join_refused(caf::make_error(caf::sec::request_timeout)).has_value());
}

CAF_TEST_FIXTURE_SCOPE_END()
