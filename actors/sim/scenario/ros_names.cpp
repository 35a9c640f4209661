#include "sim/scenario/ros_names.hpp"

namespace flockxr::sim {
namespace {

constexpr std::size_t kMaxTokenLength = 64;
constexpr std::size_t kMaxTopicLength = 255 - 8;  // RMW_TOPIC_MAX_NAME_LENGTH

bool alnum(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9'); }
bool digit(char c) { return c >= '0' && c <= '9'; }

/// The rules shared by a token and a topic's part.
std::optional<std::string> part_error(std::string_view part) {
  if (part.empty()) return "must not be empty";
  if (digit(part.front())) return "must not start with a digit";
  for (char c : part)
    if (!alnum(c) && c != '_') return std::string("must contain only letters, digits and '_' (found '") + c + "')";
  if (part.find("__") != std::string_view::npos) return "must not contain \"__\" (reserved in ROS 2)";
  return std::nullopt;
}

}  // namespace

std::optional<std::string> ros_name_token_error(std::string_view token) {
  if (auto why = part_error(token)) return why;
  if (token.size() > kMaxTokenLength) return "must be at most " + std::to_string(kMaxTokenLength) + " characters";
  return std::nullopt;
}

std::optional<std::string> ros_topic_name_error(std::string_view name) {
  if (name.empty()) return "must not be empty";
  if (name.front() != '/') return "must be absolute (start with '/')";
  if (name.size() > 1 && name.back() == '/') return "must not end with '/'";
  if (name.size() > kMaxTopicLength) return "must be at most " + std::to_string(kMaxTopicLength) + " characters";
  std::size_t start = 1;
  while (start <= name.size()) {
    const std::size_t end = std::min(name.find('/', start), name.size());
    const std::string_view part = name.substr(start, end - start);
    if (part.empty()) return "must not contain \"//\" or be \"/\"";
    if (auto why = part_error(part)) return "part '" + std::string(part) + "' " + *why;
    start = end + 1;
  }
  return std::nullopt;
}

std::optional<std::string> ros_namespace_error(std::string_view ns) {
  if (ns.empty()) return std::nullopt;
  return ros_topic_name_error(ns);
}

}  // namespace flockxr::sim
