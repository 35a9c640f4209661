// flockxr_dds_tap_dump <domain> <out dir>: runs tap_fixture.hpp's exchange on a loopback DDS
// domain and writes what the link's tap saw, for ros2_cdr_decode_test.mjs to decode outside
// FlockXR: <out>/<n>.cdr (the sample's bytes, header included), <out>/<pkg>_msg_<Type>.msg
// (ros2msg_definition of each type seen) and <out>/samples.json
//   {"samples": [{"drone_id", "topic", "type", "outgoing", "unix_ns" (a string), "cdr"}],
//    "definitions": {"<type>": "<file>"}}
// Exits 0 once written; 1 with the reason on stderr.
#include "dds/ros2_definitions.hpp"
#include "tap_fixture.hpp"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <string>

using namespace flockxr;

namespace {

Result<void> write_file(const std::string& path, const void* data, std::size_t size) {
  std::ofstream out(path, std::ios::binary);
  out.write(static_cast<const char*>(data), static_cast<std::streamsize>(size));
  out.close();
  if (!out) return io_error("cannot write " + path);
  return {};
}

/// A JSON string of `s` (the names here are ROS 2 names: no control characters).
std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

Result<void> dump(const std::vector<dds::LinkSample>& samples, const std::string& dir) {
  std::map<std::string, std::string> definitions;  // type -> file
  std::string json = "{\"samples\": [\n";
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const auto& s = samples[i];
    const std::string file = std::to_string(i) + ".cdr";
    if (auto w = write_file(dir + "/" + file, s.cdr.data(), s.cdr.size()); !w) return w;
    json += std::string(i ? ",\n" : "") + "  {\"drone_id\": " + quoted(s.drone_id) + ", \"topic\": " + quoted(s.topic) +
            ", \"type\": " + quoted(s.type) + ", \"outgoing\": " + (s.outgoing ? "true" : "false") +
            ", \"unix_ns\": \"" + std::to_string(s.unix_ns) + "\", \"cdr\": " + quoted(file) + "}";
    if (definitions.count(s.type)) continue;
    const auto text = dds::ros2msg_definition(s.type);
    if (!text) return invalid_input("no definition of " + s.type);
    std::string name = s.type;
    for (char& c : name)
      if (c == '/') c = '_';
    if (auto w = write_file(dir + "/" + name + ".msg", text->data(), text->size()); !w) return w;
    definitions[s.type] = name + ".msg";
  }
  json += "\n], \"definitions\": {";
  bool first = true;
  for (const auto& [type, file] : definitions) json += std::string(first ? "" : ", ") + quoted(type) + ": " + quoted(file), first = false;
  json += "}}\n";
  return write_file(dir + "/samples.json", json.data(), json.size());
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: %s <domain> <out dir>\n", argv[0]);
    return 2;
  }
  auto f = dds::test::TapFixture::open(std::atoi(argv[1]));
  if (!f) {
    std::fprintf(stderr, "%s\n", f.error().reason.c_str());
    return 1;
  }
  if (auto e = (*f)->exchange(10.0); !e) {
    std::fprintf(stderr, "%s\n", e.error().reason.c_str());
    return 1;
  }
  (*f)->stop();
  if (auto d = dump((*f)->samples(), argv[2]); !d) {
    std::fprintf(stderr, "%s\n", d.error().reason.c_str());
    return 1;
  }
  std::printf("%zu tapped samples written to %s\n", (*f)->samples().size(), argv[2]);
  return 0;
}
