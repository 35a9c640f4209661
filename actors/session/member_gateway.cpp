#include "session/member_gateway.hpp"

#include "protocol/codec.hpp"

#include <caf/actor_system.hpp>
#include <caf/allowed_unsafe_message_type.hpp>
#include <caf/send.hpp>
#include <caf/stateful_actor.hpp>
#include <caf/typed_event_based_actor.hpp>

#include <chrono>
#include <memory>
#include <type_traits>
#include <utility>
#include <variant>

/// From the transport's io thread to the connection's gateway, in one process: never serialized
/// (the gateway sends the member's messages on one by one).
CAF_ALLOW_UNSAFE_MESSAGE_TYPE(flockxr::protocol::ClientMessage)

namespace flockxr::actors {
namespace {

/// (inbound, ClientMessage): a client frame that passed the transport's checks.
using inbound_atom = caf::atom_constant<caf::atom("inbound")>;
/// (closed): the connection is gone; the gateway's last message.
using closed_atom = caf::atom_constant<caf::atom("closed")>;

/// The gateway as it is spawned: what its session sends it, and what its link hands it.
using gateway_actor = member_actor::extend<caf::reacts_to<inbound_atom, protocol::ClientMessage>, caf::reacts_to<closed_atom>>;

/// A connection's link: hands what the transport decoded to the connection's gateway.
class GatewayLink final : public server::MemberLink {
 public:
  explicit GatewayLink(gateway_actor gateway) : gateway_(std::move(gateway)) {}
  void on_message(protocol::ClientMessage message) override {
    caf::anon_send(gateway_, inbound_atom::value, std::move(message));
  }
  void on_closed() override { caf::anon_send(gateway_, closed_atom::value); }

 private:
  gateway_actor gateway_;
};

struct GatewayState {
  std::shared_ptr<server::ClientSocket> socket;
  std::shared_ptr<const GatewayConfig> config;
  session::MemberId member = 0;  ///< 0 until the session accepted the hello
  session_actor joined;          ///< the session it joined
  std::size_t refused_hellos = 0;
};

using gateway_pointer = gateway_actor::stateful_pointer<GatewayState>;

void refuse(gateway_pointer self, protocol::ErrorCode code, std::string reason) {
  self->state.socket->send(protocol::encode_error({code, std::move(reason)}));
}

/// A wrong token, role or session counts; at the limit the connection is closed with the reason.
/// True when it closed the connection.
bool hello_refused(gateway_pointer self) {
  auto& s = self->state;
  if (++s.refused_hellos < s.config->max_refused_hellos) return false;
  s.socket->close_with(protocol::ErrorCode::kUnauthorized, std::to_string(s.refused_hellos) + " hellos refused on this connection");
  return true;
}

void on_hello(gateway_pointer self, const protocol::Hello& hello) {
  auto& s = self->state;
  if (s.member != 0) return refuse(self, protocol::ErrorCode::kInvalidValue, "already joined");
  const auto found = s.config->sessions.find(hello.session);
  if (found == s.config->sessions.end()) {
    refuse(self, protocol::ErrorCode::kUnauthorized, "no session named '" + hello.session + "'");
    hello_refused(self);
    return;
  }
  const session_actor target = found->second;
  // await, not then: later frames of this client wait until the join is answered, so a
  // take_control sent right after the hello is never refused as "not joined".
  self->request(target, std::chrono::seconds(5), join_atom::value, member_actor(self), hello)
      .await(
          [self, target](session::MemberId id) {
            self->state.member = id;
            self->state.joined = target;
            self->state.socket->joined();
          },
          [self](caf::error& err) {
            const auto refused = join_refused(err);
            if (!refused) return refuse(self, protocol::ErrorCode::kInternal, "the session did not answer");
            // At the limit the close's reason is the last word, as the count is what ends it.
            if (!hello_refused(self)) refuse(self, error_code_of(refused->refusal), refused->reason);
          });
}

gateway_actor::behavior_type gateway_fn(gateway_pointer self, std::shared_ptr<server::ClientSocket> socket,
                                        std::shared_ptr<const GatewayConfig> config) {
  self->state.socket = std::move(socket);
  self->state.config = std::move(config);
  return {
      [self](deliver_atom, const WireFrame& frame) { self->state.socket->send(frame.bytes); },
      [self](inbound_atom, const protocol::ClientMessage& message) {
        std::visit(
            [self](const auto& m) {
              using T = std::decay_t<decltype(m)>;
              auto& s = self->state;
              if constexpr (std::is_same_v<T, protocol::Hello>) {
                on_hello(self, m);
              } else if constexpr (std::is_same_v<T, protocol::Ping>) {
                const double now = std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
                s.socket->send(protocol::encode_pong({m.nonce, m.client_time_s, now}));
              } else if (s.member == 0) {
                refuse(self, protocol::ErrorCode::kUnauthorized, "join the session with hello first");
              } else {
                // take_control, user_target, final_goal, member_pose, drone_action, replay_control:
                // the session's interface has each as (member id, message).
                self->send(s.joined, s.member, m);
              }
            },
            message);
      },
      [self](closed_atom) {
        if (self->state.member != 0 && self->state.joined) self->send(self->state.joined, leave_atom::value, self->state.member);
        self->quit();
      },
  };
}

}  // namespace

server::MemberLinkFactory member_gateways(caf::actor_system& system, GatewayConfig config) {
  auto shared = std::make_shared<const GatewayConfig>(std::move(config));
  return [&system, shared](std::shared_ptr<server::ClientSocket> socket) -> std::unique_ptr<server::MemberLink> {
    return std::make_unique<GatewayLink>(system.spawn(gateway_fn, std::move(socket), shared));
  };
}

std::vector<std::string> session_names(const std::map<std::string, session_actor>& sessions) {
  std::vector<std::string> names;
  names.reserve(sessions.size());
  for (const auto& [name, actor] : sessions) names.push_back(name);
  return names;
}

}  // namespace flockxr::actors
