#include "net/log.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <iostream>
#include <mutex>
#include <string>
#include <utility>

namespace flockxr::server {
namespace {

std::atomic<int> g_level{static_cast<int>(LogLevel::kInfo)};

const char* name_of(LogLevel level) {
  switch (level) {
    case LogLevel::kError: return "error";
    case LogLevel::kWarn: return "warn";
    case LogLevel::kInfo: return "info";
    case LogLevel::kDebug: return "debug";
  }
  return "?";
}

}  // namespace

std::optional<LogLevel> parse_log_level(std::string_view name) {
  for (const LogLevel level : {LogLevel::kError, LogLevel::kWarn, LogLevel::kInfo, LogLevel::kDebug})
    if (name == name_of(level)) return level;
  return std::nullopt;
}

void set_log_level(LogLevel level) { g_level = static_cast<int>(level); }

bool log_enabled(LogLevel level) { return static_cast<int>(level) <= g_level.load(); }

bool LineBudget::take(double now_s) {
  if (started_) tokens_ = std::min(burst_, tokens_ + per_s_ * std::max(0.0, now_s - last_s_));
  started_ = true;
  last_s_ = now_s;
  if (tokens_ < 1.0) {
    ++suppressed_;
    return false;
  }
  tokens_ -= 1.0;
  return true;
}

std::size_t LineBudget::take_suppressed() { return std::exchange(suppressed_, 0); }

void log_line(LogLevel level, std::string_view text) {
  if (!log_enabled(level)) return;
  static std::mutex mutex;
  static LineBudget budget(20.0, 50.0);
  std::lock_guard<std::mutex> lock(mutex);
  const double now = std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
  if (!budget.take(now)) return;
  std::string line = "flockxr-server: ";
  line += name_of(level);
  line += ": ";
  line += text;
  if (const auto left_out = budget.take_suppressed(); left_out > 0)
    line += " (" + std::to_string(left_out) + " lines suppressed)";
  line += '\n';
  std::cerr << line << std::flush;
}

}  // namespace flockxr::server
