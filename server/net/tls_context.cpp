#include "net/tls_context.hpp"

#include <openssl/bn.h>
#include <openssl/evp.h>
#include <openssl/pem.h>
#include <openssl/x509.h>
#include <openssl/x509v3.h>

#include <boost/asio/buffer.hpp>

#include <sstream>

namespace flockxr::server {
namespace {

namespace ssl = boost::asio::ssl;

/// "localhost,127.0.0.1" -> "DNS:localhost,IP:127.0.0.1".
std::string subject_alt_names(const std::string& names) {
  std::stringstream in(names);
  std::string name, out;
  while (std::getline(in, name, ',')) {
    if (name.empty()) continue;
    const bool ip = name.find_first_not_of("0123456789.:") == std::string::npos;
    if (!out.empty()) out += ',';
    out += ip ? "IP:" : "DNS:";
    out += name;
  }
  return out;
}

/// A fresh P-256 key and a self-signed certificate valid for a year, as PEM strings.
bool self_signed_pem(const std::string& names, std::string& cert_pem, std::string& key_pem, std::string& error) {
  EVP_PKEY* key = EVP_EC_gen("P-256");
  X509* cert = X509_new();
  bool ok = key != nullptr && cert != nullptr;
  if (ok) {
    // X.509 v3 (extensions such as subjectAltName need it: Chromium refuses a v1 certificate
    // with extensions as ERR_SSL_SERVER_CERT_BAD_FORMAT) and a random serial (browsers refuse
    // two certificates from one issuer with the same serial, and every start makes a new one).
    X509_set_version(cert, X509_VERSION_3);
    BIGNUM* serial = BN_new();
    ok = serial != nullptr && BN_rand(serial, 63, BN_RAND_TOP_ANY, BN_RAND_BOTTOM_ANY) == 1 &&
         BN_to_ASN1_INTEGER(serial, X509_get_serialNumber(cert)) != nullptr;
    BN_free(serial);
  }
  if (ok) {
    X509_gmtime_adj(X509_getm_notBefore(cert), 0);
    X509_gmtime_adj(X509_getm_notAfter(cert), 365L * 24 * 3600);
    X509_set_pubkey(cert, key);
    X509_NAME* subject = X509_get_subject_name(cert);
    X509_NAME_add_entry_by_txt(subject, "CN", MBSTRING_ASC, reinterpret_cast<const unsigned char*>("flockxr"), -1, -1, 0);
    X509_set_issuer_name(cert, subject);
    X509V3_CTX ctx;
    X509V3_set_ctx_nodb(&ctx);
    X509V3_set_ctx(&ctx, cert, cert, nullptr, nullptr, 0);
    const std::string san = subject_alt_names(names);
    X509_EXTENSION* ext = X509V3_EXT_conf_nid(nullptr, &ctx, NID_subject_alt_name, san.c_str());
    ok = ext != nullptr && X509_add_ext(cert, ext, -1) == 1;
    if (ext) X509_EXTENSION_free(ext);
    ok = ok && X509_sign(cert, key, EVP_sha256()) > 0;
  }
  if (ok) {
    BIO* c = BIO_new(BIO_s_mem());
    BIO* k = BIO_new(BIO_s_mem());
    ok = PEM_write_bio_X509(c, cert) == 1 && PEM_write_bio_PrivateKey(k, key, nullptr, nullptr, 0, nullptr, nullptr) == 1;
    char* data = nullptr;
    const long cn = BIO_get_mem_data(c, &data);
    cert_pem.assign(data, static_cast<std::size_t>(cn));
    const long kn = BIO_get_mem_data(k, &data);
    key_pem.assign(data, static_cast<std::size_t>(kn));
    BIO_free(c);
    BIO_free(k);
  }
  if (!ok) error = "cannot generate a self-signed certificate";
  X509_free(cert);
  EVP_PKEY_free(key);
  return ok;
}

}  // namespace

Result<std::shared_ptr<ssl::context>> make_tls_context(const TlsConfig& config) {
  auto ctx = std::make_shared<ssl::context>(ssl::context::tls_server);
  ctx->set_options(ssl::context::default_workarounds | ssl::context::no_sslv2 | ssl::context::no_sslv3 |
                   ssl::context::no_tlsv1 | ssl::context::no_tlsv1_1 | ssl::context::single_dh_use);
  boost::system::error_code ec;
  if (!config.certificate_file.empty() || !config.key_file.empty()) {
    ctx->use_certificate_chain_file(config.certificate_file, ec);
    if (ec) return io_error("TLS certificate " + config.certificate_file + ": " + ec.message());
    ctx->use_private_key_file(config.key_file, ssl::context::pem, ec);
    if (ec) return io_error("TLS key " + config.key_file + ": " + ec.message());
    return ctx;
  }
  if (!config.self_signed) return invalid_input("TLS is on but neither certificate files nor self_signed are given");
  std::string cert, key, error;
  if (!self_signed_pem(config.self_signed_names, cert, key, error)) return io_error(error);
  ctx->use_certificate_chain(boost::asio::buffer(cert), ec);
  if (!ec) ctx->use_private_key(boost::asio::buffer(key), ssl::context::pem, ec);
  if (ec) return io_error("self-signed TLS: " + ec.message());
  return ctx;
}

}  // namespace flockxr::server
