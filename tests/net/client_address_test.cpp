#include "net/client_address.hpp"

#include <doctest/doctest.h>

using namespace flockxr::server;

namespace {

TrustedProxies trusted(const std::vector<std::string>& entries) {
  auto parsed = TrustedProxies::parse(entries);
  REQUIRE(parsed.ok());
  return *parsed;
}

ForwardingHeaders xff(std::string_view value) { return {std::nullopt, value}; }
ForwardingHeaders forwarded(std::string_view value) { return {value, std::nullopt}; }

}  // namespace

TEST_CASE("an untrusted peer is the client whatever it sends") {
  const auto proxies = trusted({"10.0.0.7"});
  CHECK(client_address("192.0.2.9", xff("203.0.113.5"), proxies) == "192.0.2.9");
  CHECK(client_address("192.0.2.9", forwarded("for=203.0.113.5"), proxies) == "192.0.2.9");
  CHECK(client_address("192.0.2.9", xff("203.0.113.5"), TrustedProxies{}) == "192.0.2.9");
}

TEST_CASE("behind a trusted proxy the nearest untrusted hop is the client") {
  const auto proxies = trusted({"10.0.0.0/8"});
  CHECK(client_address("10.0.0.7", xff("203.0.113.5"), proxies) == "203.0.113.5");
  // A client that forges a first hop is still found: the proxy appended what it saw.
  CHECK(client_address("10.0.0.7", xff("1.2.3.4, 203.0.113.5"), proxies) == "203.0.113.5");
  // Two proxies of ours in a row.
  CHECK(client_address("10.0.0.7", xff("203.0.113.5, 10.1.2.3"), proxies) == "203.0.113.5");
  // Only proxies: the farthest one believed.
  CHECK(client_address("10.0.0.7", xff("10.9.9.9, 10.1.2.3"), proxies) == "10.9.9.9");
  // No header: the proxy itself.
  CHECK(client_address("10.0.0.7", {}, proxies) == "10.0.0.7");
}

TEST_CASE("the Forwarded header wins and its for= values are unquoted and stripped of ports") {
  const auto proxies = trusted({"127.0.0.1", "::1"});
  CHECK(client_address("127.0.0.1", forwarded("for=192.0.2.60;proto=https;by=203.0.113.43"), proxies) == "192.0.2.60");
  CHECK(client_address("127.0.0.1", forwarded(R"(for="[2001:DB8:cafe::17]:4711")"), proxies) == "2001:db8:cafe::17");
  CHECK(client_address("::1", forwarded(R"(For="192.0.2.43:47011", for=127.0.0.1)"), proxies) == "192.0.2.43");
  const ForwardingHeaders both{std::string_view("for=198.51.100.1"), std::string_view("203.0.113.5")};
  CHECK(client_address("127.0.0.1", both, proxies) == "198.51.100.1");
}

TEST_CASE("an unknown, obfuscated or malformed hop ends the walk at the last hop believed") {
  const auto proxies = trusted({"10.0.0.0/8"});
  CHECK(client_address("10.0.0.7", forwarded("for=unknown"), proxies) == "10.0.0.7");
  CHECK(client_address("10.0.0.7", forwarded("for=_hidden, for=10.0.0.8"), proxies) == "10.0.0.8");
  CHECK(client_address("10.0.0.7", xff("not an address"), proxies) == "10.0.0.7");
  CHECK(client_address("10.0.0.7", xff(""), proxies) == "10.0.0.7");
  CHECK(client_address("10.0.0.7", forwarded("proto=https"), proxies) == "10.0.0.7");
}

TEST_CASE("trusted proxies are addresses or CIDR networks and a bad entry is named") {
  const auto proxies = trusted({"192.168.1.0/24", "fd00::/8", "203.0.113.9"});
  CHECK(proxies.trusts("192.168.1.200"));
  CHECK_FALSE(proxies.trusts("192.168.2.1"));
  CHECK(proxies.trusts("fd12:3456::1"));
  CHECK_FALSE(proxies.trusts("fe80::1"));
  CHECK(proxies.trusts("203.0.113.9"));
  CHECK_FALSE(proxies.trusts("203.0.113.10"));
  CHECK_FALSE(proxies.trusts("garbage"));
  CHECK(trusted({"0.0.0.0/0"}).trusts("8.8.8.8"));
  for (const std::string bad : {"proxy.local", "10.0.0.0/33", "10.0.0.0/", "10.0.0.0/x", "::/129"}) {
    const auto parsed = TrustedProxies::parse({bad});
    REQUIRE_FALSE(parsed.ok());
    CHECK(parsed.error().reason.find("'" + bad + "'") != std::string::npos);
  }
}
