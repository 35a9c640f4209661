#pragma once

#include "common/core/result.hpp"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace flockxr::server {

/// The addresses whose forwarding headers are believed: reverse proxies and ingresses in front
/// of the web edge. Each entry is an IP address ("10.0.0.7", "::1") or a network in CIDR
/// notation ("10.0.0.0/8", "fd00::/8"). Empty: no proxy is trusted and the socket's peer is the
/// client, whatever headers it sends.
class TrustedProxies {
 public:
  TrustedProxies() = default;
  /// Parses `entries`; an entry that is neither an address nor a network is an error that names it.
  static Result<TrustedProxies> parse(const std::vector<std::string>& entries);

  /// True when `address` (an IP address in text) is one of the trusted proxies.
  bool trusts(std::string_view address) const;
  bool empty() const { return networks_.empty(); }

 private:
  struct Network {
    bool v6 = false;
    std::vector<unsigned char> bytes;  ///< 4 or 16 bytes, network order
    unsigned prefix = 0;               ///< leading bits that must match
  };
  std::vector<Network> networks_;
};

/// The forwarding headers of one HTTP request, as sent (absent: nullopt).
struct ForwardingHeaders {
  std::optional<std::string_view> forwarded;        ///< RFC 7239 `Forwarded`
  std::optional<std::string_view> x_forwarded_for;  ///< the de-facto `X-Forwarded-For`
};

/// The client's address for the connection caps and the logs. When `peer` (the socket's remote
/// address) is a trusted proxy, the forwarding chain is walked from the nearest hop back: the
/// first address that is not a trusted proxy is the client (a client cannot forge its way past
/// a proxy that appends what it saw). `Forwarded` wins over `X-Forwarded-For` when both are
/// present. Obfuscated or unknown hops (`for=unknown`, `for=_hidden`), a malformed header, or a
/// chain of trusted proxies only end the walk at the last hop that was believed. An untrusted
/// peer is the client whatever it sends.
std::string client_address(std::string_view peer, const ForwardingHeaders& headers, const TrustedProxies& trusted);

}  // namespace flockxr::server
