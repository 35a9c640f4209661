#pragma once

// The ClientSocket a connection's member link writes to.

#include "net/detail/server_state.hpp"

#include <memory>
#include <string>
#include <utility>

namespace flockxr::server::detail {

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

}  // namespace flockxr::server::detail
