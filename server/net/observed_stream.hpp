#pragma once

// Included only by ws_server.cpp (Beast stays in one translation unit).
#include "net/read_boundary.hpp"

#include <boost/asio/associated_executor.hpp>
#include <boost/asio/bind_executor.hpp>
#include <boost/asio/buffer.hpp>
#include <boost/asio/post.hpp>
#include <boost/beast/core/error.hpp>
#include <boost/beast/core/role.hpp>
#include <boost/beast/core/stream_traits.hpp>
#include <boost/beast/websocket/teardown.hpp>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>
#include <utility>
#include <vector>

namespace flockxr::server {

/// A layer over a stream (TCP, or TLS over TCP) that passes everything through, calls
/// `on_bytes` whenever a read brought bytes, and never reads past the end of the current unit
/// of its ReadBoundary. Under TLS (records) and under the WebSocket (frames) this means that
/// the layer above never holds bytes of the next unit when it finishes one: those bytes come
/// out of a later read, after the frame before them ended, and start their frame's deadline
/// (see ws_server.cpp) even when they arrived in the same packet as the end of that frame, or
/// trickle in too slowly for the layers above to see anything. Bytes a layer below already
/// read past what it needed (the HTTP parser's look-ahead after an upgrade request) are given
/// back with `unread` and come out first, under the same boundary.
template <class Next>
class ObservedStream {
 public:
  using next_layer_type = Next;
  using lowest_layer_type = boost::beast::lowest_layer_type<Next>;  ///< for asio's ssl::stream above
  using executor_type = typename Next::executor_type;

  explicit ObservedStream(Next&& next, StreamUnits units = StreamUnits::kBytes)
      : next_(std::move(next)), boundary_(units) {}

  executor_type get_executor() noexcept { return next_.get_executor(); }
  Next& next_layer() noexcept { return next_; }
  const Next& next_layer() const noexcept { return next_; }
  lowest_layer_type& lowest_layer() noexcept { return boost::beast::get_lowest_layer(next_); }
  const lowest_layer_type& lowest_layer() const noexcept { return boost::beast::get_lowest_layer(next_); }

  /// Called (on the io thread) after each read that returned at least one byte; empty: none.
  void on_bytes(std::function<void()> callback) { on_bytes_ = std::move(callback); }

  /// `bytes` are read before anything from the next layer (bytes that arrived with the upgrade
  /// request, which a client may send before the 101).
  void unread(std::span<const std::uint8_t> bytes) { early_.insert(early_.end(), bytes.begin(), bytes.end()); }

  template <class MutableBuffers, class Handler>
  void async_read_some(const MutableBuffers& buffers, Handler&& handler) {
    auto executor = boost::asio::get_associated_executor(handler, next_.get_executor());
    const boost::asio::mutable_buffer limited = limit(buffers);
    if (early_offset_ < early_.size() && limited.size() > 0) {
      const std::size_t n = take_early(limited);
      boost::asio::post(executor, [n, h = std::forward<Handler>(handler)]() mutable { std::move(h)(boost::beast::error_code{}, n); });
      return;
    }
    next_.async_read_some(limited, boost::asio::bind_executor(executor, [this, limited, h = std::forward<Handler>(handler)](
                                                                            boost::beast::error_code ec, std::size_t n) mutable {
                            took(limited, n);
                            std::move(h)(ec, n);
                          }));
  }

  template <class ConstBuffers, class Handler>
  void async_write_some(const ConstBuffers& buffers, Handler&& handler) {
    next_.async_write_some(buffers, std::forward<Handler>(handler));
  }

  template <class MutableBuffers>
  std::size_t read_some(const MutableBuffers& buffers, boost::beast::error_code& ec) {
    const boost::asio::mutable_buffer limited = limit(buffers);
    if (early_offset_ < early_.size() && limited.size() > 0) {
      ec = {};
      return take_early(limited);
    }
    const std::size_t n = next_.read_some(limited, ec);
    took(limited, n);
    return n;
  }

  template <class ConstBuffers>
  std::size_t write_some(const ConstBuffers& buffers, boost::beast::error_code& ec) {
    return next_.write_some(buffers, ec);
  }

 private:
  /// The first buffer of `buffers` that has room, cut to what the boundary allows (a read may
  /// always fill less than it is given).
  template <class MutableBuffers>
  boost::asio::mutable_buffer limit(const MutableBuffers& buffers) const {
    for (auto it = boost::asio::buffer_sequence_begin(buffers); it != boost::asio::buffer_sequence_end(buffers); ++it) {
      const boost::asio::mutable_buffer piece(*it);
      if (piece.size() > 0) return boost::asio::buffer(piece, boundary_.limit(piece.size()));
    }
    return {};
  }

  /// Copies what fits of the unread bytes into `buffer`, as a read; returns how many.
  std::size_t take_early(const boost::asio::mutable_buffer& buffer) {
    const std::size_t n = std::min(buffer.size(), early_.size() - early_offset_);
    boost::asio::buffer_copy(buffer, boost::asio::buffer(early_.data() + early_offset_, n));
    early_offset_ += n;
    if (early_offset_ == early_.size()) {
      early_.clear();
      early_.shrink_to_fit();
      early_offset_ = 0;
    }
    took(buffer, n);
    return n;
  }

  /// The first `n` bytes of `buffer` were read: the boundary follows them, then on_bytes.
  void took(const boost::asio::mutable_buffer& buffer, std::size_t n) {
    if (n == 0) return;
    boundary_.advance(std::span(static_cast<const std::uint8_t*>(buffer.data()), n));
    if (on_bytes_) on_bytes_();
  }

  Next next_;
  ReadBoundary boundary_;
  std::function<void()> on_bytes_;
  std::vector<std::uint8_t> early_;  ///< given back by unread, not read yet from early_offset_ on
  std::size_t early_offset_ = 0;
};

/// The WebSocket close of an observed stream is its next layer's.
template <class Next>
void teardown(boost::beast::role_type role, ObservedStream<Next>& stream, boost::beast::error_code& ec) {
  using boost::beast::websocket::teardown;
  teardown(role, stream.next_layer(), ec);
}

template <class Next, class Handler>
void async_teardown(boost::beast::role_type role, ObservedStream<Next>& stream, Handler&& handler) {
  using boost::beast::websocket::async_teardown;
  async_teardown(role, stream.next_layer(), std::forward<Handler>(handler));
}

}  // namespace flockxr::server
