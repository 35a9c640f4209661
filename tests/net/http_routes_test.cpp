#include "net/http_routes.hpp"

#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

using flockxr::server::content_type_of;
using flockxr::server::resolve_static;
using flockxr::server::route_get;
using flockxr::server::WebContent;
namespace fs = std::filesystem;

namespace {

/// A web root with an index and one asset, removed at the end of the test.
struct WebRoot {
  fs::path dir = fs::temp_directory_path() / ("flockxr-web-" + std::to_string(::getpid()));
  WebRoot() {
    fs::create_directories(dir / "assets");
    std::ofstream(dir / "index.html") << "<!doctype html><title>app</title>";
    std::ofstream(dir / "assets" / "app.js") << "console.log(1)";
  }
  ~WebRoot() { fs::remove_all(dir); }
};

}  // namespace

TEST_CASE("static paths stay inside the web root") {
  const fs::path root = "/srv/web";
  CHECK(resolve_static(root, "/") == root / "index.html");
  CHECK(resolve_static(root, "/assets/app.js?v=3#x") == root / "assets" / "app.js");
  CHECK(resolve_static(root, "/a/./b.js") == root / "a" / "b.js");
  CHECK(resolve_static(root, "/%61pp.js") == root / "app.js");
  CHECK(resolve_static(root, "/../etc/passwd").empty());
  CHECK(resolve_static(root, "/assets/%2e%2e/%2e%2e/etc/passwd").empty());
  CHECK(resolve_static(root, "/a\\..\\b").empty());
  CHECK(resolve_static(root, "/bad%zz").empty());
  CHECK(resolve_static(root, "/nul%00.js").empty());
  CHECK(resolve_static(root, "relative").empty());
  CHECK(resolve_static("", "/").empty());
}

TEST_CASE("content types by extension") {
  CHECK(content_type_of("a/index.html") == "text/html; charset=utf-8");
  CHECK(content_type_of("x.js") == "text/javascript; charset=utf-8");
  CHECK(content_type_of("x.css") == "text/css; charset=utf-8");
  CHECK(content_type_of("x.js.map") == "application/json");
  CHECK(content_type_of("x.bin") == "application/octet-stream");
}

TEST_CASE("GET routes: health, sessions, the built client and what is missing") {
  WebRoot web;
  const WebContent content{web.dir, {"paper", "lab \"2\""}};
  CHECK(route_get("/healthz", content).body == "ok\n");
  const auto sessions = route_get("/api/sessions", content);
  CHECK(sessions.content_type == "application/json");
  CHECK(sessions.body == "{\"sessions\":[\"paper\",\"lab \\\"2\\\"\"]}\n");
  const auto index = route_get("/?session=paper", content);
  CHECK(index.status == 200);
  CHECK(index.body.find("<title>app</title>") != std::string::npos);
  const auto script = route_get("/assets/app.js", content);
  CHECK(script.status == 200);
  CHECK(script.content_type == "text/javascript; charset=utf-8");
  CHECK(script.body == "console.log(1)");
  const auto missing = route_get("/assets/none.js", content);
  CHECK(missing.status == 404);
  CHECK(missing.body.find("/assets/none.js") != std::string::npos);
  CHECK(route_get("/%2e%2e/secret", content).status == 400);
  CHECK(route_get("/assets", content).status == 404);
}

TEST_CASE("without a built client the root is a status page that says how to build it") {
  const WebContent content{"/nonexistent/flockxr/dist", {"paper"}};
  const auto page = route_get("/", content);
  CHECK(page.status == 200);
  CHECK(page.body.find("scripts/build.sh") != std::string::npos);
  CHECK(route_get("/assets/app.js", content).status == 404);
  CHECK(route_get("/healthz", content).status == 200);
}
