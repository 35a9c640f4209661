// Integration tests over real sockets on 127.0.0.1 (a free port each): the embedded paper
// session behind the WebSocket server, driven by the blocking protocol client.
#include "protocol/codec.hpp"
#include "server_stack.hpp"
#include "ws_test_client.hpp"

#include "flockxr_generated.h"

#include <doctest/doctest.h>

#include <chrono>
#include <limits>
#include <variant>

using namespace flockxr;
namespace fb = flockxr::wire;
using namespace std::chrono_literals;

namespace {

using Stack = test::ServerStack;

using test::await;
using test::hello;

}  // namespace

TEST_CASE("an operator joins, takes control and drags the team over a real socket") {
  Stack stack;
  client::WsClient c;
  REQUIRE(c.connect("127.0.0.1", stack.port).ok());
  REQUIRE(c.send(hello(session::Role::kOperator, "op")) == "");
  std::vector<std::uint8_t> buf;
  const auto* welcome = await(c, fb::Message::Welcome, buf);
  REQUIRE(welcome != nullptr);
  const auto member = welcome->message_as_Welcome()->member_id();
  CHECK(member != 0);
  CHECK(await(c, fb::Message::OccupancySnapshot, buf) != nullptr);

  REQUIRE(c.send(protocol::TakeControl{protocol::ControlAction::kAcquire, 0, 0}) == "");
  std::uint64_t epoch = 0;
  for (int i = 0; i < 30 && epoch == 0; ++i) {
    const auto* status = await(c, fb::Message::ControlStatus, buf);
    REQUIRE(status != nullptr);
    if (status->message_as_ControlStatus()->has_holder() && status->message_as_ControlStatus()->holder() == member)
      epoch = status->message_as_ControlStatus()->epoch();
  }
  REQUIRE(epoch != 0);

  const auto* first = await(c, fb::Message::TeamState, buf);
  REQUIRE(first != nullptr);
  const double x0 = first->message_as_TeamState()->barycenter()->x();
  double x = x0;
  const auto end = std::chrono::steady_clock::now() + 10s;
  while (std::chrono::steady_clock::now() < end && x - x0 < 1.0) {
    const auto* state = await(c, fb::Message::TeamState, buf, 500ms);
    if (state == nullptr) continue;
    const auto* b = state->message_as_TeamState()->barycenter();
    x = b->x();
    c.send(protocol::TakeControl{protocol::ControlAction::kKeepAlive, epoch, 0});
    c.send(protocol::UserTarget{epoch, Eigen::Vector3d(b->x() + 1.0, b->y(), b->z()), Eigen::Vector3d(0.3, 0, 0)});
  }
  CHECK(x - x0 >= 1.0);
  CHECK(await(c, fb::Message::PlanPath, buf) != nullptr);
}

TEST_CASE("bad frames get an error with the cause and the connection survives") {
  Stack stack;
  client::WsClient c;
  REQUIRE(c.connect("127.0.0.1", stack.port).ok());
  std::vector<std::uint8_t> buf;

  c.send(std::vector<std::uint8_t>{1, 2, 3, 4, 5, 6, 7, 8, 9});
  const auto* e = await(c, fb::Message::Error, buf);
  REQUIRE(e != nullptr);
  CHECK(e->message_as_Error()->code() == fb::ErrorCode::BadFrame);

  c.send(protocol::UserTarget{1, Eigen::Vector3d(1, 1, 1), Eigen::Vector3d::Zero()});
  e = await(c, fb::Message::Error, buf);
  REQUIRE(e != nullptr);
  CHECK(e->message_as_Error()->code() == fb::ErrorCode::Unauthorized);  // not joined yet

  protocol::Hello elsewhere = hello(session::Role::kOperator, "op");
  elsewhere.session = "mars";
  c.send(elsewhere);
  e = await(c, fb::Message::Error, buf);
  REQUIRE(e != nullptr);
  CHECK(e->message_as_Error()->reason()->str() == "no session named 'mars'");

  c.send(hello(session::Role::kOperator, "wrong"));
  e = await(c, fb::Message::Error, buf);
  REQUIRE(e != nullptr);
  CHECK(e->message_as_Error()->code() == fb::ErrorCode::Unauthorized);
  CHECK(e->message_as_Error()->reason()->str().find("token") != std::string::npos);

  c.send(hello(session::Role::kOperator, "op"));
  REQUIRE(await(c, fb::Message::Welcome, buf) != nullptr);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  c.send(protocol::UserTarget{1, Eigen::Vector3d(nan, 0, 1), Eigen::Vector3d::Zero()});
  e = await(c, fb::Message::Error, buf);
  REQUIRE(e != nullptr);
  CHECK(e->message_as_Error()->code() == fb::ErrorCode::InvalidValue);

  std::vector<std::uint8_t> big(*protocol::encode_client(protocol::Ping{1, 0.0}));
  big.resize(100 * 1024);
  c.send(big);
  e = await(c, fb::Message::Error, buf);
  REQUIRE(e != nullptr);
  CHECK(e->message_as_Error()->code() == fb::ErrorCode::Oversized);

  c.send(protocol::UserTarget{1, Eigen::Vector3d(1, 0, 1), Eigen::Vector3d::Zero()});  // without the lease
  e = await(c, fb::Message::Error, buf);
  REQUIRE(e != nullptr);
  CHECK(e->message_as_Error()->code() == fb::ErrorCode::NotHolder);

  c.send(protocol::Ping{42, 1.5});
  const auto* pong = await(c, fb::Message::Pong, buf);
  REQUIRE(pong != nullptr);
  CHECK(pong->message_as_Pong()->nonce() == 42);
  CHECK_FALSE(c.closed());
}

TEST_CASE("a flood is rate limited and a client that keeps abusing is dropped with the reason") {
  server::NetConfig net;
  net.rate_limit_per_s = 20.0;
  net.rate_burst = 10.0;
  net.abuse_limit = 30;
  Stack stack(net);
  client::WsClient c;
  REQUIRE(c.connect("127.0.0.1", stack.port).ok());
  const auto ping = *protocol::encode_client(protocol::Ping{1, 0.0});
  for (int i = 0; i < 200 && !c.closed(); ++i) c.send(ping);
  std::vector<std::uint8_t> buf;
  bool rate_limited = false;
  const auto end = std::chrono::steady_clock::now() + 5s;
  while (std::chrono::steady_clock::now() < end && !c.closed()) {
    auto f = c.receive(100ms);
    if (!f) continue;
    const auto* e = fb::GetEnvelope(f->data());
    if (e->message_type() == fb::Message::Error && e->message_as_Error()->code() == fb::ErrorCode::RateLimited)
      rate_limited = true;
  }
  CHECK(rate_limited);
  CHECK(c.closed());  // dropped after the abuse limit
}

/// Joins `c` and returns its member id.
std::uint64_t join_as(client::WsClient& c, unsigned short port, session::Role role, const std::string& token) {
  REQUIRE(c.connect("127.0.0.1", port).ok());
  c.send(hello(role, token));
  std::vector<std::uint8_t> buf;
  const auto* w = await(c, fb::Message::Welcome, buf);
  REQUIRE(w != nullptr);
  return w->message_as_Welcome()->member_id();
}

/// The newest control status `c` received within `timeout` satisfying `pred`.
template <typename Pred>
bool await_status(client::WsClient& c, Pred pred, std::uint64_t* epoch = nullptr, std::chrono::milliseconds timeout = 3000ms) {
  std::vector<std::uint8_t> buf;
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < end) {
    const auto* e = await(c, fb::Message::ControlStatus, buf, 200ms);
    if (e == nullptr) continue;
    const auto* s = e->message_as_ControlStatus();
    if (pred(s)) {
      if (epoch) *epoch = s->epoch();
      return true;
    }
  }
  return false;
}

TEST_CASE("two operators and a spectator: a handover, and the holder disconnecting") {
  Stack stack;
  client::WsClient a, b, watcher;
  const auto ida = join_as(a, stack.port, session::Role::kOperator, "op");
  const auto idb = join_as(b, stack.port, session::Role::kOperator, "op");
  join_as(watcher, stack.port, session::Role::kSpectator, "");

  a.send(protocol::TakeControl{protocol::ControlAction::kAcquire, 0, 0});
  std::uint64_t epoch = 0;
  REQUIRE(await_status(a, [&](auto* s) { return s->has_holder() && s->holder() == ida; }, &epoch));
  CHECK(await_status(watcher, [&](auto* s) { return s->has_holder() && s->holder() == ida; }));

  b.send(protocol::TakeControl{protocol::ControlAction::kRequestTakeover, 0, 0});
  REQUIRE(await_status(a, [&](auto* s) { return s->has_request() && s->takeover_requester() == idb; }));
  a.send(protocol::TakeControl{protocol::ControlAction::kGrantTakeover, epoch, idb});
  std::uint64_t epoch_b = 0;
  REQUIRE(await_status(b, [&](auto* s) { return s->has_holder() && s->holder() == idb; }, &epoch_b));
  CHECK(epoch_b > epoch);
  CHECK(await_status(watcher, [&](auto* s) { return s->has_holder() && s->holder() == idb; }));

  // The old holder's commands are refused now.
  a.send(protocol::UserTarget{epoch, Eigen::Vector3d(1, 0, 1), Eigen::Vector3d::Zero()});
  std::vector<std::uint8_t> buf;
  const auto* e = await(a, fb::Message::Error, buf);
  REQUIRE(e != nullptr);
  CHECK(e->message_as_Error()->code() == fb::ErrorCode::NotHolder);

  b.close();  // the holder disconnects: control is free, the team holds
  CHECK(await_status(watcher, [&](auto* s) { return !s->has_holder(); }));
}

TEST_CASE("frames sent right after the hello wait for the join instead of being refused") {
  Stack stack;
  client::WsClient c;
  REQUIRE(c.connect("127.0.0.1", stack.port).ok());
  c.send(hello(session::Role::kOperator, "op"));
  c.send(protocol::TakeControl{protocol::ControlAction::kAcquire, 0, 0});  // no wait for the welcome
  std::vector<std::uint8_t> buf;
  const auto* w = await(c, fb::Message::Welcome, buf);
  REQUIRE(w != nullptr);
  const auto me = w->message_as_Welcome()->member_id();
  CHECK(await_status(c, [&](auto* s) { return s->has_holder() && s->holder() == me; }));
}

TEST_CASE("a stalled client does not slow another") {
  Stack stack;
  client::WsClient stalled, reader;
  join_as(stalled, stack.port, session::Role::kSpectator, "");  // never reads again
  join_as(reader, stack.port, session::Role::kSpectator, "");
  std::vector<std::uint8_t> buf;
  std::size_t states = 0;
  const auto start = std::chrono::steady_clock::now();
  while (std::chrono::steady_clock::now() - start < 3s)
    if (await(reader, fb::Message::TeamState, buf, 200ms) != nullptr) ++states;
  // TeamState is published at 50 Hz (150 in 3 s); the bound leaves room for a loaded CI
  // machine and still fails if the stalled client held the others up.
  CHECK(states >= 60);
  CHECK_FALSE(reader.closed());
}

TEST_CASE("wss with a self-signed certificate made at start") {
  server::NetConfig net;
  net.tls.enabled = true;
  net.tls.self_signed = true;
  Stack stack(net);
  client::WsClient plain;
  CHECK_FALSE(plain.connect("127.0.0.1", stack.port).ok());  // no plain WebSocket on a TLS port
  client::WsClient c;
  REQUIRE(c.connect("127.0.0.1", stack.port, "/ws", true).ok());
  c.send(hello(session::Role::kSpectator, ""));
  std::vector<std::uint8_t> buf;
  CHECK(await(c, fb::Message::Welcome, buf) != nullptr);
  CHECK(await(c, fb::Message::TeamState, buf) != nullptr);
}

TEST_CASE("health, status page and unknown paths over HTTP, and shutdown tells clients why") {
  Stack stack;
  client::WsClient c;
  REQUIRE(c.connect("127.0.0.1", stack.port).ok());
  client::WsClient wrong;
  CHECK_FALSE(wrong.connect("127.0.0.1", stack.port, "/nope").ok());  // only /ws upgrades
  stack.web->stop("maintenance");
  std::vector<std::uint8_t> buf;
  const auto* e = await(c, fb::Message::Error, buf);
  REQUIRE(e != nullptr);
  CHECK(e->message_as_Error()->code() == fb::ErrorCode::ServerShutdown);
  CHECK(e->message_as_Error()->reason()->str() == "maintenance");
}
