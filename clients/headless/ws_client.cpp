#include "ws_client.hpp"

#include "protocol/codec.hpp"

#include <boost/asio.hpp>
#include <boost/asio/ssl.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/ssl.hpp>
#include <boost/beast/websocket.hpp>
#include <boost/beast/websocket/ssl.hpp>

#include <variant>

namespace flockxr::client {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace websocket = beast::websocket;
using tcp = asio::ip::tcp;

using PlainWs = websocket::stream<beast::tcp_stream>;
using TlsWs = websocket::stream<beast::ssl_stream<beast::tcp_stream>>;

struct WsClient::Impl {
  asio::io_context ioc;
  asio::ssl::context tls_context{asio::ssl::context::tls_client};
  std::variant<std::monostate, std::unique_ptr<PlainWs>, std::unique_ptr<TlsWs>> ws;
  beast::flat_buffer buffer;
  bool open = false;
  bool reading = false;
  std::optional<std::vector<std::uint8_t>> ready;

  template <class F>
  void with_ws(F&& f) {
    if (auto* p = std::get_if<std::unique_ptr<PlainWs>>(&ws)) f(**p);
    else if (auto* t = std::get_if<std::unique_ptr<TlsWs>>(&ws)) f(**t);
  }
};

WsClient::WsClient() : impl_(std::make_unique<Impl>()) { impl_->tls_context.set_verify_mode(asio::ssl::verify_none); }
WsClient::~WsClient() { close(); }

Result<void> WsClient::connect(const std::string& host, unsigned short port, const std::string& path, bool tls) {
  beast::error_code ec;
  tcp::resolver resolver(impl_->ioc);
  const auto endpoints = resolver.resolve(host, std::to_string(port), ec);
  if (ec) return io_error("cannot resolve " + host + ": " + ec.message());
  if (tls) impl_->ws = std::make_unique<TlsWs>(impl_->ioc, impl_->tls_context);
  else impl_->ws = std::make_unique<PlainWs>(impl_->ioc);
  std::string error;
  impl_->with_ws([&](auto& ws) {
    auto& tcp_layer = beast::get_lowest_layer(ws);
    tcp_layer.expires_after(std::chrono::seconds(5));
    tcp_layer.connect(endpoints, ec);
    if (ec) {
      error = "cannot connect to " + host + ":" + std::to_string(port) + ": " + ec.message();
      return;
    }
    tcp_layer.socket().set_option(tcp::no_delay(true), ec);  // commands leave at once (no Nagle)
    if constexpr (std::is_same_v<std::decay_t<decltype(ws)>, TlsWs>) {
      ws.next_layer().handshake(asio::ssl::stream_base::client, ec);
      if (ec) {
        error = "TLS handshake failed: " + ec.message();
        return;
      }
    }
    tcp_layer.expires_never();
    ws.handshake(host + ":" + std::to_string(port), path, ec);
    if (ec) {
      error = "WebSocket handshake failed: " + ec.message();
      // A refused upgrade is an HTTP answer (a websocket error); a reset, an end of stream or
      // an answer that is not HTTP is what a TLS server gives a plain request.
      if (!tls && ec.category() != make_error_code(websocket::error::upgrade_declined).category())
        error += " (the server may speak TLS: try --tls for wss://)";
      return;
    }
    ws.binary(true);
  });
  if (!error.empty()) return io_error(error);
  impl_->open = true;
  return {};
}

std::string WsClient::send(const std::vector<std::uint8_t>& bytes) {
  if (!impl_->open) return "not connected";
  beast::error_code ec;
  impl_->with_ws([&](auto& ws) { ws.write(asio::buffer(bytes), ec); });
  if (ec) {
    impl_->open = false;
    return "write failed: " + ec.message();
  }
  return {};
}

std::string WsClient::send(const protocol::ClientMessage& message) { return send(*protocol::encode_client(message)); }

std::optional<std::vector<std::uint8_t>> WsClient::receive(std::chrono::milliseconds timeout) {
  if (!impl_->open && !impl_->reading) return std::nullopt;
  if (!impl_->reading) {
    impl_->reading = true;
    impl_->with_ws([this](auto& ws) {
      ws.async_read(impl_->buffer, [this](beast::error_code ec, std::size_t) {
        impl_->reading = false;
        if (ec) {
          impl_->open = false;
          return;
        }
        const auto data = impl_->buffer.cdata();
        const auto* p = static_cast<const std::uint8_t*>(data.data());
        impl_->ready.emplace(p, p + data.size());
        impl_->buffer.consume(impl_->buffer.size());
      });
    });
  }
  impl_->ioc.restart();
  impl_->ioc.run_for(timeout);
  if (!impl_->ready) return std::nullopt;
  auto out = std::move(impl_->ready);
  impl_->ready.reset();
  return out;
}

bool WsClient::closed() const { return !impl_->open && !impl_->reading; }

void WsClient::close() {
  if (!impl_->open) return;
  impl_->open = false;
  beast::error_code ec;
  impl_->with_ws([&](auto& ws) { beast::get_lowest_layer(ws).socket().close(ec); });
}

}  // namespace flockxr::client
