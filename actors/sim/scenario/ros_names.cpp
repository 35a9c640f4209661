#include "sim/scenario/ros_names.hpp"

namespace flockxr::sim {
namespace {

constexpr std::size_t kMaxTokenLength = 64;
constexpr std::size_t kMaxTopicLength = 255 - 8;  // RMW_TOPIC_MAX_NAME_LENGTH

bool alnum(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9'); }
bool digit(char c) { return c >= '0' && c <= '9'; }

/// The rules shared by a token and a topic's part.
Result<void> validate_part(std::string_view part) {
  if (part.empty()) return invalid_input("must not be empty");
  if (digit(part.front())) return invalid_input("must not start with a digit");
  for (char c : part)
    if (!alnum(c) && c != '_') return invalid_input(std::string("must contain only letters, digits and '_' (found '") + c + "')");
  if (part.find("__") != std::string_view::npos) return invalid_input("must not contain \"__\" (reserved in ROS 2)");
  return {};
}

}  // namespace

Result<void> validate_ros_name_token(std::string_view token) {
  if (auto valid = validate_part(token); !valid) return valid;
  if (token.size() > kMaxTokenLength) return invalid_input("must be at most " + std::to_string(kMaxTokenLength) + " characters");
  return {};
}

Result<void> validate_ros_topic_name(std::string_view name) {
  if (name.empty()) return invalid_input("must not be empty");
  if (name.front() != '/') return invalid_input("must be absolute (start with '/')");
  if (name.size() > 1 && name.back() == '/') return invalid_input("must not end with '/'");
  if (name.size() > kMaxTopicLength) return invalid_input("must be at most " + std::to_string(kMaxTopicLength) + " characters");
  std::size_t start = 1;
  while (start <= name.size()) {
    const std::size_t end = std::min(name.find('/', start), name.size());
    const std::string_view part = name.substr(start, end - start);
    if (part.empty()) return invalid_input("must not contain \"//\" or be \"/\"");
    if (const auto valid = validate_part(part); !valid) return valid.error().with_context("part '" + std::string(part) + "' ");
    start = end + 1;
  }
  return {};
}

Result<void> validate_ros_namespace(std::string_view ns) {
  if (ns.empty()) return {};
  return validate_ros_topic_name(ns);
}

}  // namespace flockxr::sim
