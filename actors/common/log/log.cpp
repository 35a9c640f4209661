#include "common/log/log.hpp"

#include <spdlog/logger.h>
#include <spdlog/pattern_formatter.h>
#include <spdlog/sinks/stdout_sinks.h>

#include <cstdarg>
#include <cstdio>
#include <memory>
#include <string>

namespace flockxr::log {
namespace {

constexpr Level kLevels[] = {Level::kError, Level::kWarn, Level::kInfo, Level::kDebug};

spdlog::level::level_enum to_spdlog(Level level) {
  switch (level) {
    case Level::kError: return spdlog::level::err;
    case Level::kWarn: return spdlog::level::warn;
    case Level::kInfo: return spdlog::level::info;
    case Level::kDebug: return spdlog::level::debug;
  }
  return spdlog::level::info;
}

/// "%*": the level as FlockXR names it ("warn", not spdlog's "warning").
class LevelFlag final : public spdlog::custom_flag_formatter {
 public:
  void format(const spdlog::details::log_msg& msg, const std::tm&, spdlog::memory_buf_t& dest) override {
    std::string_view name = "debug";
    for (const Level level : kLevels)
      if (to_spdlog(level) == msg.level) name = name_of(level);
    dest.append(name.data(), name.data() + name.size());
  }
  std::unique_ptr<custom_flag_formatter> clone() const override { return std::make_unique<LevelFlag>(); }
};

std::unique_ptr<spdlog::formatter> formatter_for(std::string_view program) {
  std::string pattern;
  for (const char c : program) pattern += c == '%' ? std::string("%%") : std::string(1, c);
  pattern += ": %*: %v";
  auto f = std::make_unique<spdlog::pattern_formatter>(spdlog::pattern_time_type::local, std::string("\n"));
  f->add_flag<LevelFlag>('*').set_pattern(pattern);
  return f;
}

/// One logger over one stderr sink (spdlog's, which writes each line at once and flushes it).
/// Kept out of spdlog's registry and never destroyed: actors may still log while statics go.
spdlog::logger& logger() {
  static spdlog::logger* const instance = [] {
    auto* l = new spdlog::logger("flockxr", std::make_shared<spdlog::sinks::stderr_sink_mt>());
    l->set_formatter(formatter_for("flockxr"));
    l->set_level(spdlog::level::info);
    l->flush_on(spdlog::level::debug);
    return l;
  }();
  return *instance;
}

}  // namespace

std::optional<Level> parse_level(std::string_view name) {
  for (const Level level : kLevels)
    if (name == name_of(level)) return level;
  return std::nullopt;
}

std::string_view name_of(Level level) {
  switch (level) {
    case Level::kError: return "error";
    case Level::kWarn: return "warn";
    case Level::kInfo: return "info";
    case Level::kDebug: return "debug";
  }
  return "?";
}

void set_level(Level level) { logger().set_level(to_spdlog(level)); }

bool enabled(Level level) { return logger().should_log(to_spdlog(level)); }

void set_program(std::string_view name) { logger().set_formatter(formatter_for(name)); }

void write(Level level, std::string_view component, std::string_view text) {
  auto& l = logger();
  const auto lvl = to_spdlog(level);
  if (!l.should_log(lvl)) return;
  l.log(lvl, "[{}] {}", component, text);
}

void writef(Level level, std::string_view component, const char* format, ...) {
  if (!enabled(level)) return;
  std::va_list args, again;
  va_start(args, format);
  va_copy(again, args);
  const int n = std::vsnprintf(nullptr, 0, format, args);
  va_end(args);
  std::string text(n > 0 ? static_cast<std::size_t>(n) : 0, '\0');
  if (n > 0) std::vsnprintf(text.data(), text.size() + 1, format, again);
  va_end(again);
  write(level, component, text);
}

}  // namespace flockxr::log
