#include "dds/ros2_definitions.hpp"

#include "dds/ros2_msg_texts.hpp"

#include <algorithm>
#include <map>
#include <set>

namespace flockxr::dds {
namespace {

constexpr std::string_view kPrimitives[] = {"bool",  "byte",  "char",   "float32", "float64", "int8",   "uint8",
                                            "int16", "uint16", "int32", "uint32",  "int64",   "uint64", "string"};

bool type_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '/';
}

/// The types the fields and constants of a .msg text are of, other than primitives, as
/// "pkg/Type" (a bare "Type" is in `package`), sorted. A line declares a field when it starts
/// (after blanks) with a type name, an optional array suffix "[...]" and a blank.
std::set<std::string> dependencies(std::string_view text, std::string_view package) {
  std::set<std::string> deps;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(start, end - start);
    start = end + 1;
    line.remove_prefix(std::min(line.size(), line.find_first_not_of(" \t")));
    const std::size_t n = static_cast<std::size_t>(std::find_if_not(line.begin(), line.end(), type_char) - line.begin());
    if (n == 0) continue;  // blank, comment
    const std::string_view type = line.substr(0, n);
    std::string_view rest = line.substr(n);
    if (!rest.empty() && rest.front() == '[') {
      const std::size_t close = rest.find(']');
      if (close == std::string_view::npos) continue;
      rest.remove_prefix(close + 1);
    }
    if (rest.empty() || (rest.front() != ' ' && rest.front() != '\t')) continue;
    if (std::find(std::begin(kPrimitives), std::end(kPrimitives), type) != std::end(kPrimitives)) continue;
    deps.insert(type.find('/') == std::string_view::npos ? std::string(package) + "/" + std::string(type) : std::string(type));
  }
  return deps;
}

/// "pkg/msg/Type" -> "pkg/Type" (other forms unchanged).
std::string short_name(std::string_view type) {
  std::string s(type);
  if (const auto at = s.find("/msg/"); at != std::string::npos) s.erase(at, 4);
  return s;
}

/// rosbag2's schema of `type` ("pkg/Type"), or none when a text is missing.
std::optional<std::string> compose(const std::string& type) {
  static const std::string kRule = std::string(80, '=');
  std::set<std::string> seen;
  std::string out;
  bool complete = true;
  const auto append = [&](const auto& self, const std::string& t) -> void {
    const auto text = msg_text(t);
    if (!text) {
      complete = false;
      return;
    }
    out += *text;
    for (const auto& dep : dependencies(*text, t.substr(0, t.find('/')))) {
      if (!seen.insert(dep).second) continue;
      out += "\n" + kRule + "\nMSG: " + dep + "\n";
      self(self, dep);
    }
  };
  append(append, type);
  if (!complete) return std::nullopt;
  return out;
}

}  // namespace

std::optional<std::string_view> ros2msg_definition(std::string_view type) {
  static const auto definitions = [] {
    std::map<std::string, std::string, std::less<>> d;
    for (const auto t : msg_types())
      if (auto text = compose(std::string(t))) d.emplace(std::string(t), std::move(*text));
    return d;
  }();
  const auto it = definitions.find(short_name(type));
  if (it == definitions.end()) return std::nullopt;
  return std::string_view(it->second);
}

std::string ros2_type_name(std::string_view dds_type_name) {
  std::string out;
  std::size_t start = 0;
  while (start <= dds_type_name.size()) {
    std::size_t end = dds_type_name.find("::", start);
    if (end == std::string_view::npos) end = dds_type_name.size();
    const std::string_view part = dds_type_name.substr(start, end - start);
    start = end + 2;
    if (part == "dds_") continue;
    if (!out.empty()) out += '/';
    out += part;
  }
  // rosidl's trailing '_' of the type, when it came from a dds_ module.
  if (dds_type_name.find("::dds_::") != std::string_view::npos && !out.empty() && out.back() == '_') out.pop_back();
  return out;
}

}  // namespace flockxr::dds
