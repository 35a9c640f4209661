#include "net/client_address.hpp"

#include <arpa/inet.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>

namespace flockxr::server {
namespace {

/// An IP address in network byte order (4 or 16 bytes), or none when `text` is not one.
std::optional<std::vector<unsigned char>> address_bytes(std::string_view text) {
  const std::string s(text);
  std::array<unsigned char, 16> buffer{};
  if (inet_pton(AF_INET, s.c_str(), buffer.data()) == 1) return std::vector<unsigned char>(buffer.begin(), buffer.begin() + 4);
  if (inet_pton(AF_INET6, s.c_str(), buffer.data()) == 1) return std::vector<unsigned char>(buffer.begin(), buffer.end());
  return std::nullopt;
}

/// The canonical text of an address (lower case, shortest IPv6 form), so that one client is
/// one key of the connection caps however a proxy spelled it.
std::string canonical(const std::vector<unsigned char>& bytes) {
  std::array<char, INET6_ADDRSTRLEN> text{};
  inet_ntop(bytes.size() == 4 ? AF_INET : AF_INET6, bytes.data(), text.data(), text.size());
  return text.data();
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

/// Splits `s` at `separator`, outside double quotes.
std::vector<std::string_view> split(std::string_view s, char separator) {
  std::vector<std::string_view> parts;
  bool quoted = false;
  std::size_t start = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '"') quoted = !quoted;
    if (s[i] == separator && !quoted) {
      parts.push_back(trim(s.substr(start, i - start)));
      start = i + 1;
    }
  }
  parts.push_back(trim(s.substr(start)));
  return parts;
}

/// The address of one hop ("192.0.2.1", "192.0.2.1:4711", "[2001:db8::1]:4711", "2001:db8::1"),
/// quotes removed; none for an obfuscated or unknown hop or anything that is not an address.
std::optional<std::vector<unsigned char>> hop_address(std::string_view hop) {
  if (hop.size() >= 2 && hop.front() == '"' && hop.back() == '"') hop = hop.substr(1, hop.size() - 2);
  if (!hop.empty() && hop.front() == '[') {
    const auto close = hop.find(']');
    if (close == std::string_view::npos) return std::nullopt;
    const auto rest = hop.substr(close + 1);
    if (!rest.empty() && rest.front() != ':') return std::nullopt;
    hop = hop.substr(1, close - 1);
  } else if (std::count(hop.begin(), hop.end(), ':') == 1) {
    hop = hop.substr(0, hop.find(':'));  // IPv4 with a port
  }
  return address_bytes(hop);
}

/// The hops of a Forwarded header (the `for=` of each element), nearest last; an element
/// without `for=` is an unknown hop.
std::vector<std::string_view> forwarded_hops(std::string_view header) {
  std::vector<std::string_view> hops;
  for (const auto element : split(header, ',')) {
    std::string_view found = "unknown";
    for (const auto pair : split(element, ';')) {
      const auto eq = pair.find('=');
      if (eq == std::string_view::npos) continue;
      std::string name(trim(pair.substr(0, eq)));
      std::transform(name.begin(), name.end(), name.begin(), [](unsigned char c) { return std::tolower(c); });
      if (name == "for") found = trim(pair.substr(eq + 1));
    }
    hops.push_back(found);
  }
  return hops;
}

bool matches(const std::vector<unsigned char>& address, const std::vector<unsigned char>& network, unsigned prefix) {
  if (address.size() != network.size()) return false;
  for (unsigned bit = 0; bit < prefix; bit += 8) {
    const unsigned bits = std::min(8u, prefix - bit);
    const unsigned char mask = static_cast<unsigned char>(0xFF << (8 - bits));
    if ((address[bit / 8] & mask) != (network[bit / 8] & mask)) return false;
  }
  return true;
}

}  // namespace

Result<TrustedProxies> TrustedProxies::parse(const std::vector<std::string>& entries) {
  TrustedProxies out;
  for (const auto& entry : entries) {
    const auto slash = entry.find('/');
    const auto bytes = address_bytes(std::string_view(entry).substr(0, slash));
    if (!bytes) return invalid_input("trusted proxy '" + entry + "' is neither an IP address nor a network (10.0.0.0/8)");
    const unsigned width = static_cast<unsigned>(bytes->size() * 8);
    unsigned prefix = width;
    if (slash != std::string::npos) {
      const std::string_view digits = std::string_view(entry).substr(slash + 1);
      const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), prefix);
      if (ec != std::errc() || end != digits.data() + digits.size() || digits.empty() || prefix > width)
        return invalid_input("trusted proxy '" + entry + "': the prefix length must be 0 to " + std::to_string(width));
    }
    out.networks_.push_back({bytes->size() == 16, *bytes, prefix});
  }
  return out;
}

bool TrustedProxies::trusts(std::string_view address) const {
  const auto bytes = address_bytes(address);
  if (!bytes) return false;
  return std::any_of(networks_.begin(), networks_.end(), [&](const Network& n) { return matches(*bytes, n.bytes, n.prefix); });
}

std::string client_address(std::string_view peer, const ForwardingHeaders& headers, const TrustedProxies& trusted) {
  auto current = address_bytes(peer);
  if (!current) return std::string(peer);
  std::string client = canonical(*current);
  if (!trusted.trusts(client)) return client;
  std::vector<std::string_view> hops;
  if (headers.forwarded)
    hops = forwarded_hops(*headers.forwarded);
  else if (headers.x_forwarded_for)
    hops = split(*headers.x_forwarded_for, ',');
  for (auto hop = hops.rbegin(); hop != hops.rend(); ++hop) {
    const auto bytes = hop_address(*hop);
    if (!bytes) return client;  // unknown, obfuscated or malformed: the last hop believed
    client = canonical(*bytes);
    if (!trusted.trusts(client)) return client;
  }
  return client;
}

}  // namespace flockxr::server
