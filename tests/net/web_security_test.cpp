#include "net/connection_limits.hpp"
#include "net/log.hpp"
#include "net/web_security.hpp"

#include <doctest/doctest.h>

using namespace flockxr::server;

TEST_CASE("the Origin check accepts no origin, its own, localhost and the allowlist, and nothing else") {
  const std::vector<std::string> none, lab = {"https://Lab.Example.org:8443/"};
  CHECK_FALSE(refuse_origin(std::nullopt, "x:1", none));
  CHECK_FALSE(refuse_origin("http://flock.example:8080", "flock.example:8080", none));
  CHECK_FALSE(refuse_origin("https://FLOCK.example:8443", "flock.example:8443", none));
  CHECK_FALSE(refuse_origin("https://flock.example", "flock.example:443", none));
  CHECK_FALSE(refuse_origin("http://localhost:5173", "flock.example:8080", none));
  CHECK_FALSE(refuse_origin("http://127.0.0.1:9", "flock.example:8080", none));
  CHECK_FALSE(refuse_origin("http://[::1]:9", "flock.example:8080", none));
  CHECK_FALSE(refuse_origin("https://lab.example.org:8443", "flock.example:8080", lab));
  const auto evil = refuse_origin("https://evil.example", "flock.example:8080", lab);
  REQUIRE(evil);
  CHECK(*evil == "the origin 'https://evil.example' may not open /ws: neither this server (Host 'flock.example:8080') "
                 "nor in web.allowed_origins");
  CHECK(refuse_origin("https://flock.example:9999", "flock.example:8080", none));
  CHECK(refuse_origin("https://lab.example.org", "flock.example:8080", lab));  // another port
  CHECK(refuse_origin("null", "flock.example:8080", none));
  CHECK(refuse_origin("", "flock.example:8080", none));
  CHECK(refuse_origin("file://", "flock.example:8080", none));
  CHECK(refuse_origin("http://localhost.evil.example", "flock.example:8080", none));
  CHECK(refuse_origin("http://user@localhost", "flock.example:8080", none));
  CHECK(refuse_origin("http://flock.example:8080", "", none));
}

TEST_CASE("the security headers forbid sniffing and framing and allow WebSockets anywhere") {
  std::map<std::string, std::string> h;
  for (const auto& [name, value] : security_headers()) h[std::string(name)] = value;
  CHECK(h["X-Content-Type-Options"] == "nosniff");
  CHECK(h["X-Frame-Options"] == "DENY");
  CHECK(h["Content-Security-Policy"].find("frame-ancestors 'none'") != std::string::npos);
  CHECK(h["Content-Security-Policy"].find("connect-src 'self' ws: wss:") != std::string::npos);
  CHECK(h["Content-Security-Policy"].find("script-src 'self';") != std::string::npos);
}

TEST_CASE("connection caps count in all and per address and free places on release") {
  ConnectionLimits limits(3, 2);
  CHECK_FALSE(limits.admit("10.0.0.1"));
  CHECK_FALSE(limits.admit("10.0.0.1"));
  const auto third = limits.admit("10.0.0.1");
  REQUIRE(third);
  CHECK(*third == "the address 10.0.0.1 has its maximum of 2 connections; close one first");
  CHECK_FALSE(limits.admit("10.0.0.2"));
  const auto full = limits.admit("10.0.0.3");
  REQUIRE(full);
  CHECK(*full == "the server has its maximum of 3 connections; try again later");
  CHECK(limits.total() == 3);
  CHECK(limits.from("10.0.0.3") == 0);
  limits.release("10.0.0.1");
  CHECK(limits.from("10.0.0.1") == 1);
  CHECK_FALSE(limits.admit("10.0.0.3"));
  limits.release("10.0.0.9");  // never admitted: nothing changes
  CHECK(limits.total() == 3);
  ConnectionLimits open(0, 0);
  for (int i = 0; i < 1000; ++i) CHECK_FALSE(open.admit("10.0.0.1"));
}

TEST_CASE("log levels parse by name and the line budget refuses a flood and counts it") {
  CHECK(parse_log_level("debug") == LogLevel::kDebug);
  CHECK(parse_log_level("warn") == LogLevel::kWarn);
  CHECK_FALSE(parse_log_level("verbose"));
  set_log_level(LogLevel::kWarn);
  CHECK(log_enabled(LogLevel::kError));
  CHECK_FALSE(log_enabled(LogLevel::kInfo));
  set_log_level(LogLevel::kInfo);

  LineBudget budget(2.0, 3.0);  // 2 lines/s, bursts of 3
  int written = 0;
  for (int i = 0; i < 10; ++i) written += budget.take(100.0);
  CHECK(written == 3);
  CHECK(budget.take_suppressed() == 7);
  CHECK(budget.take_suppressed() == 0);
  CHECK_FALSE(budget.take(100.4));  // 0.8 of a line earned
  CHECK(budget.take(100.5));        // one earned
  CHECK(budget.take(110.0));
  CHECK(budget.take(110.0));
  CHECK(budget.take(110.0));
  CHECK_FALSE(budget.take(110.0));  // the burst caps what a quiet time earns
}
