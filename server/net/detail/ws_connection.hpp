#pragma once

// One browser's WebSocket connection (plain or TLS): the edge's checks on every client frame,
// the deadlines, the send queue and the close.

#include "net/detail/server_state.hpp"
#include "net/frame_queue.hpp"
#include "protocol/codec.hpp"

#include <boost/beast/websocket/ssl.hpp>

#include <chrono>
#include <optional>
#include <span>
#include <sstream>

namespace flockxr::server::detail {

/// After close_with: the close handshake gets this long, then the socket is closed regardless.
constexpr auto kCloseGrace = std::chrono::seconds(1);

inline std::string seconds_text(double s) {
  std::ostringstream out;
  out << s << " s";
  return out.str();
}

/// The WebSocket close code that goes with an Error code.
inline websocket::close_code close_code_of(protocol::ErrorCode code) {
  switch (code) {
    case protocol::ErrorCode::kServerShutdown: return websocket::close_code::going_away;
    case protocol::ErrorCode::kOversized: return websocket::close_code::too_big;
    case protocol::ErrorCode::kInternal: return websocket::close_code::internal_error;
    default: return websocket::close_code::policy_error;
  }
}

inline FrameClass class_of(protocol::ServerMessage m) {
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

}  // namespace flockxr::server::detail
