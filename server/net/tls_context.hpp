#pragma once

#include "common/core/result.hpp"

#include <boost/asio/ssl/context.hpp>

#include <memory>
#include <string>

namespace flockxr::server {

/// TLS for https and wss (a headset's browser allows WebXR only on a secure origin).
struct TlsConfig {
  bool enabled = false;
  std::string certificate_file;  ///< PEM certificate chain
  std::string key_file;          ///< PEM private key
  /// Without files: generate a self-signed certificate at start (browsers ask once to trust it).
  bool self_signed = false;
  /// Names the self-signed certificate is valid for (subjectAltName), comma-separated.
  std::string self_signed_names = "localhost,127.0.0.1";
};

/// A server TLS context (TLS 1.2 or newer) from the files, or self-signed; or why it failed
/// (kIo: a file cannot be read or used; kInvalidInput: neither files nor self_signed given).
Result<std::shared_ptr<boost::asio::ssl::context>> make_tls_context(const TlsConfig& config);

}  // namespace flockxr::server
