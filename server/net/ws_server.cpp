#include "net/ws_server.hpp"

#include "common/messages.hpp"
#include "net/frame_queue.hpp"
#include "net/http_routes.hpp"
#include "net/tls_context.hpp"
#include "protocol/codec.hpp"

#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/ssl.hpp>
#include <boost/beast/websocket.hpp>
#include <boost/beast/websocket/ssl.hpp>

#include <atomic>
#include <chrono>
#include <iostream>
#include <mutex>
#include <set>
#include <thread>

CAF_ALLOW_UNSAFE_MESSAGE_TYPE(flockxr::protocol::ClientMessage)

namespace flockxr::server {
namespace {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
using tcp = asio::ip::tcp;

using inbound_atom = caf::atom_constant<caf::atom("inbound")>;  ///< (inbound, ClientMessage) from the socket
using closed_atom = caf::atom_constant<caf::atom("closed")>;    ///< the socket closed

/// What the connection actor and the server know of a WebSocket connection, plain or TLS.
class Connection {
 public:
  virtual ~Connection() = default;
  /// Queues a frame for this client (io thread only).
  virtual void send(const protocol::Frame& frame) = 0;
  /// Says why and closes (io thread only).
  virtual void close_with(protocol::ErrorCode code, const std::string& reason) = 0;
  /// After the io thread stopped: lets the connection actor go (it would wait forever).
  virtual void abandon() = 0;
};

/// Shared by the io thread and the connection actors.
struct Shared {
  asio::io_context ioc;
  NetConfig config;
  caf::actor_system* system = nullptr;
  std::map<std::string, caf::actor> sessions;
  WebContent web;
  std::mutex mutex;
  std::set<std::shared_ptr<Connection>> connections;
  std::shared_ptr<asio::ssl::context> tls;
  std::atomic<bool> stopping{false};
};

FrameClass class_of(protocol::ServerMessage m) {
  switch (m) {
    case protocol::ServerMessage::kTeamState:
    case protocol::ServerMessage::kPlan:
    case protocol::ServerMessage::kMembers: return FrameClass::kState;
    case protocol::ServerMessage::kSnapshot:
    case protocol::ServerMessage::kDelta: return FrameClass::kMap;
    default: return FrameClass::kControl;
  }
}

/// One browser's WebSocket over `Stream` (TCP, or TLS over TCP): reads client frames,
/// validates them at the edge and hands them to its connection actor; writes the frames the
/// actor sends, one write at a time.
template <class Stream>
class WsConnection : public Connection, public std::enable_shared_from_this<WsConnection<Stream>> {
 public:
  WsConnection(Stream&& stream, std::shared_ptr<Shared> shared)
      : ws_(std::move(stream)), shared_(std::move(shared)), queue_(shared_->config.max_queue_bytes) {}

  void start(http::request<http::string_body> request);
  void send(const protocol::Frame& frame) override;
  void close_with(protocol::ErrorCode code, const std::string& reason) override;
  void attach(caf::actor actor) { actor_ = std::move(actor); }
  void abandon() override {
    if (!finished_ && actor_) caf::anon_send(actor_, closed_atom::value);
    finished_ = true;
  }

 private:
  void read();
  void on_read(beast::error_code ec, std::size_t bytes);
  void write_next();
  void finish();
  bool take_token();

  websocket::stream<Stream> ws_;
  std::shared_ptr<Shared> shared_;
  beast::flat_buffer buffer_;
  FrameQueue queue_;
  bool writing_ = false;
  bool closing_ = false;
  bool finished_ = false;
  caf::actor actor_;
  std::size_t refusals_ = 0;
  double tokens_ = 0.0;
  std::chrono::steady_clock::time_point last_refill_ = std::chrono::steady_clock::now();
  protocol::Frame current_;
};

/// The connection actor: one per socket. Joins the session on Hello and forwards the member's
/// commands with its member id; everything the session sends goes back to the socket.
caf::behavior connection_actor(caf::event_based_actor* self, std::weak_ptr<Connection> socket,
                               std::shared_ptr<Shared> shared) {
  auto member = std::make_shared<session::MemberId>(0);
  auto joined = std::make_shared<caf::actor>();
  auto refused_hellos = std::make_shared<std::size_t>(0);
  // A wrong token, role or session counts; at the limit the connection is closed with the reason.
  auto hello_refused = [socket, shared, refused_hellos] {
    if (++*refused_hellos < shared->config.max_refused_hellos) return;
    const std::string reason = std::to_string(*refused_hellos) + " hellos refused on this connection";
    asio::post(shared->ioc, [socket, reason] {
      if (auto s = socket.lock()) s->close_with(protocol::ErrorCode::kUnauthorized, reason);
    });
  };
  auto to_socket = [socket, shared](protocol::Frame frame) {
    asio::post(shared->ioc, [socket, frame = std::move(frame)] {
      if (auto s = socket.lock()) s->send(frame);
    });
  };
  auto refuse = [to_socket](protocol::ErrorCode code, std::string reason) {
    to_socket(protocol::encode_error({code, std::move(reason)}));
  };
  return {
      [=](actors::frame_atom, const protocol::Frame& frame) { to_socket(frame); },
      [=](inbound_atom, const protocol::ClientMessage& message) {
        std::visit(
            [&](const auto& m) {
              using T = std::decay_t<decltype(m)>;
              if constexpr (std::is_same_v<T, protocol::Hello>) {
                if (*member != 0) return refuse(protocol::ErrorCode::kInvalidValue, "already joined");
                const auto found = shared->sessions.find(m.session);
                if (found == shared->sessions.end()) {
                  refuse(protocol::ErrorCode::kUnauthorized, "no session named '" + m.session + "'");
                  return hello_refused();
                }
                const caf::actor target = found->second;
                // await, not then: later frames of this client wait until the join is answered,
                // so a take_control sent right after the hello is never refused as "not joined".
                self->request(target, std::chrono::seconds(5), actors::join_atom::value, caf::actor_cast<caf::actor>(self), m)
                    .await(
                        [=](session::MemberId id) {
                          *member = id;
                          if (id != 0) *joined = target;
                          else hello_refused();
                        },
                        [=](caf::error&) { refuse(protocol::ErrorCode::kInternal, "the session did not answer"); });
              } else if constexpr (std::is_same_v<T, protocol::Ping>) {
                const double now = std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
                to_socket(protocol::encode_pong({m.nonce, m.client_time_s, now}));
              } else if (*member == 0) {
                refuse(protocol::ErrorCode::kUnauthorized, "join the session with hello first");
              } else if constexpr (std::is_same_v<T, protocol::TakeControl>) {
                self->send(*joined, actors::control_atom::value, *member, m);
              } else if constexpr (std::is_same_v<T, protocol::UserTarget>) {
                self->send(*joined, actors::target_atom::value, *member, m);
              } else if constexpr (std::is_same_v<T, protocol::MemberPose>) {
                self->send(*joined, actors::pose_atom::value, *member, m);
              } else if constexpr (std::is_same_v<T, protocol::DroneAction>) {
                self->send(*joined, actors::drone_action_atom::value, *member, m);
              } else {
                static_assert(std::is_same_v<T, protocol::FinalGoal>, "a client message without a route");
                self->send(*joined, actors::goal_atom::value, *member, m);
              }
            },
            message);
      },
      [=](closed_atom) {
        if (*member != 0 && *joined) self->send(*joined, actors::leave_atom::value, *member);
        self->quit();
      },
  };
}

template <class Stream>
void WsConnection<Stream>::start(http::request<http::string_body> request) {
  ws_.set_option(websocket::stream_base::timeout::suggested(beast::role_type::server));
  // Frames a little over the limit get a clean refusal; far larger ones end the connection.
  ws_.read_message_max(4 * shared_->config.max_frame_bytes);
  ws_.binary(true);
  tokens_ = shared_->config.rate_burst;
  ws_.async_accept(request, [self = this->shared_from_this()](beast::error_code ec) {
    if (ec) return self->finish();
    self->read();
  });
}

template <class Stream>
bool WsConnection<Stream>::take_token() {
  const auto now = std::chrono::steady_clock::now();
  tokens_ = std::min(shared_->config.rate_burst,
                     tokens_ + shared_->config.rate_limit_per_s * std::chrono::duration<double>(now - last_refill_).count());
  last_refill_ = now;
  if (tokens_ < 1.0) return false;
  tokens_ -= 1.0;
  return true;
}

template <class Stream>
void WsConnection<Stream>::read() {
  ws_.async_read(buffer_, [self = this->shared_from_this()](beast::error_code ec, std::size_t n) { self->on_read(ec, n); });
}

template <class Stream>
void WsConnection<Stream>::on_read(beast::error_code ec, std::size_t) {
  if (ec) return finish();  // closed by the peer, a timeout, or a frame far over the limit
  const auto data = buffer_.cdata();
  const std::span<const std::uint8_t> bytes(static_cast<const std::uint8_t*>(data.data()), data.size());
  std::optional<protocol::ProtocolError> refusal;
  if (!ws_.got_binary()) {
    refusal = protocol::ProtocolError{protocol::ErrorCode::kBadFrame, "text frames are not part of the protocol"};
  } else if (!take_token()) {
    refusal = protocol::ProtocolError{protocol::ErrorCode::kRateLimited, "more than the allowed frames per second"};
  } else {
    auto decoded = protocol::decode_client_frame(bytes, {shared_->config.max_frame_bytes});
    if (decoded.ok())
      caf::anon_send(actor_, inbound_atom::value, decoded.message());
    else
      refusal = decoded.error();
  }
  buffer_.consume(buffer_.size());
  if (refusal) {
    send(protocol::encode_error(*refusal));
    if (++refusals_ > shared_->config.abuse_limit) return close_with(refusal->code, "too many refused frames: " + refusal->reason);
  }
  read();
}

template <class Stream>
void WsConnection<Stream>::send(const protocol::Frame& frame) {
  if (closing_ || finished_) return;
  if (!queue_.push(class_of(protocol::server_message_of(frame)), static_cast<int>(protocol::server_message_of(frame)), frame))
    return close_with(protocol::ErrorCode::kSlowClient, "the client does not keep up with its frames");
  if (!writing_) write_next();
}

template <class Stream>
void WsConnection<Stream>::write_next() {
  auto next = queue_.pop();
  if (!next) {
    writing_ = false;
    if (closing_) {
      ws_.async_close(websocket::close_code::normal, [self = this->shared_from_this()](beast::error_code) { self->finish(); });
    }
    return;
  }
  writing_ = true;
  current_ = std::move(*next);
  ws_.async_write(asio::buffer(*current_), [self = this->shared_from_this()](beast::error_code ec, std::size_t) {
    if (ec) return self->finish();
    self->write_next();
  });
}

template <class Stream>
void WsConnection<Stream>::close_with(protocol::ErrorCode code, const std::string& reason) {
  if (closing_ || finished_) return;
  queue_ = FrameQueue(shared_->config.max_queue_bytes);
  queue_.push(FrameClass::kControl, 0, protocol::encode_error({code, reason}));
  closing_ = true;
  if (!writing_) write_next();
}

template <class Stream>
void WsConnection<Stream>::finish() {
  if (finished_) return;
  finished_ = true;
  if (actor_) caf::anon_send(actor_, closed_atom::value);
  beast::error_code ignored;
  beast::get_lowest_layer(ws_).socket().close(ignored);
  std::lock_guard<std::mutex> lock(shared_->mutex);
  shared_->connections.erase(this->shared_from_this());
}

/// One HTTP exchange over `Stream`: /healthz, the status page, or the upgrade to /ws.
template <class Stream>
class HttpSession : public std::enable_shared_from_this<HttpSession<Stream>> {
 public:
  HttpSession(Stream&& stream, std::shared_ptr<Shared> shared) : stream_(std::move(stream)), shared_(std::move(shared)) {}

  void start() {
    parser_.emplace();
    parser_->body_limit(16 * 1024);
    beast::get_lowest_layer(stream_).expires_after(std::chrono::seconds(10));
    http::async_read(stream_, buffer_, *parser_, [self = this->shared_from_this()](beast::error_code ec, std::size_t) {
      if (!ec) self->handle(parser_release(*self));
    });
  }

 private:
  static http::request<http::string_body> parser_release(HttpSession& s) { return s.parser_->release(); }

  void handle(http::request<http::string_body> req) {
    if (websocket::is_upgrade(req)) {
      if (req.target() != "/ws") return respond(http::status::not_found, "text/plain", "WebSocket is at /ws\n", req);
      beast::get_lowest_layer(stream_).expires_never();
      auto conn = std::make_shared<WsConnection<Stream>>(std::move(stream_), shared_);
      conn->attach(shared_->system->spawn(connection_actor, std::weak_ptr<Connection>(conn), shared_));
      {
        std::lock_guard<std::mutex> lock(shared_->mutex);
        shared_->connections.insert(conn);
      }
      conn->start(std::move(req));
      return;
    }
    if (req.method() != http::verb::get) return respond(http::status::method_not_allowed, "text/plain", "GET only\n", req);
    HttpReply reply = route_get(req.target(), shared_->web);
    respond(static_cast<http::status>(reply.status), reply.content_type, std::move(reply.body), req);
  }

  void respond(http::status status, const std::string& type, std::string body, const http::request<http::string_body>& req) {
    auto res = std::make_shared<http::response<http::string_body>>(status, req.version());
    res->set(http::field::server, "flockxr-server");
    res->set(http::field::content_type, type);
    res->keep_alive(false);
    res->body() = std::move(body);
    res->prepare_payload();
    http::async_write(stream_, *res, [self = this->shared_from_this(), res](beast::error_code, std::size_t) {
      beast::error_code ignored;
      beast::get_lowest_layer(self->stream_).socket().shutdown(tcp::socket::shutdown_send, ignored);
    });
  }

  Stream stream_;
  std::shared_ptr<Shared> shared_;
  beast::flat_buffer buffer_;
  std::optional<http::request_parser<http::string_body>> parser_;
};

}  // namespace

struct WsServer::Impl {
  std::shared_ptr<Shared> shared = std::make_shared<Shared>();
  std::unique_ptr<tcp::acceptor> acceptor;
  std::thread io_thread;
  bool stopped = false;

  void accept() {
    acceptor->async_accept([this](beast::error_code ec, tcp::socket socket) {
      if (ec || shared->stopping) return;
      // Small frames (commands, state) go out at once: without this Nagle holds a frame until
      // the peer's delayed ACK, up to 40 ms.
      beast::error_code nodelay_ec;
      socket.set_option(tcp::no_delay(true), nodelay_ec);
      if (!shared->tls) {
        std::make_shared<HttpSession<beast::tcp_stream>>(beast::tcp_stream(std::move(socket)), shared)->start();
      } else {
        using TlsStream = beast::ssl_stream<beast::tcp_stream>;
        auto tls = std::make_shared<TlsStream>(beast::tcp_stream(std::move(socket)), *shared->tls);
        beast::get_lowest_layer(*tls).expires_after(std::chrono::seconds(10));
        tls->async_handshake(asio::ssl::stream_base::server, [tls, s = shared](beast::error_code hec) {
          if (hec) return;  // not TLS, or refused: nothing to answer on a broken handshake
          std::make_shared<HttpSession<TlsStream>>(std::move(*tls), s)->start();
        });
      }
      accept();
    });
  }
};

WsServer::WsServer(caf::actor_system& system, std::map<std::string, caf::actor> sessions, NetConfig config)
    : impl_(std::make_unique<Impl>()) {
  impl_->shared->config = std::move(config);
  impl_->shared->system = &system;
  impl_->shared->sessions = std::move(sessions);
  impl_->shared->web.root = impl_->shared->config.web_root;
  for (const auto& [name, actor] : impl_->shared->sessions) impl_->shared->web.sessions.push_back(name);
}

WsServer::~WsServer() { stop("the server is shutting down"); }

std::variant<unsigned short, std::string> WsServer::start() {
  auto& shared = *impl_->shared;
  if (shared.config.tls.enabled) {
    auto ctx = make_tls_context(shared.config.tls);
    if (auto* why = std::get_if<std::string>(&ctx)) return *why;
    shared.tls = std::get<std::shared_ptr<asio::ssl::context>>(ctx);
  }
  beast::error_code ec;
  const auto address = asio::ip::make_address(shared.config.address, ec);
  if (ec) return "invalid address '" + shared.config.address + "': " + ec.message();
  impl_->acceptor = std::make_unique<tcp::acceptor>(shared.ioc);
  const tcp::endpoint endpoint(address, shared.config.port);
  impl_->acceptor->open(endpoint.protocol(), ec);
  if (!ec) impl_->acceptor->set_option(asio::socket_base::reuse_address(true), ec);
  if (!ec) impl_->acceptor->bind(endpoint, ec);
  if (!ec) impl_->acceptor->listen(asio::socket_base::max_listen_connections, ec);
  if (ec) return "cannot listen on " + shared.config.address + ":" + std::to_string(shared.config.port) + ": " + ec.message();
  const unsigned short port = impl_->acceptor->local_endpoint().port();
  impl_->accept();
  impl_->io_thread = std::thread([s = impl_->shared] { s->ioc.run(); });
  return port;
}

void WsServer::stop(const std::string& reason) {
  if (impl_->stopped) return;
  impl_->stopped = true;
  auto shared = impl_->shared;
  shared->stopping = true;
  if (impl_->io_thread.joinable()) {
    asio::post(shared->ioc, [this, shared, reason] {
      beast::error_code ignored;
      if (impl_->acceptor) impl_->acceptor->close(ignored);
      std::set<std::shared_ptr<Connection>> open;
      {
        std::lock_guard<std::mutex> lock(shared->mutex);
        open = shared->connections;
      }
      for (const auto& c : open) c->close_with(protocol::ErrorCode::kServerShutdown, reason);
    });
    // Give the close frames a moment, then stop the loop whatever the clients do.
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    shared->ioc.stop();
    impl_->io_thread.join();
  }
  std::set<std::shared_ptr<Connection>> open;
  {
    std::lock_guard<std::mutex> lock(shared->mutex);
    open.swap(shared->connections);
  }
  for (const auto& c : open) c->abandon();
}

std::size_t WsServer::connections() const {
  std::lock_guard<std::mutex> lock(impl_->shared->mutex);
  return impl_->shared->connections.size();
}

}  // namespace flockxr::server
