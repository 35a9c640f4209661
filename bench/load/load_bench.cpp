// flockxr-load: fan-out and latency of flockxr-server on loopback with headless clients.
// In one process: the embedded paper session (with N drones at 50 Hz), the WebSocket server on
// a free 127.0.0.1 port, M spectator clients reading every frame and one operator who flips
// the marker from side to side. Prints, as a table row: p50/p99 latency from a drone state to
// its arrival at a client, p50/p99 from a user_target sent to the first TeamState whose user
// force follows it, server CPU (process CPU minus the client threads') and bytes per client
// per second. With --record DIR the session is recorded as flockxr-server --record records it
// (a SessionRecorder behind a RecordingTap as the session's observer); a second line then
// gives the recorder's writer thread CPU, the messages written and dropped, and the file's
// bytes per minute over the measured window (from the file's chunk index). With --toggle S as
// well, the recording is switched on and off within the one run (windows of 0.5-1.5 S drawn at
// random), and a row is printed for each phase: a comparison that the machine's drifting load
// touches alike; the tap's broadcast() on the session's thread is timed too.
#include "../measure.hpp"
#include "common/message_types.hpp"
#include "embedded/embedded_session.hpp"
#include "embedded/recording_tap.hpp"
#include "mcap/reader.hpp"
#include "recording/session_recorder.hpp"
#include "net/ws_server.hpp"
#include "session/member_gateway.hpp"
#include "protocol/codec.hpp"
#include "sim/scenario/scenario.hpp"
#include "ws_client.hpp"

#include "flockxr_generated.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <dirent.h>
#include <fstream>
#include <mutex>
#include <random>
#include <set>
#include <sstream>
#include <thread>
#include <time.h>
#include <unistd.h>

#ifndef FLOCKXR_DEFAULT_SCENARIO
#define FLOCKXR_DEFAULT_SCENARIO "deploy/scenarios/paper.yaml"
#endif

using namespace flockxr;
namespace fb = flockxr::wire;
using namespace std::chrono_literals;

using namespace flockxr::bench;

namespace {

double process_cpu_s() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

std::uint64_t unix_now_ns() {
  return static_cast<std::uint64_t>(
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch()).count());
}

/// utime + stime of thread `tid` of this process [s]; NAN when unknown.
double task_cpu_s(long tid) {
  return tid <= 0 ? NAN : proc_stat_cpu_s("/proc/self/task/" + std::to_string(tid) + "/stat");
}

struct Totals {
  std::mutex mutex;
  std::vector<double> state_latency_ms;
  std::vector<double> command_latency_ms;
  std::size_t bytes = 0;
};

/// The session's observer with --toggle: the recording's tap, on or off; times the tap's
/// broadcast() on the session's thread (what a frame waits before its fan-out).
struct ToggledTap final : actors::SessionObserver {
  explicit ToggledTap(std::shared_ptr<server::RecordingTap> t) : tap(std::move(t)) {}
  void broadcast(const protocol::Frame& frame) override {
    if (!on) return;
    const double t0 = steady_s();
    tap->broadcast(frame);
    const double us = 1e6 * (steady_s() - t0);
    std::lock_guard lock(mutex);
    if (measuring) call_us.push_back(us);
  }
  void map_snapshot(const protocol::Frame& frame) override {
    if (on) tap->map_snapshot(frame);
  }
  void command(const protocol::RecordedCommand& command) override {
    if (on) tap->command(command);
  }
  std::shared_ptr<server::RecordingTap> tap;
  std::atomic<bool> on{true}, measuring{false};
  std::mutex mutex;
  std::vector<double> call_us;  ///< broadcast() calls while measuring [us]
};

protocol::Hello hello(session::Role role) {
  protocol::Hello h;
  h.session = "paper";
  h.role = role;
  return h;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Fan-out and latency of flockxr-server on loopback."};
  int drones = 3, clients = 10;
  double duration_s = 10.0;
  std::string record_dir, compression = "zstd";
  double snapshot_period_s = 10.0, toggle_s = 0.0;
  app.add_option("--drones", drones, "Simulated drones at 50 Hz")->check(CLI::Range(1, 100))->capture_default_str();
  app.add_option("--clients", clients, "Spectator clients")->check(CLI::Range(1, 1000))->capture_default_str();
  app.add_option("--duration", duration_s, "Measured seconds")->capture_default_str();
  app.add_option("--record", record_dir, "Record the session into this directory (MCAP), as flockxr-server --record does");
  app.add_option("--compression", compression, "Chunk compression of the recording")
      ->check(CLI::IsMember({"zstd", "lz4", "none"}))
      ->capture_default_str();
  app.add_option("--toggle", toggle_s,
                 "With --record: the recording on and off in turn, windows of about this long [s] "
                 "(0.5-1.5 x, at random), one row for each phase (a comparison within one run)");
  app.add_option("--snapshot-period", snapshot_period_s, "A map snapshot for the recording this often [s]")
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  auto loaded = sim::load_scenario(FLOCKXR_DEFAULT_SCENARIO);
  if (!loaded) {
    std::fprintf(stderr, "flockxr-load: %s\n", loaded.error().reason.c_str());
    return 2;
  }
  sim::Scenario sc = std::move(loaded).value();
  sc.drones.clear();
  for (int i = 0; i < drones; ++i) {  // a lattice of d_ref spacing behind the start
    sim::DroneSpawn spawn;
    spawn.id = "drone" + std::to_string(i);
    spawn.position = Eigen::Vector3d(-1.5 * (i / 4), 1.5 * (i % 4) - 2.25, 1.0);
    sc.drones.push_back(std::move(spawn));
  }

  actors::ActorSystemConfig cfg;
  cfg.set("scheduler.policy", caf::atom("sharing"));  // wakes workers at once: no polling sleeps on the hops
  caf::actor_system system{cfg};
  actors::SessionConfig session;
  session.name = "paper";
  // The recording, as flockxr-server --record makes it: the recorder opens before the session
  // starts, the session's observer is a RecordingTap.
  std::shared_ptr<recording::SessionRecorder> recorder;
  std::shared_ptr<ToggledTap> tap;
  long writer_tid = 0;
  if (!record_dir.empty()) {
    recording::RecordingConfig rc;
    rc.enabled = true;
    rc.directory = record_dir;
    rc.snapshot_period_s = snapshot_period_s;
    recording::parse_compression(compression, rc.compression);
    std::ifstream scenario_file(FLOCKXR_DEFAULT_SCENARIO);
    std::stringstream scenario_text;
    scenario_text << scenario_file.rdbuf();
    const auto before = thread_ids();
    auto started = recording::SessionRecorder::start(
        rc, {"paper", scenario_text.str(), FLOCKXR_DEFAULT_SCENARIO, {{"benchmark", "flockxr-load"}}});
    if (!started) {
      std::fprintf(stderr, "flockxr-load: --record: %s\n", started.error().reason.c_str());
      return 1;
    }
    recorder = std::move(*started);
    std::vector<long> added;  // the recorder's writer thread: the one thread start() added
    for (const long t : thread_ids())
      if (!before.count(t)) added.push_back(t);
    if (added.size() == 1) writer_tid = added.front();
    auto recording_tap = std::make_shared<server::RecordingTap>(recorder);
    if (toggle_s > 0.0) tap = std::make_shared<ToggledTap>(recording_tap);
    session.observer = tap ? std::shared_ptr<actors::SessionObserver>(tap) : recording_tap;
    session.observer_snapshot_period_s = rc.snapshot_period_s;
  }
  const auto actors = server::spawn_embedded_session(system, sc, session);
  server::NetConfig net;
  net.port = 0;
  const std::map<std::string, flockxr::actors::session_actor> sessions{{"paper", actors.session}};
  server::WsServer web(flockxr::actors::session_names(sessions),
                       flockxr::actors::member_gateways(system, {sessions, net.max_refused_hellos}), net);
  const auto started = web.start();
  if (!started) {
    std::fprintf(stderr, "flockxr-load: %s\n", started.error().reason.c_str());
    return 1;
  }
  const unsigned short port = *started;

  // Phase 1: the recording on (with --record; with --toggle only in every other window), 0: off.
  // Latencies, bytes and CPU go to the phase they were measured in.
  Totals totals[2];
  const bool toggling = recorder && toggle_s > 0.0;
  std::atomic<int> phase{recorder ? 1 : 0};
  std::atomic<bool> measuring{false}, done{false};
  std::vector<std::atomic<double>> client_cpu(static_cast<std::size_t>(clients) + 1);  // each thread's CPU so far [s]
  std::vector<std::thread> threads;
  for (int c = 0; c < clients; ++c) {
    threads.emplace_back([&, c] {
      client::WsClient ws;
      if (!ws.connect("127.0.0.1", port)) return;
      ws.send(hello(session::Role::kSpectator));
      std::vector<double> latency[2];
      std::size_t bytes[2] = {0, 0};
      while (!done) {
        client_cpu[static_cast<std::size_t>(c)] = thread_cpu_s();
        auto f = ws.receive(50ms);
        if (!f || !measuring) continue;
        const int p = phase;
        bytes[p] += f->size();
        const auto* e = fb::GetEnvelope(f->data());
        if (e->message_type() == fb::Message::TeamState)
          latency[p].push_back(1e3 * (steady_s() - e->message_as_TeamState()->stamp_s()));
      }
      std::lock_guard<std::mutex> lock(totals[0].mutex);
      for (int p = 0; p < 2; ++p) {
        totals[p].state_latency_ms.insert(totals[p].state_latency_ms.end(), latency[p].begin(), latency[p].end());
        totals[p].bytes += bytes[p];
      }
    });
  }
  // The operator: flips the marker from one side of the team to the other every 0.5 s.
  threads.emplace_back([&] {
    client::WsClient ws;
    if (!ws.connect("127.0.0.1", port)) return;
    ws.send(hello(session::Role::kOperator));
    ws.send(protocol::TakeControl{protocol::ControlAction::kAcquire, 0, 0});
    std::uint64_t epoch = 0;
    Eigen::Vector3d bar = Eigen::Vector3d::Zero();
    double side = 1.0, sent_at = 0.0, next_flip = steady_s() + 1.0;
    bool waiting = false;
    int sent_in = 0;  // the phase the user_target was sent in
    std::vector<double> latency[2];
    while (!done) {
      client_cpu.back() = thread_cpu_s();
      if (auto f = ws.receive(5ms)) {
        const auto* e = fb::GetEnvelope(f->data());
        if (e->message_type() == fb::Message::ControlStatus && e->message_as_ControlStatus()->has_holder())
          epoch = e->message_as_ControlStatus()->epoch();
        if (e->message_type() == fb::Message::TeamState) {
          const auto* t = e->message_as_TeamState();
          bar = Eigen::Vector3d(t->barycenter()->x(), t->barycenter()->y(), t->barycenter()->z());
          if (waiting && t->user_force()->y() * side > 0.0) {
            latency[sent_in].push_back(1e3 * (steady_s() - sent_at));
            waiting = false;
          }
        }
      }
      if (epoch != 0 && steady_s() >= next_flip) {
        side = -side;
        ws.send(protocol::TakeControl{protocol::ControlAction::kKeepAlive, epoch, 0});
        ws.send(protocol::UserTarget{epoch, bar + Eigen::Vector3d(0, side, 0), Eigen::Vector3d::Zero()});
        sent_at = steady_s();
        waiting = measuring;
        sent_in = phase;
        next_flip = sent_at + 0.5;
      }
    }
    std::lock_guard<std::mutex> lock(totals[0].mutex);
    for (int p = 0; p < 2; ++p) totals[p].command_latency_ms = latency[p];
  });

  std::this_thread::sleep_for(2s);  // joins and the first plans
  // CPU: the process's, less this thread's and the clients', window by window.
  struct Sample {
    double wall, process, main, clients, writer;
  };
  const auto sample = [&] {
    double c = 0.0;
    for (const auto& x : client_cpu) c += x;
    return Sample{steady_s(), process_cpu_s(), thread_cpu_s(), c, task_cpu_s(writer_tid)};
  };
  double wall[2] = {0, 0}, server_cpu[2] = {0, 0}, writer_cpu[2] = {0, 0};
  const std::uint64_t unix0 = unix_now_ns();
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> window_length(0.5, 1.5);
  Sample previous = sample();
  const long sleeps0 = task_sleeps(writer_tid);
  const auto written0 = recorder ? recorder->counters().messages_written : 0;
  measuring = true;
  if (tap) tap->measuring = true;
  const double t_end = previous.wall + duration_s;
  for (;;) {
    // Window lengths drawn at random (0.5 to 1.5 x --toggle): with a fixed length the operator's
    // 0.5 s flips, which drift against the drones' 20 ms odometry rounds, fell on the same part of
    // the round in every "on" window, and command p50 differed by the phase alone.
    const double window = toggling ? toggle_s * window_length(rng) : duration_s;
    std::this_thread::sleep_for(std::chrono::duration<double>(std::min(window, t_end - steady_s())));
    const Sample now = sample();
    const int p = phase;
    wall[p] += now.wall - previous.wall;
    server_cpu[p] += (now.process - previous.process) - (now.main - previous.main) - (now.clients - previous.clients);
    writer_cpu[p] += now.writer - previous.writer;
    previous = now;
    if (steady_s() >= t_end - 1e-3) break;
    if (toggling) {
      tap->on = !tap->on;
      phase = tap->on ? 1 : 0;
    }
  }
  measuring = false;
  if (tap) tap->measuring = false;
  const long writer_sleeps = task_sleeps(writer_tid) - sleeps0;
  const auto written_in_window = recorder ? recorder->counters().messages_written - written0 : 0;
  const std::uint64_t unix1 = unix_now_ns();
  done = true;
  for (auto& t : threads) t.join();
  web.stop("benchmark over");
  server::stop(actors);
  recording::RecorderCounters recorded;
  if (recorder) {
    std::this_thread::sleep_for(200ms);  // the session's actors are gone: nothing more is queued
    recorder->stop();
    recorded = recorder->counters();
  }

  for (int p = 0; p < 2; ++p) {
    if (wall[p] <= 0.0) continue;
    const auto& t = totals[p];
    // No command sample (the operator never saw its pull in time: a starved client thread)
    // prints "-" with the count, never nan.
    const auto ms = [](const std::vector<double>& v, double q) {
      char text[32];
      std::snprintf(text, sizeof text, "%.2f", percentile(v, q));
      return v.empty() ? std::string("- (0 samples)") : std::string(text);
    };
    std::printf("| %d | %d | %s | %s | %s | %s | %.1f%% | %.0f |%s\n", drones, clients,
                ms(t.state_latency_ms, 0.5).c_str(), ms(t.state_latency_ms, 0.99).c_str(),
                ms(t.command_latency_ms, 0.5).c_str(), ms(t.command_latency_ms, 0.99).c_str(),
                100.0 * std::max(0.0, server_cpu[p]) / wall[p], static_cast<double>(t.bytes) / clients / wall[p],
                !toggling ? "" : p == 1 ? " recording on |" : " recording off |");
  }
  if (toggling)
    std::printf("# toggled every %.1f s on average: recording on %.1f s, off %.1f s; server CPU on - off: %+.2f%% of a core; "
                "writer thread %.2f%% on, %.2f%% off\n",
                toggle_s, wall[1], wall[0], 100.0 * (server_cpu[1] / wall[1] - server_cpu[0] / wall[0]),
                100.0 * writer_cpu[1] / wall[1], 100.0 * writer_cpu[0] / wall[0]);
  if (recorder)
    std::printf("# writer thread: %ld sleeps (voluntary context switches) for %llu messages written in the window\n",
                writer_sleeps, static_cast<unsigned long long>(written_in_window));
  if (tap) {
    std::lock_guard lock(tap->mutex);
    double sum = 0.0;
    for (const double us : tap->call_us) sum += us;
    std::printf("# the tap's broadcast() on the session's thread: p50 %.1f us, p99 %.1f us, max %.0f us over %zu frames "
                "(%.2f ms per s recorded)\n",
                percentile(tap->call_us, 0.5), percentile(tap->call_us, 0.99),
                tap->call_us.empty() ? NAN : *std::max_element(tap->call_us.begin(), tap->call_us.end()), tap->call_us.size(),
                1e-3 * sum / wall[1]);
  }
  if (recorder) {
    // The file's bytes over the measured window: every chunk (with its message indexes) whose
    // messages start inside it, per minute of recording.
    auto reader = mcap::Reader::open(recorder->path());
    if (!reader) {
      std::fprintf(stderr, "flockxr-load: reading the recording back: %s\n", reader.error().reason.c_str());
      return 1;
    }
    std::uint64_t bytes = 0, compressed = 0, uncompressed = 0;
    std::uint64_t first = UINT64_MAX, last = 0;
    for (const auto& c : (*reader)->chunk_indexes()) {
      if (c.message_start_time_ns < unix0 || c.message_start_time_ns >= unix1) continue;
      bytes += c.chunk_length + c.message_index_length;
      compressed += c.compressed_size;
      uncompressed += c.uncompressed_size;
      first = std::min(first, c.message_start_time_ns);
      last = std::max(last, c.message_end_time_ns);
    }
    const double span_s = last > first ? 1e-9 * static_cast<double>(last - first) : NAN;
    if (toggling) {
      std::printf("# recording %s (toggled): %llu messages written, %llu dropped; bytes per minute: run without --toggle\n",
                  compression.c_str(), static_cast<unsigned long long>(recorded.messages_written),
                  static_cast<unsigned long long>(recorded.messages_dropped));
      return 0;
    }
    std::printf("# recording %s: writer thread %.1f%% of a core, %llu messages written, %llu dropped, "
                "%.2f MB/min (%.2f MB/min uncompressed, ratio %.2f), file %.2f MB: %s\n",
                compression.c_str(), 100.0 * writer_cpu[1] / wall[1], static_cast<unsigned long long>(recorded.messages_written),
                static_cast<unsigned long long>(recorded.messages_dropped), 60.0 * static_cast<double>(bytes) / span_s / 1e6,
                60.0 * static_cast<double>(uncompressed) / span_s / 1e6,
                compressed > 0 ? static_cast<double>(uncompressed) / static_cast<double>(compressed) : NAN,
                static_cast<double>((*reader)->file_size()) / 1e6, recorder->path().c_str());
  }
  return 0;
}
