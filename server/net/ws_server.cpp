#include "net/ws_server.hpp"

#include "net/connection_limits.hpp"
#include "net/frame_queue.hpp"
#include "net/http_routes.hpp"
#include "net/log.hpp"
#include "net/member_link.hpp"
#include "net/observed_stream.hpp"
#include "net/tls_context.hpp"
#include "net/web_security.hpp"
#include "protocol/codec.hpp"

#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/ssl.hpp>
#include <boost/beast/websocket.hpp>
#include <boost/beast/websocket/ssl.hpp>

#include <array>
#include <atomic>
#include <chrono>
#include <mutex>
#include <set>
#include <span>
#include <sstream>
#include <thread>

namespace flockxr::server {
namespace {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
using tcp = asio::ip::tcp;
/// Every socket reads through an ObservedStream (under TLS: record by record), and the
/// WebSocket through another (frame by frame), so a frame's deadline starts at its first byte.
using PlainStream = ObservedStream<beast::tcp_stream>;
using TlsStream = beast::ssl_stream<PlainStream>;

/// The socket's own layer under `s`.
PlainStream& raw_layer(PlainStream& s) { return s; }
PlainStream& raw_layer(TlsStream& s) { return s.next_layer(); }

/// After close_with: the close handshake gets this long, then the socket is closed regardless.
constexpr auto kCloseGrace = std::chrono::seconds(1);
/// After an HTTP answer: unread request bytes are read and dropped this long, so that closing
/// does not reset the connection before the client read the answer.
constexpr auto kLingerAfterAnswer = std::chrono::seconds(2);

std::chrono::steady_clock::duration seconds(double s) {
  return std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(s));
}

std::string seconds_text(double s) {
  std::ostringstream out;
  out << s << " s";
  return out.str();
}

/// A transport error with the peer and where it happened; the ordinary ends of a connection
/// (the peer closed or reset it, our own close) only at debug level.
void log_transport(const std::string& peer, const char* where, beast::error_code ec) {
  const bool expected = ec == websocket::error::closed || ec == asio::error::eof || ec == http::error::end_of_stream ||
                        ec == asio::error::operation_aborted || ec == asio::error::connection_reset ||
                        ec == asio::error::broken_pipe || ec == asio::ssl::error::stream_truncated;
  const LogLevel level = expected ? LogLevel::kDebug : LogLevel::kInfo;
  if (!log_enabled(level)) return;
  log_line(level, peer + " " + where + ": " + ec.message());
}

std::string text_of(const tcp::endpoint& e) {
  const auto a = e.address();
  return (a.is_v6() ? "[" + a.to_string() + "]" : a.to_string()) + ":" + std::to_string(e.port());
}

/// The WebSocket close code that goes with an Error code.
websocket::close_code close_code_of(protocol::ErrorCode code) {
  switch (code) {
    case protocol::ErrorCode::kServerShutdown: return websocket::close_code::going_away;
    case protocol::ErrorCode::kOversized: return websocket::close_code::too_big;
    case protocol::ErrorCode::kInternal: return websocket::close_code::internal_error;
    default: return websocket::close_code::policy_error;
  }
}

/// What the server and a connection's ClientSocket know of a WebSocket connection, plain or TLS.
class Connection {
 public:
  virtual ~Connection() = default;
  /// Queues a frame for this client (io thread only).
  virtual void send(const protocol::Frame& frame) = 0;
  /// Says why and closes (io thread only).
  virtual void close_with(protocol::ErrorCode code, const std::string& reason) = 0;
  /// The member joined its session: the hello deadline is off (io thread only).
  virtual void joined() = 0;
  /// After the io thread stopped: tells the member link that the connection is gone.
  virtual void abandon() = 0;
};

/// The io_context, with the shutdown of its services in reach (execution_context keeps it
/// protected): the handlers still queued when the io thread stops hold their connections, the
/// connections hold Shared and Shared holds the io_context, so only shutting its services down
/// destroys those handlers and lets the connections go.
class IoContext : public asio::io_context {
 public:
  using asio::io_context::shutdown;
};

/// Shared by the io thread and the connections' ClientSockets.
struct Shared {
  IoContext ioc;
  NetConfig config;
  MemberLinkFactory links;
  WebContent web;
  std::mutex mutex;
  std::set<std::shared_ptr<Connection>> connections;
  ConnectionLimits limits{0, 0};  ///< WebSocket connections by remote address (io thread)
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
/// validates them at the edge and hands them to its member link; writes the frames the link's
/// side sends, one write at a time.
template <class Stream>
class WsConnection : public Connection, public std::enable_shared_from_this<WsConnection<Stream>> {
 public:
  /// `peer`: address and port for the log; `address`: the address ConnectionLimits counted.
  WsConnection(Stream&& stream, std::shared_ptr<Shared> shared, std::string peer, std::string address)
      : ws_(std::move(stream), StreamUnits::kWebSocketFrames),
        shared_(std::move(shared)),
        peer_(std::move(peer)),
        address_(std::move(address)),
        hello_timer_(shared_->ioc),
        frame_timer_(shared_->ioc),
        close_timer_(shared_->ioc),
        queue_(shared_->config.max_queue_bytes) {}

  /// Accepts the upgrade `request`; `early`: bytes the client sent after it, before the 101,
  /// which the HTTP read already took (they are read first, as the start of the first frame).
  void start(http::request<http::string_body> request, std::span<const std::uint8_t> early);
  void send(const protocol::Frame& frame) override;
  void close_with(protocol::ErrorCode code, const std::string& reason) override;
  void joined() override;
  void attach(std::unique_ptr<MemberLink> link) { link_ = std::move(link); }
  void abandon() override {
    if (finished_) return;
    finished_ = true;
    shared_->limits.release(address_);
    if (link_) link_->on_closed();
  }

 private:
  void read();
  void on_read(beast::error_code ec, std::size_t bytes);
  void on_bytes();
  void end_of_frame();
  void write_next();
  void fail(beast::error_code ec, const char* where);
  void finish();
  bool take_token();

  websocket::stream<ObservedStream<Stream>> ws_;  ///< read frame by frame (ObservedStream)
  std::shared_ptr<Shared> shared_;
  std::string peer_, address_;
  asio::steady_timer hello_timer_, frame_timer_, close_timer_;
  bool joined_ = false;
  bool frame_pending_ = false;        ///< bytes of a data frame arrived and its message is not complete
  bool in_message_ = false;           ///< payload of a message arrived, not all of it yet
  std::uint64_t frame_generation_ = 0;  ///< tells a stale frame deadline from the current one
  beast::flat_buffer buffer_;
  FrameQueue queue_;
  bool accepted_ = false;  ///< the 101 is written: before it, writes wait (one write at a time)
  bool writing_ = false;
  bool closing_ = false;
  bool finished_ = false;
  std::unique_ptr<MemberLink> link_;
  std::size_t refusals_ = 0;
  double tokens_ = 0.0;
  std::chrono::steady_clock::time_point last_refill_ = std::chrono::steady_clock::now();
  protocol::Frame current_;
  websocket::close_reason close_reason_;
};

/// A connection as its member link writes to it: each call posts to the io thread and finds
/// the connection there, if it is still open.
class PostingSocket final : public ClientSocket {
 public:
  PostingSocket(std::shared_ptr<Shared> shared, std::weak_ptr<Connection> connection)
      : shared_(std::move(shared)), connection_(std::move(connection)) {}
  void send(protocol::Frame frame) override {
    asio::post(shared_->ioc, [c = connection_, frame = std::move(frame)] {
      if (auto s = c.lock()) s->send(frame);
    });
  }
  void close_with(protocol::ErrorCode code, std::string reason) override {
    asio::post(shared_->ioc, [c = connection_, code, reason = std::move(reason)] {
      if (auto s = c.lock()) s->close_with(code, reason);
    });
  }
  void joined() override {
    asio::post(shared_->ioc, [c = connection_] {
      if (auto s = c.lock()) s->joined();
    });
  }

 private:
  std::shared_ptr<Shared> shared_;  ///< keeps the io_context alive for late calls
  std::weak_ptr<Connection> connection_;
};

template <class Stream>
void WsConnection<Stream>::start(http::request<http::string_body> request, std::span<const std::uint8_t> early) {
  ws_.next_layer().unread(early);
  ws_.set_option(websocket::stream_base::timeout::suggested(beast::role_type::server));
  // Frames a little over the limit get a clean refusal; far larger ones end the connection.
  ws_.read_message_max(4 * shared_->config.max_frame_bytes);
  ws_.binary(true);
  tokens_ = shared_->config.rate_burst;
  const double hello_s = shared_->config.hello_timeout_s;
  hello_timer_.expires_after(seconds(hello_s));
  hello_timer_.async_wait([self = this->shared_from_this(), hello_s](beast::error_code ec) {
    if (ec || self->joined_) return;
    self->close_with(protocol::ErrorCode::kUnauthorized, "no hello within " + seconds_text(hello_s) + " of the upgrade");
  });
  // Bytes at either layer: the socket's (TLS records trickling in) and the WebSocket's.
  ws_.next_layer().on_bytes([this] { on_bytes(); });
  raw_layer(ws_.next_layer().next_layer()).on_bytes([this] { on_bytes(); });
  // A ping or pong outside a message ends what looked like the start of a frame.
  ws_.control_callback([this](websocket::frame_type, beast::string_view) {
    if (!in_message_) end_of_frame();
  });
  ws_.async_accept(request, [self = this->shared_from_this()](beast::error_code ec) {
    if (ec) return self->fail(ec, "ws accept");
    // Frames queued while the 101 was being written (a close, the server stopping) go now.
    self->accepted_ = true;
    if (!self->writing_) self->write_next();
    if (!self->closing_) self->read();
  });
}

template <class Stream>
void WsConnection<Stream>::joined() {
  joined_ = true;
  hello_timer_.cancel();
}

template <class Stream>
void WsConnection<Stream>::on_bytes() {
  if (frame_pending_ || closing_ || finished_) return;
  frame_pending_ = true;
  const double frame_s = shared_->config.frame_timeout_s;
  frame_timer_.expires_after(seconds(frame_s));
  frame_timer_.async_wait([self = this->shared_from_this(), generation = ++frame_generation_, frame_s](beast::error_code ec) {
    if (ec || generation != self->frame_generation_ || !self->frame_pending_) return;
    self->close_with(protocol::ErrorCode::kSlowClient, "a frame took longer than " + seconds_text(frame_s) + " to arrive");
  });
}

template <class Stream>
void WsConnection<Stream>::end_of_frame() {
  if (!frame_pending_) return;
  frame_pending_ = false;
  ++frame_generation_;
  frame_timer_.cancel();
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
  // Piece by piece, to know when a message is in progress (its deadline runs until it is whole).
  ws_.async_read_some(buffer_, 0, [self = this->shared_from_this()](beast::error_code ec, std::size_t n) { self->on_read(ec, n); });
}

template <class Stream>
void WsConnection<Stream>::on_read(beast::error_code ec, std::size_t) {
  if (ec) return fail(ec, "ws read");  // closed by the peer, a timeout, or a frame far over the limit
  if (!ws_.is_message_done()) {
    in_message_ = true;
    return read();
  }
  in_message_ = false;
  end_of_frame();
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
      link_->on_message(decoded.message());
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
  if (!writing_ && accepted_) write_next();
}

template <class Stream>
void WsConnection<Stream>::write_next() {
  auto next = queue_.pop();
  if (!next) {
    writing_ = false;
    if (closing_) {
      ws_.async_close(close_reason_, [self = this->shared_from_this()](beast::error_code) { self->finish(); });
    }
    return;
  }
  writing_ = true;
  current_ = std::move(*next);
  ws_.async_write(asio::buffer(*current_), [self = this->shared_from_this()](beast::error_code ec, std::size_t) {
    if (ec) return self->fail(ec, "ws write");
    self->write_next();
  });
}

template <class Stream>
void WsConnection<Stream>::close_with(protocol::ErrorCode code, const std::string& reason) {
  if (closing_ || finished_) return;
  queue_ = FrameQueue(shared_->config.max_queue_bytes);
  queue_.push(FrameClass::kControl, 0, protocol::encode_error({code, reason}));
  closing_ = true;
  // The close frame's reason holds at most 123 bytes; the Error frame before it has it all.
  close_reason_ = websocket::close_reason(close_code_of(code), beast::string_view(reason).substr(0, 123));
  if (code != protocol::ErrorCode::kServerShutdown) log_line(LogLevel::kInfo, peer_ + " closed: " + reason);
  close_timer_.expires_after(kCloseGrace);
  close_timer_.async_wait([self = this->shared_from_this()](beast::error_code ec) {
    if (!ec) self->finish();
  });
  if (!writing_ && accepted_) write_next();
}

template <class Stream>
void WsConnection<Stream>::fail(beast::error_code ec, const char* where) {
  if (!finished_) log_transport(peer_, where, ec);
  finish();
}

template <class Stream>
void WsConnection<Stream>::finish() {
  if (finished_) return;
  finished_ = true;
  hello_timer_.cancel();
  frame_timer_.cancel();
  close_timer_.cancel();
  ws_.next_layer().on_bytes(nullptr);
  raw_layer(ws_.next_layer().next_layer()).on_bytes(nullptr);
  shared_->limits.release(address_);
  if (link_) link_->on_closed();
  beast::error_code ignored;
  beast::get_lowest_layer(ws_).socket().close(ignored);
  std::lock_guard<std::mutex> lock(shared_->mutex);
  shared_->connections.erase(this->shared_from_this());
}

/// One HTTP exchange over `Stream`: /healthz, the pages, or the upgrade to /ws (after the
/// Origin check and the connection caps).
template <class Stream>
class HttpSession : public std::enable_shared_from_this<HttpSession<Stream>> {
 public:
  HttpSession(Stream&& stream, std::shared_ptr<Shared> shared, std::string peer, std::string address)
      : stream_(std::move(stream)), shared_(std::move(shared)), peer_(std::move(peer)), address_(std::move(address)) {}

  void start() {
    const NetConfig& c = shared_->config;
    parser_.emplace();
    parser_->header_limit(static_cast<std::uint32_t>(c.max_request_header_bytes));
    parser_->body_limit(c.max_request_body_bytes);
    beast::get_lowest_layer(stream_).expires_after(seconds(c.request_timeout_s));
    http::async_read(stream_, buffer_, *parser_, [self = this->shared_from_this()](beast::error_code ec, std::size_t) {
      self->on_request(ec);
    });
  }

 private:
  void on_request(beast::error_code ec) {
    const NetConfig& c = shared_->config;
    if (ec == http::error::header_limit)
      return refuse(http::status::request_header_fields_too_large,
                    "the request header is over " + std::to_string(c.max_request_header_bytes) + " bytes", 11);
    if (ec == http::error::body_limit)
      return refuse(http::status::payload_too_large,
                    "the request body is over " + std::to_string(c.max_request_body_bytes) + " bytes", 11);
    if (ec) return log_transport(peer_, "http read", ec);
    handle(parser_->release());
  }

  void handle(http::request<http::string_body> req) {
    if (websocket::is_upgrade(req)) {
      if (req.target() != "/ws") return respond(http::status::not_found, "text/plain", "WebSocket is at /ws\n", req.version());
      const auto origin = req.find(http::field::origin);
      if (auto why = refuse_origin(origin == req.end() ? std::nullopt : std::optional<std::string_view>(origin->value()),
                                   req[http::field::host], shared_->config.allowed_origins))
        return refuse(http::status::forbidden, *why, req.version());
      if (auto why = shared_->limits.admit(address_)) return refuse(http::status::service_unavailable, *why, req.version());
      beast::get_lowest_layer(stream_).expires_never();
      auto conn = std::make_shared<WsConnection<Stream>>(std::move(stream_), shared_, peer_, address_);
      conn->attach(shared_->links(std::make_shared<PostingSocket>(shared_, std::weak_ptr<Connection>(conn))));
      {
        std::lock_guard<std::mutex> lock(shared_->mutex);
        shared_->connections.insert(conn);
      }
      // A client may send its first frames right behind the request (RFC 6455 asks it to wait
      // for the 101, but nothing it sent is dropped): the HTTP read holds them in buffer_.
      const auto early = buffer_.cdata();
      conn->start(std::move(req), std::span(static_cast<const std::uint8_t*>(early.data()), early.size()));
      return;
    }
    if (req.method() != http::verb::get) return respond(http::status::method_not_allowed, "text/plain", "GET only\n", req.version());
    HttpReply reply = route_get(req.target(), shared_->web);
    respond(static_cast<http::status>(reply.status), reply.content_type, std::move(reply.body), req.version());
  }

  /// Answers `status` with `why` as the body, and logs it.
  void refuse(http::status status, const std::string& why, unsigned version) {
    log_line(LogLevel::kInfo, peer_ + " refused with " + std::to_string(static_cast<int>(status)) + ": " + why);
    respond(status, "text/plain; charset=utf-8", why + "\n", version);
  }

  void respond(http::status status, const std::string& type, std::string body, unsigned version) {
    auto res = std::make_shared<http::response<http::string_body>>(status, version);
    res->set(http::field::server, "flockxr-server");
    res->set(http::field::content_type, type);
    for (const auto& [name, value] : security_headers()) res->set(name, value);
    res->keep_alive(false);
    res->body() = std::move(body);
    res->prepare_payload();
    http::async_write(stream_, *res, [self = this->shared_from_this(), res](beast::error_code ec, std::size_t) {
      if (ec) return log_transport(self->peer_, "http write", ec);
      self->linger();
    });
  }

  /// Half-closes, then drops what the client still sends until it closes or kLingerAfterAnswer.
  void linger() {
    beast::error_code ignored;
    beast::get_lowest_layer(stream_).socket().shutdown(tcp::socket::shutdown_send, ignored);
    beast::get_lowest_layer(stream_).expires_after(kLingerAfterAnswer);
    drop_input();
  }

  void drop_input() {
    stream_.async_read_some(asio::buffer(scratch_), [self = this->shared_from_this()](beast::error_code ec, std::size_t) {
      if (!ec) self->drop_input();
    });
  }

  Stream stream_;
  std::shared_ptr<Shared> shared_;
  std::string peer_, address_;
  beast::flat_buffer buffer_;
  std::optional<http::request_parser<http::string_body>> parser_;
  std::array<char, 4096> scratch_{};
};

/// Resource exhaustion: accepting again at once would fail again at once.
bool out_of_resources(beast::error_code ec) {
  using boost::system::errc::errc_t;
  return ec == errc_t::too_many_files_open || ec == errc_t::too_many_files_open_in_system ||
         ec == errc_t::no_buffer_space || ec == errc_t::not_enough_memory;
}

}  // namespace

struct WsServer::Impl {
  std::shared_ptr<Shared> shared = std::make_shared<Shared>();
  std::unique_ptr<tcp::acceptor> acceptor;
  std::unique_ptr<asio::steady_timer> accept_backoff;
  std::thread io_thread;
  bool stopped = false;

  void accept() {
    acceptor->async_accept([this](beast::error_code ec, tcp::socket socket) {
      if (shared->stopping || ec == asio::error::operation_aborted) return;
      if (ec) return accept_later(ec);
      beast::error_code endpoint_ec;
      const tcp::endpoint remote = socket.remote_endpoint(endpoint_ec);
      if (endpoint_ec) {  // reset before we got to it
        log_transport("?", "accept", endpoint_ec);
        return accept();
      }
      std::string peer = text_of(remote), address = remote.address().to_string();
      // Small frames (commands, state) go out at once: without this Nagle holds a frame until
      // the peer's delayed ACK, up to 40 ms.
      beast::error_code nodelay_ec;
      socket.set_option(tcp::no_delay(true), nodelay_ec);
      PlainStream plain{beast::tcp_stream(std::move(socket)), shared->tls ? StreamUnits::kTlsRecords : StreamUnits::kBytes};
      if (!shared->tls) {
        std::make_shared<HttpSession<PlainStream>>(std::move(plain), shared, std::move(peer), std::move(address))->start();
      } else {
        auto tls = std::make_shared<TlsStream>(std::move(plain), *shared->tls);
        beast::get_lowest_layer(*tls).expires_after(seconds(shared->config.request_timeout_s));
        tls->async_handshake(asio::ssl::stream_base::server, [tls, s = shared, peer = std::move(peer),
                                                              address = std::move(address)](beast::error_code hec) mutable {
          // Not TLS, or refused: nothing to answer on a broken handshake.
          if (hec) return log_transport(peer, "tls handshake", hec);
          std::make_shared<HttpSession<TlsStream>>(std::move(*tls), s, std::move(peer), std::move(address))->start();
        });
      }
      accept();
    });
  }

  /// Every accept error is logged and the accept re-armed: after a short pause when descriptors
  /// or memory ran out (they come back as connections close), else almost at once.
  void accept_later(beast::error_code ec) {
    const bool exhausted = out_of_resources(ec);
    const auto pause = exhausted ? std::chrono::milliseconds(100) : std::chrono::milliseconds(10);
    log_line(exhausted ? LogLevel::kWarn : LogLevel::kInfo,
             "accept: " + ec.message() + "; accepting again in " + std::to_string(pause.count()) + " ms");
    accept_backoff->expires_after(pause);
    accept_backoff->async_wait([this](beast::error_code wait_ec) {
      if (wait_ec || shared->stopping) return;
      accept();
    });
  }
};

WsServer::WsServer(std::vector<std::string> sessions, MemberLinkFactory links, NetConfig config)
    : impl_(std::make_unique<Impl>()) {
  impl_->shared->config = std::move(config);
  impl_->shared->links = std::move(links);
  impl_->shared->limits = ConnectionLimits(impl_->shared->config.max_connections, impl_->shared->config.max_connections_per_address);
  impl_->shared->web.root = impl_->shared->config.web_root;
  impl_->shared->web.sessions = std::move(sessions);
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
  impl_->accept_backoff = std::make_unique<asio::steady_timer>(shared.ioc);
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
      impl_->accept_backoff->cancel();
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
  open.clear();
  // The loop has stopped for good: destroy what still waits in it (every handler, and with them
  // the connections), after the acceptor and timer that live outside it.
  impl_->acceptor.reset();
  impl_->accept_backoff.reset();
  shared->ioc.shutdown();
}

std::size_t WsServer::connections() const {
  std::lock_guard<std::mutex> lock(impl_->shared->mutex);
  return impl_->shared->connections.size();
}

}  // namespace flockxr::server
