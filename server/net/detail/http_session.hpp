#pragma once

// One HTTP exchange (plain or TLS): the pages and the API, or the upgrade to a WebSocket
// connection with its member link.

#include "net/detail/posting_socket.hpp"
#include "net/detail/server_state.hpp"
#include "net/detail/ws_connection.hpp"
#include "net/web_security.hpp"

#include <array>
#include <optional>
#include <span>

namespace flockxr::server::detail {

/// After an HTTP answer: unread request bytes are read and dropped this long, so that closing
/// does not reset the connection before the client read the answer.
constexpr auto kLingerAfterAnswer = std::chrono::seconds(2);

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

}  // namespace flockxr::server::detail
