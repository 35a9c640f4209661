// flockxr-replay-viewers: N viewers of a replay (flockxr-server --replay) at a given speed,
// each a blocking WebSocket client on its own thread that reads every frame, and the server
// process's CPU while they watch (utime + stime of --server-pid from /proc over the window).
// A viewer that reaches the recording's end plays it again from the start (the replay's own
// play at the end), so that a short recording can be watched at 4x for longer than it lasts.
// Prints one table row: viewers, speed, server CPU [% of one core], and per viewer team states,
// frames and bytes per second.
#include "../measure.hpp"
#include "protocol/codec.hpp"
#include "protocol/server_frames.hpp"
#include "ws_client.hpp"

#include <CLI/CLI.hpp>

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

using namespace flockxr;
using namespace std::chrono_literals;

using namespace flockxr::bench;

namespace {

/// utime + stime of process `pid` [s]; NAN when unknown.
double process_cpu_s(long pid) { return pid <= 0 ? NAN : proc_stat_cpu_s("/proc/" + std::to_string(pid) + "/stat"); }

struct Totals {
  std::mutex mutex;
  std::size_t frames = 0, team_states = 0, bytes = 0, restarts = 0, joined = 0;
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Viewers of a replay at a speed, and the replay server's CPU while they watch."};
  unsigned short port = 8080;
  std::string session;
  int viewers = 1;
  double speed = 1.0, duration_s = 20.0, warmup_s = 2.0;
  long server_pid = 0;
  app.add_option("--port", port, "The replay server's port")->required();
  app.add_option("--session", session, "The replay's name (the recording's file stem)")->required();
  app.add_option("--viewers", viewers, "Viewers")->check(CLI::Range(1, 1000))->capture_default_str();
  app.add_option("--speed", speed, "Playback speed (0.25 to 4)")->check(CLI::Range(0.25, 4.0))->capture_default_str();
  app.add_option("--duration", duration_s, "Measured seconds")->capture_default_str();
  app.add_option("--warmup", warmup_s, "Seconds before the measurement")->capture_default_str();
  app.add_option("--server-pid", server_pid, "The server process whose CPU is measured");
  CLI11_PARSE(app, argc, argv);

  Totals totals;
  std::atomic<bool> measuring{false}, done{false};
  std::vector<std::thread> threads;
  for (int v = 0; v < viewers; ++v) {
    threads.emplace_back([&] {
      client::WsClient ws;
      if (const auto connected = ws.connect("127.0.0.1", port); !connected) {
        std::fprintf(stderr, "flockxr-replay-viewers: %s\n", connected.error().reason.c_str());
        return;
      }
      protocol::Hello hello;
      hello.session = session;
      hello.role = session::Role::kSpectator;
      ws.send(hello);
      if (speed != 1.0) ws.send(protocol::ReplayControl{protocol::ReplayAction::kSetSpeed, 0.0, speed});
      std::size_t frames = 0, team_states = 0, bytes = 0, restarts = 0;
      bool joined = false;
      while (!done) {
        auto f = ws.receive(50ms);
        if (!f) {
          if (ws.closed()) break;
          continue;
        }
        const protocol::Frame frame = std::make_shared<const std::vector<std::uint8_t>>(std::move(*f));
        const auto kind = protocol::server_message_of(frame);
        if (kind == protocol::ServerMessage::kWelcome) joined = true;
        if (kind == protocol::ServerMessage::kReplayStatus) {
          auto decoded = protocol::decode_server_frame(*frame);
          if (decoded)
            if (const auto* s = std::get_if<protocol::ReplayStatus>(&*decoded);
                s && !s->playing && s->position_s >= s->duration_s - 1e-3) {
              ws.send(protocol::ReplayControl{protocol::ReplayAction::kPlay, 0.0, speed});  // at the end: again
              ++restarts;
            }
        }
        if (!measuring) continue;
        ++frames;
        bytes += frame->size();
        team_states += kind == protocol::ServerMessage::kTeamState;
      }
      std::lock_guard lock(totals.mutex);
      totals.frames += frames;
      totals.team_states += team_states;
      totals.bytes += bytes;
      totals.restarts += restarts;
      totals.joined += joined;
    });
  }
  std::this_thread::sleep_for(std::chrono::duration<double>(warmup_s));
  const double cpu0 = process_cpu_s(server_pid), t0 = steady_s();
  measuring = true;
  std::this_thread::sleep_for(std::chrono::duration<double>(duration_s));
  measuring = false;
  const double wall = steady_s() - t0, cpu = process_cpu_s(server_pid) - cpu0;
  done = true;
  for (auto& t : threads) t.join();
  const double n = static_cast<double>(viewers);
  std::printf("| %d | %gx | %.1f%% | %.1f | %.0f | %.0f | %zu/%d joined, %zu restarts |\n", viewers, speed, 100.0 * cpu / wall,
              static_cast<double>(totals.team_states) / n / wall, static_cast<double>(totals.frames) / n / wall,
              static_cast<double>(totals.bytes) / n / wall, totals.joined, viewers, totals.restarts);
  return totals.joined == static_cast<std::size_t>(viewers) ? 0 : 1;
}
