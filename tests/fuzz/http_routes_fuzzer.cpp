// libFuzzer target: the HTTP GET router and static-file resolver (server/net/http_routes),
// request target to reply. Besides "no crash", it checks that no target reaches a file
// outside the web root: the scratch folder holds a secret beside the root (and a sibling
// folder whose name extends the root's), and no file served may be it.
#include "fuzz_workdir.hpp"
#include "net/http_routes.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <string_view>

using namespace flockxr::server;

namespace {

constexpr std::string_view kSecret = "flockxr-fuzz-secret-outside-the-root";

WebContent built, unbuilt;

void write(const std::filesystem::path& file, std::string_view text) {
  std::filesystem::create_directories(file.parent_path());
  std::ofstream(file, std::ios::binary) << text;
}

/// `file` lies inside `root` after "." and ".." are resolved lexically.
bool inside(const std::filesystem::path& root, const std::filesystem::path& file) {
  const auto r = root.lexically_normal(), f = file.lexically_normal();
  return std::mismatch(r.begin(), r.end(), f.begin(), f.end()).first == r.end();
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  const auto& dir = flockxr::fuzz::workdir("http-routes");
  built.root = dir / "web";
  built.sessions = {"paper", "lab \"two\"", "ctl\x01"};
  write(built.root / "index.html", "<!doctype html><title>index</title>");
  write(built.root / "assets" / "app.js", "export {};");
  write(dir / "secret.txt", kSecret);
  write(dir / "web-private" / "index.html", kSecret);
  unbuilt.root = dir / "not-built";
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view target(reinterpret_cast<const char*>(data), size);
  const auto file = resolve_static(built.root, target);
  if (!file.empty() && !inside(built.root, file)) std::abort();
  for (const WebContent* content : {&built, &unbuilt}) {
    const HttpReply reply = route_get(target, *content);
    if (reply.status < 200 || reply.status > 599) std::abort();
    // Refusals echo the path they refuse; a served file must never be the secret.
    if (reply.status == 200 && reply.body.find(kSecret) != std::string::npos) std::abort();
  }
  return 0;
}
