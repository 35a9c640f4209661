#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace flockxr::server {

/// What the HTTP side serves besides /ws.
struct WebContent {
  /// The built web client (webxr/dist); empty or missing: a status page instead.
  std::filesystem::path root;
  /// The session names, for GET /api/sessions.
  std::vector<std::string> sessions;
};

/// One HTTP answer: status code, content type and body.
struct HttpReply {
  int status = 200;
  std::string content_type = "text/plain";
  std::string body;
};

/// The content type of a file by its extension (application/octet-stream when unknown).
std::string_view content_type_of(const std::filesystem::path& file);

/// The file under `root` that a request target names, or empty when it names none or tries
/// to leave the root ("..", percent-encoded or not, backslashes, NUL). "/" names index.html;
/// the query and fragment are ignored.
std::filesystem::path resolve_static(const std::filesystem::path& root, std::string_view target);

/// Answers GET requests: /healthz, /api/sessions (JSON), and the web client's files (or a
/// status page when it is not built). Never throws; a missing file is a 404 with the path.
HttpReply route_get(std::string_view target, const WebContent& content);

}  // namespace flockxr::server
