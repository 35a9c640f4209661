#pragma once

#include <cstddef>
#include <map>
#include <optional>
#include <string>

namespace flockxr::server {

/// Counts open WebSocket connections, in all and per remote address, against two caps. Used
/// from one thread (the io thread).
class ConnectionLimits {
 public:
  /// `max_total`, `max_per_address`: connections; 0 means no cap.
  ConnectionLimits(std::size_t max_total, std::size_t max_per_address)
      : max_total_(max_total), max_per_address_(max_per_address) {}

  /// Counts a new connection from `address` (an IP address in text), or says which cap refuses it.
  std::optional<std::string> admit(const std::string& address);
  /// Forgets one connection from `address` that admit() counted.
  void release(const std::string& address);

  std::size_t total() const { return total_; }
  std::size_t from(const std::string& address) const;

 private:
  std::size_t max_total_, max_per_address_;
  std::size_t total_ = 0;
  std::map<std::string, std::size_t> per_address_;
};

}  // namespace flockxr::server
