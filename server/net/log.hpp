#pragma once

// The transport's log lines: FlockXR's one logger (common/log/log.hpp) under the component
// "net", behind a budget of lines so that a flood of hostile connections cannot flood stderr.

#include "common/log/log.hpp"

#include <cstddef>
#include <optional>
#include <string_view>

namespace flockxr::server {

/// The logger's levels (error, warn, info, debug): each includes the ones before it.
using LogLevel = log::Level;

/// "error", "warn", "info" or "debug"; none for anything else.
inline std::optional<LogLevel> parse_log_level(std::string_view name) { return log::parse_level(name); }

/// The process's level (default kInfo), for every component; lines above it are dropped
/// before they are formatted.
inline void set_log_level(LogLevel level) { log::set_level(level); }
inline bool log_enabled(LogLevel level) { return log::enabled(level); }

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

/// Writes "flockxr-server: <level>: [net] <text>" as one line to stderr when `level` is enabled
/// and the transport's budget (20 lines/s, bursts of 50) allows; thread-safe. A line written
/// after refused ones ends with "(N lines suppressed)".
void log_line(LogLevel level, std::string_view text);

}  // namespace flockxr::server
