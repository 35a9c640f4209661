// The transport's defences over real sockets on 127.0.0.1, with requests and frames built by
// hand: the hello and frame deadlines, the connection caps, the Origin check, the security
// headers, oversized requests. The deadlines run at their defaults (5 s), so these take time.
#include "protocol/codec.hpp"
#include "raw_http.hpp"
#include "server_stack.hpp"
#include "ws_test_client.hpp"

#include "flockxr_generated.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <chrono>
#include <string>
#include <vector>

using namespace flockxr;
using namespace std::chrono_literals;
using test::RawSocket;
using Clock = std::chrono::steady_clock;

namespace {

/// Upgrades `s` to a WebSocket and returns the HTTP status (0: no answer in 3 s).
int upgrade(RawSocket& s, unsigned short port, const std::string& extra = "") {
  if (!s.connected() || !s.send(test::upgrade_request(port, extra))) return 0;
  s.await_text("\r\n\r\n", 3000ms);
  return test::status_of(s.received()).value_or(0);
}

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

/// Polls `sockets` until each has a close frame from the server and the connection ended, or
/// `timeout`; returns per socket the seconds from `start` to the close frame (-1: never).
std::vector<double> await_closes(std::vector<RawSocket>& sockets, Clock::time_point start, std::chrono::seconds timeout) {
  std::vector<double> closed_at(sockets.size(), -1.0);
  const auto end = Clock::now() + timeout;
  while (Clock::now() < end && std::count(closed_at.begin(), closed_at.end(), -1.0) > 0) {
    for (std::size_t i = 0; i < sockets.size(); ++i) {
      sockets[i].poll(5ms);
      if (closed_at[i] < 0 && test::has_close_frame(sockets[i].received())) closed_at[i] = seconds_since(start);
    }
  }
  return closed_at;
}

}  // namespace

TEST_CASE("upgraded sockets that never send a hello are closed with the reason after hello_timeout_s") {
  test::ServerStack stack;  // hello_timeout_s 5 (the default)
  std::vector<RawSocket> sockets;
  for (int i = 0; i < 20; ++i) sockets.emplace_back(stack.port);
  const auto start = Clock::now();
  for (auto& s : sockets) REQUIRE(upgrade(s, stack.port) == 101);
  const double upgraded_s = seconds_since(start);
  const auto closed_at = await_closes(sockets, start, 10s);
  const auto [lo, hi] = std::minmax_element(closed_at.begin(), closed_at.end());
  MESSAGE("20 sockets upgraded within " << upgraded_s << " s, close frames after " << *lo << " .. " << *hi << " s");
  CHECK(*lo >= 5.0 - 0.05);
  CHECK(*hi <= 5.0 + upgraded_s + 1.5);
  for (auto& s : sockets) {
    CHECK(s.received().find("no hello within 5 s of the upgrade") != std::string::npos);
    s.await_text("never", 2000ms);  // the socket ends at the latest after the close grace
    CHECK(s.eof());
  }
}

TEST_CASE("frames sent in the same write as the upgrade request, before the 101, are all answered") {
  test::ServerStack stack;
  RawSocket s(stack.port);
  REQUIRE(s.connected());
  const auto bytes = [](const protocol::Frame& f) { return std::string(f->begin(), f->end()); };
  const auto hello = protocol::encode_client(test::hello(session::Role::kSpectator, ""));
  const auto ping = protocol::encode_client(protocol::Ping{42, 0.0});
  REQUIRE(s.send(test::upgrade_request(stack.port) + test::client_frame(0x2, bytes(hello)) +
                 test::client_frame(0x2, bytes(ping))));
  bool welcome = false, pong = false;
  for (const auto end = Clock::now() + 3s; Clock::now() < end && !(welcome && pong);) {
    s.poll(20ms);
    for (const auto& f : test::server_frames(s.received())) {
      flatbuffers::Verifier verifier(reinterpret_cast<const std::uint8_t*>(f.payload.data()), f.payload.size());
      if (f.opcode != 0x2 || !wire::VerifyEnvelopeBuffer(verifier)) continue;
      const auto* e = wire::GetEnvelope(f.payload.data());
      welcome = welcome || e->message_type() == wire::Message::Welcome;
      pong = pong || (e->message_type() == wire::Message::Pong && e->message_as_Pong()->nonce() == 42);
    }
  }
  CHECK(test::status_of(s.received()) == 101);
  CHECK(welcome);
  CHECK(pong);
}

TEST_CASE("frames dribbled at 1 byte/s are closed after frame_timeout_s while idle and pinging sockets stay") {
  server::NetConfig net;
  net.hello_timeout_s = 60.0;  // only the frame deadline applies here
  test::ServerStack stack(net);
  std::vector<RawSocket> dribblers, quiet;
  for (int i = 0; i < 5; ++i) dribblers.emplace_back(stack.port);
  for (int i = 0; i < 2; ++i) quiet.emplace_back(stack.port);
  for (auto& s : dribblers) REQUIRE(upgrade(s, stack.port) == 101);
  for (auto& s : quiet) REQUIRE(upgrade(s, stack.port) == 101);
  const std::string frame = test::client_frame(0x2, std::string(40, 'x'));  // 46 bytes: 46 s at 1 byte/s
  const std::string ping = test::client_frame(0x9, "p");
  const auto start = Clock::now();
  std::vector<double> closed_at(dribblers.size(), -1.0);
  for (std::size_t byte = 0; byte < frame.size() && std::count(closed_at.begin(), closed_at.end(), -1.0) > 0; ++byte) {
    for (auto& s : dribblers) s.send(frame.substr(byte, 1));
    quiet[1].send(ping);  // whole control frames: no frame is pending
    const auto next = start + std::chrono::seconds(byte + 1);
    while (Clock::now() < next) {
      for (std::size_t i = 0; i < dribblers.size(); ++i) {
        dribblers[i].poll(5ms);
        if (closed_at[i] < 0 && test::has_close_frame(dribblers[i].received())) closed_at[i] = seconds_since(start);
      }
      for (auto& q : quiet) q.poll(1ms);
    }
  }
  const auto [lo, hi] = std::minmax_element(closed_at.begin(), closed_at.end());
  MESSAGE("5 dribbling sockets: close frames " << *lo << " .. " << *hi << " s after their first byte");
  CHECK(*lo >= 5.0 - 0.05);
  CHECK(*hi <= 5.0 + 1.5);
  for (auto& s : dribblers) CHECK(s.received().find("a frame took longer than 5 s to arrive") != std::string::npos);
  for (auto& q : quiet) {
    CHECK_FALSE(q.eof());
    CHECK_FALSE(test::has_close_frame(q.received()));
  }
}

TEST_CASE("the first bytes of a frame that arrive with the end of the frame before them start its deadline") {
  server::NetConfig net;
  net.hello_timeout_s = 60.0;  // only the frame deadline applies here
  net.frame_timeout_s = 1.0;
  test::ServerStack stack(net);
  // One send each: a whole ping and 1 byte of a binary frame; a whole binary frame and 3 bytes
  // of the next; then nothing. A whole ping alone leaves no frame pending.
  const std::string ping = test::client_frame(0x9, "p");
  const std::string binary = test::client_frame(0x2, std::string(10, 'x'));
  std::vector<RawSocket> stalled, quiet;
  for (int i = 0; i < 2; ++i) stalled.emplace_back(stack.port);
  quiet.emplace_back(stack.port);
  for (auto& s : stalled) REQUIRE(upgrade(s, stack.port) == 101);
  REQUIRE(upgrade(quiet[0], stack.port) == 101);
  const auto start = Clock::now();
  REQUIRE(stalled[0].send(ping + binary.substr(0, 1)));
  REQUIRE(stalled[1].send(binary + binary.substr(0, 3)));
  REQUIRE(quiet[0].send(ping));
  const auto closed_at = await_closes(stalled, start, 4s);
  const auto [lo, hi] = std::minmax_element(closed_at.begin(), closed_at.end());
  MESSAGE("frames begun with the end of the one before: close frames " << *lo << " .. " << *hi << " s after the send");
  CHECK(*lo >= 1.0 - 0.05);
  CHECK(*hi <= 1.0 + 1.5);
  for (auto& s : stalled) CHECK(s.received().find("a frame took longer than 1 s to arrive") != std::string::npos);
  quiet[0].await_text("never", std::max(0ms, std::chrono::duration_cast<std::chrono::milliseconds>(start + 3s - Clock::now())));
  CHECK_FALSE(quiet[0].eof());
  CHECK_FALSE(test::has_close_frame(quiet[0].received()));
}

TEST_CASE("the connection caps, in all and per address, refuse an upgrade with 503 and the reason") {
  server::NetConfig net;
  net.max_connections = 3;
  net.max_connections_per_address = 2;
  net.hello_timeout_s = 60.0;
  test::ServerStack stack(net);
  RawSocket a1(stack.port), a2(stack.port), a3(stack.port);
  REQUIRE(upgrade(a1, stack.port) == 101);
  REQUIRE(upgrade(a2, stack.port) == 101);
  CHECK(upgrade(a3, stack.port) == 503);
  CHECK(a3.received().find("the address 127.0.0.1 has its maximum of 2 connections") != std::string::npos);

  RawSocket b1(stack.port, "127.0.0.2"), c1(stack.port, "127.0.0.3");
  REQUIRE(upgrade(b1, stack.port) == 101);
  CHECK(upgrade(c1, stack.port) == 503);
  CHECK(c1.received().find("the server has its maximum of 3 connections") != std::string::npos);

  a1.close();  // a place frees once the server saw the close
  bool accepted = false;
  for (int attempt = 0; attempt < 40 && !accepted; ++attempt) {
    RawSocket again(stack.port);
    accepted = upgrade(again, stack.port) == 101;
    if (!accepted) std::this_thread::sleep_for(50ms);
  }
  CHECK(accepted);
}

TEST_CASE("the Origin check: own origin, localhost and the allowlist upgrade, other sites get 403") {
  server::NetConfig net;
  net.allowed_origins = {"https://lab.example.org:8443"};
  test::ServerStack stack(net);
  const std::string own = "http://127.0.0.1:" + std::to_string(stack.port);
  for (const std::string& extra : {std::string(), "Origin: " + own + "\r\n", std::string("Origin: http://localhost:5173\r\n"),
                                   std::string("Origin: https://LAB.example.org:8443\r\n")}) {
    RawSocket s(stack.port);
    CHECK_MESSAGE(upgrade(s, stack.port, extra) == 101, extra);
  }
  for (const char* origin : {"https://evil.example", "null", "http://127.0.0.1.evil.example"}) {
    RawSocket s(stack.port);
    CHECK_MESSAGE(upgrade(s, stack.port, "Origin: " + std::string(origin) + "\r\n") == 403, origin);
    CHECK(s.received().find("may not open /ws") != std::string::npos);
  }
  RawSocket named(stack.port);  // reached under another name: its own origin is that name
  const std::string request = "GET /ws HTTP/1.1\r\nHost: flock.example:" + std::to_string(stack.port) +
                              "\r\nOrigin: https://flock.example:" + std::to_string(stack.port) +
                              "\r\nUpgrade: websocket\r\nConnection: Upgrade\r\nSec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\n"
                              "Sec-WebSocket-Version: 13\r\n\r\n";
  REQUIRE(named.send(request));
  named.await_text("\r\n\r\n", 3000ms);
  CHECK(test::status_of(named.received()) == 101);
}

TEST_CASE("pages carry nosniff, a content security policy and no framing") {
  test::ServerStack stack;
  RawSocket s(stack.port);
  REQUIRE(s.send("GET / HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n"));
  s.await_text("never", 3000ms);  // until the server closes
  const std::string& r = s.received();
  CHECK(test::status_of(r) == 200);
  CHECK(r.find("X-Content-Type-Options: nosniff\r\n") != std::string::npos);
  CHECK(r.find("X-Frame-Options: DENY\r\n") != std::string::npos);
  CHECK(r.find("frame-ancestors 'none'") != std::string::npos);
  CHECK(r.find("connect-src 'self' ws: wss:") != std::string::npos);
}

TEST_CASE("an oversized request header gets 431 and an oversized body 413, not a reset") {
  test::ServerStack stack;  // 8192 header bytes, 16384 body bytes
  RawSocket header(stack.port);
  REQUIRE(header.send("GET /healthz HTTP/1.1\r\nHost: 127.0.0.1\r\nX-Filler: " + std::string(20000, 'a') + "\r\n\r\n"));
  header.await_text("never", 3000ms);
  CHECK(test::status_of(header.received()) == 431);
  CHECK(header.received().find("the request header is over 8192 bytes") != std::string::npos);

  RawSocket body(stack.port);
  REQUIRE(body.send("POST /healthz HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Length: 100000\r\n\r\n" + std::string(100000, 'b')));
  body.await_text("never", 3000ms);
  CHECK(test::status_of(body.received()) == 413);
  CHECK(body.received().find("the request body is over 16384 bytes") != std::string::npos);
}

TEST_CASE("a request header that never ends is cut off after request_timeout_s") {
  server::NetConfig net;
  net.request_timeout_s = 1.0;  // 10 s by default
  test::ServerStack stack(net);
  RawSocket s(stack.port);
  const auto start = Clock::now();
  REQUIRE(s.send("GET /healthz HTTP/1.1\r\nHost: 127.0.0.1\r\nX-Slow: "));
  for (int i = 0; i < 30 && !s.eof(); ++i) {
    s.send("a");
    s.poll(100ms);
  }
  const double closed_s = seconds_since(start);
  MESSAGE("a dribbled request header was cut off after " << closed_s << " s");
  CHECK(s.eof());
  // The server's timer starts at its accept, a little before `start` here: 0.05 s of slack,
  // as the other deadlines' tests allow (a close at 0.99996 s was seen).
  CHECK(closed_s >= 1.0 - 0.05);
  CHECK(closed_s <= 2.5);
}
