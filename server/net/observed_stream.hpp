#pragma once

// Included only by ws_server.cpp (Beast stays in one translation unit).
#include <boost/asio/associated_executor.hpp>
#include <boost/asio/bind_executor.hpp>
#include <boost/beast/core/error.hpp>
#include <boost/beast/core/role.hpp>
#include <boost/beast/core/tcp_stream.hpp>
#include <boost/beast/websocket/teardown.hpp>

#include <cstddef>
#include <functional>
#include <utility>

namespace flockxr::server {

/// A layer over a TCP stream that passes everything through and calls `on_bytes` whenever a
/// read brought bytes: the first bytes of a WebSocket frame start its deadline (see
/// ws_server.cpp) even when they trickle in too slowly for the layers above to see anything
/// (the TLS records and the frame parser).
class ObservedStream {
 public:
  using Next = boost::beast::tcp_stream;
  using next_layer_type = Next;
  using lowest_layer_type = Next::socket_type;  ///< for asio's ssl::stream above
  using executor_type = Next::executor_type;

  explicit ObservedStream(Next&& next) : next_(std::move(next)) {}

  executor_type get_executor() noexcept { return next_.get_executor(); }
  Next& next_layer() noexcept { return next_; }
  const Next& next_layer() const noexcept { return next_; }
  lowest_layer_type& lowest_layer() noexcept { return next_.socket(); }
  const lowest_layer_type& lowest_layer() const noexcept { return next_.socket(); }

  /// Called (on the io thread) after each read that returned at least one byte; empty: none.
  void on_bytes(std::function<void()> callback) { on_bytes_ = std::move(callback); }

  template <class MutableBuffers, class Handler>
  void async_read_some(const MutableBuffers& buffers, Handler&& handler) {
    auto executor = boost::asio::get_associated_executor(handler, next_.get_executor());
    next_.async_read_some(buffers, boost::asio::bind_executor(executor, [this, h = std::forward<Handler>(handler)](
                                                                            boost::beast::error_code ec, std::size_t n) mutable {
                            if (n > 0 && on_bytes_) on_bytes_();
                            std::move(h)(ec, n);
                          }));
  }

  template <class ConstBuffers, class Handler>
  void async_write_some(const ConstBuffers& buffers, Handler&& handler) {
    next_.async_write_some(buffers, std::forward<Handler>(handler));
  }

  template <class MutableBuffers>
  std::size_t read_some(const MutableBuffers& buffers, boost::beast::error_code& ec) {
    const std::size_t n = next_.read_some(buffers, ec);
    if (n > 0 && on_bytes_) on_bytes_();
    return n;
  }

  template <class ConstBuffers>
  std::size_t write_some(const ConstBuffers& buffers, boost::beast::error_code& ec) {
    return next_.write_some(buffers, ec);
  }

 private:
  Next next_;
  std::function<void()> on_bytes_;
};

/// The WebSocket close of an observed stream is its next layer's.
inline void teardown(boost::beast::role_type role, ObservedStream& stream, boost::beast::error_code& ec) {
  using boost::beast::websocket::teardown;
  teardown(role, stream.next_layer(), ec);
}

template <class Handler>
void async_teardown(boost::beast::role_type role, ObservedStream& stream, Handler&& handler) {
  using boost::beast::websocket::async_teardown;
  async_teardown(role, stream.next_layer(), std::forward<Handler>(handler));
}

}  // namespace flockxr::server
