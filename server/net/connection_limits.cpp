#include "net/connection_limits.hpp"

namespace flockxr::server {

std::optional<std::string> ConnectionLimits::admit(const std::string& address) {
  if (max_total_ > 0 && total_ >= max_total_)
    return "the server has its maximum of " + std::to_string(max_total_) + " connections; try again later";
  std::size_t& mine = per_address_[address];
  if (max_per_address_ > 0 && mine >= max_per_address_) {
    if (mine == 0) per_address_.erase(address);
    return "the address " + address + " has its maximum of " + std::to_string(max_per_address_) +
           " connections; close one first";
  }
  ++mine;
  ++total_;
  return std::nullopt;
}

void ConnectionLimits::release(const std::string& address) {
  const auto found = per_address_.find(address);
  if (found == per_address_.end()) return;
  if (--found->second == 0) per_address_.erase(found);
  --total_;
}

std::size_t ConnectionLimits::from(const std::string& address) const {
  const auto found = per_address_.find(address);
  return found == per_address_.end() ? 0 : found->second;
}

}  // namespace flockxr::server
