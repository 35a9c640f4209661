#pragma once

// The one logger of FlockXR's programs (server, actors, DDS link, dronesim): diagnostics, one
// line each on stderr, "<program>: <level>: [<component>] <text>", e.g.
//   flockxr-server: warn: [dds] drone 'drone0' lost (silent for 0.50 s)
// Reports a program prints for people and scripts (its banner, summaries) stay on stdout.
// Implemented over spdlog (log.cpp); this header exposes none of it.

#include <optional>
#include <string_view>

namespace flockxr::log {

/// How much is written: each level includes the ones before it.
enum class Level { kError, kWarn, kInfo, kDebug };

/// "error", "warn", "info" or "debug"; none for anything else.
std::optional<Level> parse_level(std::string_view name);
/// The level's name as a line carries it ("warn").
std::string_view name_of(Level level);

/// The process's level (default kInfo). Lines above it are dropped; thread-safe.
void set_level(Level level);
bool enabled(Level level);

/// The lines' first word (default "flockxr"): call once at start, e.g. "flockxr-server".
void set_program(std::string_view name);

/// Writes "<program>: <level>: [<component>] <text>" as one line to stderr, flushed, when
/// `level` is enabled; thread-safe (lines from threads never mix). The component names the
/// part of the program ("net", "dds", "map", "server", "recording").
void write(Level level, std::string_view component, std::string_view text);

/// As write, with the text formatted as printf does; nothing is formatted when `level` is off.
void writef(Level level, std::string_view component, const char* format, ...) __attribute__((format(printf, 3, 4)));

inline void error(std::string_view component, std::string_view text) { write(Level::kError, component, text); }
inline void warn(std::string_view component, std::string_view text) { write(Level::kWarn, component, text); }
inline void info(std::string_view component, std::string_view text) { write(Level::kInfo, component, text); }
inline void debug(std::string_view component, std::string_view text) { write(Level::kDebug, component, text); }

}  // namespace flockxr::log
