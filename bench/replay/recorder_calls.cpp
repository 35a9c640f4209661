// flockxr-recorder-calls: what SessionRecorder::frame() costs its caller (the session actor's
// thread) on its own, without a session: a real recording (zstd, a temporary directory) fed
// 10-drone TeamState frames (783 bytes, as a live session's) at --rate per second from one
// thread for --duration seconds. Prints the call's p50/p99/max (wall), the caller's CPU in it, and
// how often the recorder's writer thread went to sleep (voluntary context switches) per message.
#include "../measure.hpp"
#include "protocol/codec.hpp"
#include "recording/session_recorder.hpp"

#include <CLI/CLI.hpp>

#include <dirent.h>
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <thread>
#include <vector>

using namespace flockxr;

using namespace flockxr::bench;

int main(int argc, char** argv) {
  CLI::App app{"What SessionRecorder::frame() costs the session's thread."};
  double rate_hz = 60.0, duration_s = 10.0;
  app.add_option("--rate", rate_hz, "Frames per second (0: back to back)")->capture_default_str();
  app.add_option("--duration", duration_s, "Seconds")->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  const auto dir = std::filesystem::temp_directory_path() / ("flockxr-recorder-calls-" + std::to_string(::getpid()));
  recording::RecordingConfig config;
  config.enabled = true;
  config.directory = dir.string();
  const auto before = thread_ids();
  auto started = recording::SessionRecorder::start(config, {"calls", "", "", {}});
  if (!started) {
    std::fprintf(stderr, "flockxr-recorder-calls: %s\n", started.error().reason.c_str());
    return 1;
  }
  auto& recorder = **started;
  long writer = 0;
  for (const long t : thread_ids())
    if (!before.count(t)) writer = t;

  protocol::TeamState team;
  for (int d = 0; d < 10; ++d) {
    protocol::DroneState drone;
    drone.id = "drone" + std::to_string(d);
    drone.position = Eigen::Vector3d(0.1 * d, 0.2 * d, 1.0);
    team.drones.push_back(drone);
    team.commanded.push_back(Eigen::Vector3d(0.1, 0.0, 0.0));
  }
  std::vector<double> call_us;
  double cpu = 0.0;  // the caller's CPU in frame() [s]
  const long sleeps0 = task_sleeps(writer);
  const double t0 = steady_s();
  double next = t0;
  while (steady_s() - t0 < duration_s) {
    team.time_s = steady_s() - t0;
    const auto frame = protocol::encode_team_state(team);  // outside the timed call, as in the session
    const double c0 = thread_cpu_s(), a = steady_s();
    recorder.frame(frame);
    call_us.push_back(1e6 * (steady_s() - a));
    cpu += thread_cpu_s() - c0;
    if (rate_hz > 0.0) {
      next += 1.0 / rate_hz;
      std::this_thread::sleep_until(std::chrono::steady_clock::time_point(
          std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(next))));
    }
  }
  const long sleeps = task_sleeps(writer) - sleeps0;
  recorder.stop();
  const auto c = recorder.counters();
  std::filesystem::remove_all(dir);
  std::printf("SessionRecorder::frame() at %s: p50 %.2f us, p99 %.2f us, max %.0f us over %zu calls; the caller's CPU "
              "in it %.2f us per call; writer thread slept %ld times for %llu messages (%llu dropped)\n",
              rate_hz > 0 ? (std::to_string(static_cast<int>(rate_hz)) + " Hz").c_str() : "full speed", percentile(call_us, 0.5),
              percentile(call_us, 0.99), *std::max_element(call_us.begin(), call_us.end()), call_us.size(),
              1e6 * cpu / static_cast<double>(call_us.size()), sleeps, static_cast<unsigned long long>(c.messages_written),
              static_cast<unsigned long long>(c.messages_dropped));
  return 0;
}
