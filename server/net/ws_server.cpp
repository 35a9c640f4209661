// The listener: accepts, starts TLS when configured, hands each connection to an HttpSession;
// stops them all. Every Beast template of the transport is instantiated here (net/detail/), in
// this one translation unit.
#include "net/ws_server.hpp"

#include "net/detail/http_session.hpp"
#include "net/detail/server_state.hpp"
#include "net/tls_context.hpp"

#include <chrono>
#include <thread>

namespace flockxr::server {

using namespace detail;

namespace {

std::string text_of(const tcp::endpoint& e) {
  const auto a = e.address();
  return (a.is_v6() ? "[" + a.to_string() + "]" : a.to_string()) + ":" + std::to_string(e.port());
}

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

Result<unsigned short> WsServer::start() {
  auto& shared = *impl_->shared;
  if (shared.config.tls.enabled) {
    auto ctx = make_tls_context(shared.config.tls);
    if (!ctx) return ctx.error();
    shared.tls = std::move(*ctx);
  }
  beast::error_code ec;
  const auto address = asio::ip::make_address(shared.config.address, ec);
  if (ec) return invalid_input("invalid address '" + shared.config.address + "': " + ec.message());
  impl_->acceptor = std::make_unique<tcp::acceptor>(shared.ioc);
  impl_->accept_backoff = std::make_unique<asio::steady_timer>(shared.ioc);
  const tcp::endpoint endpoint(address, shared.config.port);
  impl_->acceptor->open(endpoint.protocol(), ec);
  if (!ec) impl_->acceptor->set_option(asio::socket_base::reuse_address(true), ec);
  if (!ec) impl_->acceptor->bind(endpoint, ec);
  if (!ec) impl_->acceptor->listen(asio::socket_base::max_listen_connections, ec);
  if (ec) return io_error("cannot listen on " + shared.config.address + ":" + std::to_string(shared.config.port) + ": " + ec.message());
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
