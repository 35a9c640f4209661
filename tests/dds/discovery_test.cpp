// Discovery beyond CYCLONEDDS_URI's configuration: the fragment the server adds for multicast
// discovery and peers, and that Cyclone accepts it after the loopback configuration (the
// test's CYCLONEDDS_URI), on a domain of its own.
#include "dds/participant.hpp"

#include <doctest/doctest.h>

#include <string>

using namespace flockxr;

TEST_CASE("the default adds nothing to CYCLONEDDS_URI's configuration") {
  CHECK(dds::discovery_config({}).empty());
}

TEST_CASE("multicast discovery and peers become a Cyclone fragment that a participant accepts") {
  const dds::Discovery d{true, {"10.0.0.21", "drone1.lab"}};
  const std::string xml = dds::discovery_config(d);
  CHECK(xml.find("<AllowMulticast>spdp</AllowMulticast>") != std::string::npos);
  CHECK(xml.find("<Peer Address=\"10.0.0.21\"/><Peer Address=\"drone1.lab\"/>") != std::string::npos);
  // Loopback stays loopback: CYCLONEDDS_URI's interface comes first and is kept (lo cannot
  // multicast, so Cyclone turns multicast off again there).
  const auto p = dds::make_participant(63, dds::Discovery{true, {"127.0.0.1"}});
  CHECK_MESSAGE(p.ok(), (p.ok() ? std::string() : p.error().reason));
}
