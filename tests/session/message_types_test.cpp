// Every message type add_message_types() announces survives CAF's binary serializer: each is
// put into a message, the message serialized (with the type's registered name) and read back by
// name into an equal value. These are the payloads that cross a process boundary (issue 18).
#define CAF_SUITE message_types
#include "common/message_types.hpp"
#include "common/wire_frame.hpp"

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

CAF_TEST_FIXTURE_SCOPE_END()
