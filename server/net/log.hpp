#pragma once

#include <cstddef>
#include <optional>
#include <string_view>

namespace flockxr::server {

/// How much flockxr-server writes to stderr: each level includes the ones before it.
enum class LogLevel { kError, kWarn, kInfo, kDebug };

/// "error", "warn", "info" or "debug"; none for anything else.
std::optional<LogLevel> parse_log_level(std::string_view name);

/// The process's level (default kInfo); lines above it are dropped before they are formatted.
void set_log_level(LogLevel level);
bool log_enabled(LogLevel level);

/// A token bucket of log lines: `per_s` lines a second on average, `burst` at once. Counts the
/// lines it refused, so the next line written can say how many were left out.
class LineBudget {
 public:
  LineBudget(double per_s, double burst) : per_s_(per_s), burst_(burst), tokens_(burst) {}
  /// True when a line may be written at `now_s` [s, any monotonic origin].
  bool take(double now_s);
  /// The lines refused since the last call (and resets the count).
  std::size_t take_suppressed();

 private:
  double per_s_, burst_, tokens_;
  double last_s_ = 0.0;
  bool started_ = false;
  std::size_t suppressed_ = 0;
};

/// Writes "flockxr-server: <level>: <text>" as one line to stderr when `level` is enabled and
/// the process-wide budget (20 lines/s, bursts of 50) allows; thread-safe. A line written after
/// refused ones ends with "(N lines suppressed)".
void log_line(LogLevel level, std::string_view text);

}  // namespace flockxr::server
