#include "ws_client.hpp"

#include "protocol/codec.hpp"

#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/websocket.hpp>

namespace flockxr::client {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace websocket = beast::websocket;
using tcp = asio::ip::tcp;

struct WsClient::Impl {
  asio::io_context ioc;
  websocket::stream<beast::tcp_stream> ws{ioc};
  beast::flat_buffer buffer;
  bool open = false;
  bool reading = false;
  std::optional<std::vector<std::uint8_t>> ready;
};

WsClient::WsClient() : impl_(std::make_unique<Impl>()) {}
WsClient::~WsClient() { close(); }

std::string WsClient::connect(const std::string& host, unsigned short port, const std::string& path) {
  beast::error_code ec;
  tcp::resolver resolver(impl_->ioc);
  const auto endpoints = resolver.resolve(host, std::to_string(port), ec);
  if (ec) return "cannot resolve " + host + ": " + ec.message();
  beast::get_lowest_layer(impl_->ws).expires_after(std::chrono::seconds(5));
  beast::get_lowest_layer(impl_->ws).connect(endpoints, ec);
  if (ec) return "cannot connect to " + host + ":" + std::to_string(port) + ": " + ec.message();
  beast::get_lowest_layer(impl_->ws).expires_never();
  impl_->ws.handshake(host + ":" + std::to_string(port), path, ec);
  if (ec) return "WebSocket handshake failed: " + ec.message();
  impl_->ws.binary(true);
  impl_->open = true;
  return {};
}

std::string WsClient::send(const std::vector<std::uint8_t>& bytes) {
  if (!impl_->open) return "not connected";
  beast::error_code ec;
  impl_->ws.write(asio::buffer(bytes), ec);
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
    impl_->ws.async_read(impl_->buffer, [this](beast::error_code ec, std::size_t) {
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
  beast::get_lowest_layer(impl_->ws).socket().close(ec);
}

}  // namespace flockxr::client
