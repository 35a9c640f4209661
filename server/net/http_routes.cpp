#include "net/http_routes.hpp"

#include <fstream>
#include <optional>
#include <sstream>
#include <system_error>

namespace flockxr::server {
namespace {

std::optional<std::string> percent_decode(std::string_view in) {
  std::string out;
  out.reserve(in.size());
  for (std::size_t i = 0; i < in.size(); ++i) {
    if (in[i] != '%') {
      out.push_back(in[i]);
      continue;
    }
    if (i + 2 >= in.size()) return std::nullopt;
    const auto hex = [](char c) -> int {
      if (c >= '0' && c <= '9') return c - '0';
      if (c >= 'a' && c <= 'f') return c - 'a' + 10;
      if (c >= 'A' && c <= 'F') return c - 'A' + 10;
      return -1;
    };
    const int hi = hex(in[i + 1]), lo = hex(in[i + 2]);
    if (hi < 0 || lo < 0) return std::nullopt;
    out.push_back(static_cast<char>(hi * 16 + lo));
    i += 2;
  }
  return out;
}

std::string json_string(std::string_view s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') out.push_back('\\');
    if (static_cast<unsigned char>(c) < 0x20) continue;
    out.push_back(c);
  }
  return out + "\"";
}

HttpReply status_page(const WebContent& content) {
  return {200, "text/html",
          "<!doctype html><title>FlockXR</title><h1>FlockXR server</h1>"
          "<p>The sessions run, but the web client is not built (looked in <code>" +
              content.root.string() +
              "</code>): run <code>scripts/build.sh</code>. Clients connect to <code>/ws</code> "
              "(binary flatbuffers, see docs/PROTOCOL.md).</p>\n"};
}

}  // namespace

std::string_view content_type_of(const std::filesystem::path& file) {
  const std::string ext = file.extension().string();
  if (ext == ".html") return "text/html; charset=utf-8";
  if (ext == ".js" || ext == ".mjs") return "text/javascript; charset=utf-8";
  if (ext == ".css") return "text/css; charset=utf-8";
  if (ext == ".json" || ext == ".map") return "application/json";
  if (ext == ".svg") return "image/svg+xml";
  if (ext == ".png") return "image/png";
  if (ext == ".ico") return "image/x-icon";
  if (ext == ".wasm") return "application/wasm";
  if (ext == ".glb") return "model/gltf-binary";
  return "application/octet-stream";
}

std::filesystem::path resolve_static(const std::filesystem::path& root, std::string_view target) {
  if (root.empty()) return {};
  const std::string_view path = target.substr(0, target.find_first_of("?#"));
  if (path.empty() || path.front() != '/') return {};
  const auto decoded = percent_decode(path);
  if (!decoded) return {};
  std::filesystem::path relative;
  std::string segment;
  std::istringstream parts(decoded->substr(1));
  while (std::getline(parts, segment, '/')) {
    if (segment.empty() || segment == ".") continue;
    if (segment == ".." || segment.find('\\') != std::string::npos || segment.find('\0') != std::string::npos) return {};
    relative /= segment;
  }
  if (relative.empty()) relative = "index.html";
  return root / relative;
}

HttpReply route_get(std::string_view target, const WebContent& content) {
  const std::string_view path = target.substr(0, target.find_first_of("?#"));
  if (path == "/healthz") return {200, "text/plain", "ok\n"};
  if (path == "/api/sessions") {
    std::string body = "{\"sessions\":[";
    for (std::size_t i = 0; i < content.sessions.size(); ++i) {
      if (i > 0) body += ',';
      body += json_string(content.sessions[i]);
    }
    body += "]}\n";
    return {200, "application/json", std::move(body)};
  }
  std::error_code ec;
  const bool built = !content.root.empty() && std::filesystem::is_regular_file(content.root / "index.html", ec);
  if (!built) {
    if (path == "/" || path == "/index.html") return status_page(content);
    return {404, "text/plain", "not found: the web client is not built\n"};
  }
  const std::filesystem::path file = resolve_static(content.root, target);
  if (file.empty()) return {400, "text/plain", "bad path: " + std::string(path) + "\n"};
  if (!std::filesystem::is_regular_file(file, ec)) return {404, "text/plain", "not found: " + std::string(path) + "\n"};
  std::ifstream in(file, std::ios::binary);
  std::ostringstream body;
  body << in.rdbuf();
  if (in.bad()) return {500, "text/plain", "cannot read " + std::string(path) + "\n"};
  return {200, std::string(content_type_of(file)), body.str()};
}

}  // namespace flockxr::server
