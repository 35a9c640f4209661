#include "net/log.hpp"

#include <algorithm>
#include <chrono>
#include <mutex>
#include <string>
#include <utility>

namespace flockxr::server {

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
  std::string line(text);
  if (const auto left_out = budget.take_suppressed(); left_out > 0)
    line += " (" + std::to_string(left_out) + " lines suppressed)";
  log::write(level, "net", line);
}

}  // namespace flockxr::server
