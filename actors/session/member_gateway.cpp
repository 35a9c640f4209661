#include "session/member_gateway.hpp"

#include "common/messages.hpp"
#include "protocol/codec.hpp"

#include <chrono>
#include <type_traits>
#include <utility>
#include <variant>

CAF_ALLOW_UNSAFE_MESSAGE_TYPE(flockxr::protocol::ClientMessage)

namespace flockxr::actors {
namespace {

using inbound_atom = caf::atom_constant<caf::atom("inbound")>;  ///< (inbound, ClientMessage) from the socket
using closed_atom = caf::atom_constant<caf::atom("closed")>;    ///< the socket closed

/// A connection's link: hands what the transport decoded to the connection's gateway.
class GatewayLink final : public server::MemberLink {
 public:
  explicit GatewayLink(caf::actor gateway) : gateway_(std::move(gateway)) {}
  void on_message(protocol::ClientMessage message) override {
    caf::anon_send(gateway_, inbound_atom::value, std::move(message));
  }
  void on_closed() override { caf::anon_send(gateway_, closed_atom::value); }

 private:
  caf::actor gateway_;
};

}  // namespace

caf::behavior member_gateway(caf::event_based_actor* self, std::shared_ptr<server::ClientSocket> socket,
                             std::shared_ptr<const GatewayConfig> config) {
  auto member = std::make_shared<session::MemberId>(0);
  auto joined = std::make_shared<caf::actor>();
  auto refused_hellos = std::make_shared<std::size_t>(0);
  // A wrong token, role or session counts; at the limit the connection is closed with the reason.
  auto hello_refused = [socket, config, refused_hellos] {
    if (++*refused_hellos < config->max_refused_hellos) return;
    socket->close_with(protocol::ErrorCode::kUnauthorized, std::to_string(*refused_hellos) + " hellos refused on this connection");
  };
  auto refuse = [socket](protocol::ErrorCode code, std::string reason) {
    socket->send(protocol::encode_error({code, std::move(reason)}));
  };
  return {
      [=](frame_atom, const protocol::Frame& frame) { socket->send(frame); },
      [=](inbound_atom, const protocol::ClientMessage& message) {
        std::visit(
            [&](const auto& m) {
              using T = std::decay_t<decltype(m)>;
              if constexpr (std::is_same_v<T, protocol::Hello>) {
                if (*member != 0) return refuse(protocol::ErrorCode::kInvalidValue, "already joined");
                const auto found = config->sessions.find(m.session);
                if (found == config->sessions.end()) {
                  refuse(protocol::ErrorCode::kUnauthorized, "no session named '" + m.session + "'");
                  return hello_refused();
                }
                const caf::actor target = found->second;
                // await, not then: later frames of this client wait until the join is answered,
                // so a take_control sent right after the hello is never refused as "not joined".
                self->request(target, std::chrono::seconds(5), join_atom::value, caf::actor_cast<caf::actor>(self), m)
                    .await(
                        [=](session::MemberId id) {
                          *member = id;
                          if (id == 0) return hello_refused();
                          *joined = target;
                          socket->joined();
                        },
                        [=](caf::error&) { refuse(protocol::ErrorCode::kInternal, "the session did not answer"); });
              } else if constexpr (std::is_same_v<T, protocol::Ping>) {
                const double now = std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
                socket->send(protocol::encode_pong({m.nonce, m.client_time_s, now}));
              } else if (*member == 0) {
                refuse(protocol::ErrorCode::kUnauthorized, "join the session with hello first");
              } else if constexpr (std::is_same_v<T, protocol::TakeControl>) {
                self->send(*joined, control_atom::value, *member, m);
              } else if constexpr (std::is_same_v<T, protocol::UserTarget>) {
                self->send(*joined, target_atom::value, *member, m);
              } else if constexpr (std::is_same_v<T, protocol::MemberPose>) {
                self->send(*joined, pose_atom::value, *member, m);
              } else if constexpr (std::is_same_v<T, protocol::DroneAction>) {
                self->send(*joined, drone_action_atom::value, *member, m);
              } else if constexpr (std::is_same_v<T, protocol::ReplayControl>) {
                self->send(*joined, replay_atom::value, *member, m);
              } else {
                static_assert(std::is_same_v<T, protocol::FinalGoal>, "a client message without a route");
                self->send(*joined, goal_atom::value, *member, m);
              }
            },
            message);
      },
      [=](closed_atom) {
        if (*member != 0 && *joined) self->send(*joined, leave_atom::value, *member);
        self->quit();
      },
  };
}

server::MemberLinkFactory member_gateways(caf::actor_system& system, GatewayConfig config) {
  auto shared = std::make_shared<const GatewayConfig>(std::move(config));
  return [&system, shared](std::shared_ptr<server::ClientSocket> socket) -> std::unique_ptr<server::MemberLink> {
    return std::make_unique<GatewayLink>(system.spawn(member_gateway, std::move(socket), shared));
  };
}

std::vector<std::string> session_names(const std::map<std::string, caf::actor>& sessions) {
  std::vector<std::string> names;
  names.reserve(sessions.size());
  for (const auto& [name, actor] : sessions) names.push_back(name);
  return names;
}

}  // namespace flockxr::actors
