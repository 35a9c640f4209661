// The one logger (common/log/log.hpp): what a line carries, level filtering, whole lines from
// threads; and net's budgeted lines written through it. Lines are read back from stderr itself
// (fd 2 redirected to a temporary file).
#include "common/log/log.hpp"
#include "net/log.hpp"

#include <doctest/doctest.h>

#include <chrono>
#include <cstdio>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <unistd.h>

namespace {

using flockxr::log::Level;
namespace log = flockxr::log;

/// Everything written to stderr (the descriptor, as spdlog's sink writes it) while it lives.
class StderrCapture {
 public:
  StderrCapture() : file_(std::tmpfile()), saved_(dup(2)) {
    std::fflush(stderr);
    dup2(fileno(file_), 2);
  }
  ~StderrCapture() {
    std::fflush(stderr);
    dup2(saved_, 2);
    close(saved_);
    std::fclose(file_);
  }
  std::string text() const {
    std::fflush(stderr);
    std::string out;
    char buf[4096];
    for (off_t at = 0;;) {
      const ssize_t n = pread(fileno(file_), buf, sizeof buf, at);
      if (n <= 0) break;
      out.append(buf, static_cast<std::size_t>(n));
      at += n;
    }
    return out;
  }
  std::vector<std::string> lines() const {
    std::vector<std::string> out;
    std::istringstream in(text());
    for (std::string line; std::getline(in, line);) out.push_back(line);
    return out;
  }

 private:
  std::FILE* file_;
  int saved_;
};

/// Restores the process's level and program name after a test.
struct LoggerReset {
  ~LoggerReset() {
    log::set_level(Level::kInfo);
    log::set_program("flockxr");
  }
};

}  // namespace

TEST_CASE("levels parse by name and print by the same name") {
  for (const Level level : {Level::kError, Level::kWarn, Level::kInfo, Level::kDebug})
    CHECK(log::parse_level(log::name_of(level)) == level);
  CHECK(log::name_of(Level::kWarn) == "warn");  // not spdlog's "warning": scripts grep "<program>: warn:"
  CHECK_FALSE(log::parse_level("warning"));
  CHECK_FALSE(log::parse_level("verbose"));
  CHECK_FALSE(log::parse_level(""));
}

TEST_CASE("a line is the program, the level, the component in brackets and the text, on stderr") {
  LoggerReset reset;
  log::set_program("flockxr-server");
  StderrCapture captured;
  log::write(Level::kWarn, "recording", "recording 'paper' stopped: File too large");
  log::info("dds", "drone 'drone0' joined");
  log::error("server", "no such file");
  log::writef(Level::kWarn, "dds", "drone '%s' lost (silent for %.2f s)", "drone1", 0.5);
  CHECK(captured.text() ==
        "flockxr-server: warn: [recording] recording 'paper' stopped: File too large\n"
        "flockxr-server: info: [dds] drone 'drone0' joined\n"
        "flockxr-server: error: [server] no such file\n"
        "flockxr-server: warn: [dds] drone 'drone1' lost (silent for 0.50 s)\n");
}

TEST_CASE("the level drops the lines above it, for every component") {
  LoggerReset reset;
  StderrCapture captured;
  CHECK(log::enabled(Level::kInfo));  // the default
  CHECK_FALSE(log::enabled(Level::kDebug));
  log::debug("net", "not at info");

  log::set_level(Level::kWarn);
  CHECK(log::enabled(Level::kError));
  CHECK(log::enabled(Level::kWarn));
  CHECK_FALSE(log::enabled(Level::kInfo));
  for (const char* component : {"net", "dds", "map", "server", "recording"}) {
    log::info(component, "dropped");
    log::warn(component, "kept");
  }
  log::writef(Level::kInfo, "dds", "dropped %d", 1);

  log::set_level(Level::kError);
  log::warn("map", "dropped");
  log::error("map", "kept");

  log::set_level(Level::kDebug);
  CHECK(log::enabled(Level::kDebug));
  log::debug("net", "kept");

  const auto lines = captured.lines();
  REQUIRE(lines.size() == 7);
  for (const auto& line : lines) CHECK(line.find("kept") != std::string::npos);
  CHECK(lines[0] == "flockxr: warn: [net] kept");
  CHECK(lines[4] == "flockxr: warn: [recording] kept");
  CHECK(lines[5] == "flockxr: error: [map] kept");
  CHECK(lines[6] == "flockxr: debug: [net] kept");
}

TEST_CASE("lines written by many threads at once stay whole") {
  LoggerReset reset;
  StderrCapture captured;
  constexpr int kThreads = 4, kLines = 200;
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t)
    threads.emplace_back([t] {
      for (int i = 0; i < kLines; ++i)
        log::writef(Level::kInfo, "dds", "thread %d line %d of a text long enough to be split if it could be", t, i);
    });
  for (auto& t : threads) t.join();
  const auto lines = captured.lines();
  CHECK(lines.size() == static_cast<std::size_t>(kThreads * kLines));
  const std::regex whole("flockxr: info: \\[dds\\] thread [0-9] line [0-9]+ of a text long enough to be split if it could be");
  std::size_t broken = 0;
  for (const auto& line : lines) broken += !std::regex_match(line, whole);
  CHECK(broken == 0);
}

TEST_CASE("net's lines go through the logger tagged net, within their budget, and say how many were left out") {
  using namespace flockxr::server;
  LoggerReset reset;
  log::set_program("flockxr-server");
  StderrCapture captured;
  log_line(LogLevel::kDebug, "not at info, and not counted against the budget");
  for (int i = 0; i < 60; ++i) log_line(LogLevel::kInfo, "127.0.0.1:4000 refused with 403: flood " + std::to_string(i));
  std::this_thread::sleep_for(std::chrono::milliseconds(120));  // 20 lines/s: two lines earned
  log_line(LogLevel::kWarn, "accept: Too many open files; accepting again in 100 ms");
  const auto lines = captured.lines();
  // A burst of 50 at once, the rest refused (or a few more let through on a slow machine),
  // and every refused line counted in the next line written.
  REQUIRE(lines.size() >= 51);
  CHECK(lines[0] == "flockxr-server: info: [net] 127.0.0.1:4000 refused with 403: flood 0");
  CHECK(lines[49] == "flockxr-server: info: [net] 127.0.0.1:4000 refused with 403: flood 49");
  const std::regex suppressed(".* \\(([0-9]+) lines suppressed\\)$");
  std::size_t written = 0, left_out = 0;
  for (const auto& line : lines) {
    CHECK(line.rfind("flockxr-server: ", 0) == 0);
    written += line.find(": flood ") != std::string::npos;
    if (std::smatch m; std::regex_match(line, m, suppressed)) left_out += std::stoul(m[1]);
  }
  CHECK(written + left_out == 60);
  CHECK(left_out > 0);
  CHECK(lines.back().rfind("flockxr-server: warn: [net] accept: Too many open files; accepting again in 100 ms (", 0) == 0);
}
