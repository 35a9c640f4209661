// Hostile clients over real sockets on 127.0.0.1 (a free port each): the frames and hellos of
// issue 11 that an unauthenticated client can send, and what the server answers.
#include "protocol/codec.hpp"
#include "server_stack.hpp"
#include "ws_test_client.hpp"

#include "flockxr_generated.h"

#include <doctest/doctest.h>

#include <chrono>
#include <string>
#include <variant>

using namespace flockxr;
namespace fb = flockxr::wire;
using namespace std::chrono_literals;

namespace {

using Stack = test::ServerStack;

using test::await;
using test::hello;

std::vector<std::uint8_t> from_hex(const std::string& hex) {
  std::vector<std::uint8_t> out;
  for (std::size_t i = 0; i + 1 < hex.size(); i += 2) out.push_back(static_cast<std::uint8_t>(std::stoi(hex.substr(i, 2), nullptr, 16)));
  return out;
}

}  // namespace

TEST_CASE("the 24-byte hello without its table before any hello gets an error and the server serves on") {
  Stack stack;
  client::WsClient attacker;
  REQUIRE(attacker.connect("127.0.0.1", stack.port).ok());
  REQUIRE(attacker.send(from_hex("100000004658523108000800000007000800000000000001")) == "");
  std::vector<std::uint8_t> buf;
  const auto* e = await(attacker, fb::Message::Error, buf);
  REQUIRE(e != nullptr);
  CHECK(e->message_as_Error()->code() == fb::ErrorCode::BadFrame);
  CHECK(e->message_as_Error()->reason()->str() == "the envelope holds no table for its Hello message");
  attacker.send(protocol::Ping{7, 0.0});  // the same connection still answers
  const auto* pong = await(attacker, fb::Message::Pong, buf);
  REQUIRE(pong != nullptr);
  CHECK(pong->message_as_Pong()->nonce() == 7);

  client::WsClient next;
  REQUIRE(next.connect("127.0.0.1", stack.port).ok());
  REQUIRE(next.send(hello(session::Role::kSpectator, "")) == "");
  CHECK(await(next, fb::Message::Welcome, buf) != nullptr);
}

TEST_CASE("wrong-token hellos are counted and the connection is closed with the reason at the limit") {
  server::NetConfig net;
  net.max_refused_hellos = 5;
  Stack stack(net);
  client::WsClient guesser;
  REQUIRE(guesser.connect("127.0.0.1", stack.port).ok());
  std::vector<std::uint8_t> buf;
  for (int i = 0; i < 4; ++i) {
    guesser.send(hello(session::Role::kOperator, "guess" + std::to_string(i)));
    const auto* e = await(guesser, fb::Message::Error, buf);
    REQUIRE(e != nullptr);
    CHECK(e->message_as_Error()->reason()->str() == "wrong or missing token for the operator role");
  }
  CHECK_FALSE(guesser.closed());
  guesser.send(hello(session::Role::kAdmin, ""));  // a closed role counts too: the fifth refusal
  const auto* e = await(guesser, fb::Message::Error, buf);
  REQUIRE(e != nullptr);
  CHECK(e->message_as_Error()->code() == fb::ErrorCode::Unauthorized);
  CHECK(e->message_as_Error()->reason()->str() == "5 hellos refused on this connection");
  const auto end = std::chrono::steady_clock::now() + 3s;
  while (!guesser.closed() && std::chrono::steady_clock::now() < end) guesser.receive(100ms);
  CHECK(guesser.closed());

  client::WsClient honest;  // another connection is not punished
  REQUIRE(honest.connect("127.0.0.1", stack.port).ok());
  for (int i = 0; i < 4; ++i) {
    honest.send(hello(session::Role::kOperator, "typo"));
    REQUIRE(await(honest, fb::Message::Error, buf) != nullptr);
  }
  honest.send(hello(session::Role::kOperator, "op"));
  CHECK(await(honest, fb::Message::Welcome, buf) != nullptr);
}
