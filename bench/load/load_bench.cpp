// flockxr-load: fan-out and latency of flockxr-server on loopback with headless clients.
// In one process: the embedded paper session (with N drones at 50 Hz), the WebSocket server on
// a free 127.0.0.1 port, M spectator clients reading every frame and one operator who flips
// the marker from side to side. Prints, as a table row: p50/p99 latency from a drone state to
// its arrival at a client, p50/p99 from a user_target sent to the first TeamState whose user
// force follows it, server CPU (process CPU minus the client threads') and bytes per client
// per second.
#include "embedded/embedded_session.hpp"
#include "net/ws_server.hpp"
#include "protocol/codec.hpp"
#include "sim/scenario/scenario.hpp"
#include "ws_client.hpp"

#include "flockxr_generated.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <thread>
#include <time.h>

#ifndef FLOCKXR_DEFAULT_SCENARIO
#define FLOCKXR_DEFAULT_SCENARIO "deploy/scenarios/paper.yaml"
#endif

using namespace flockxr;
namespace fb = flockxr::wire;
using namespace std::chrono_literals;

namespace {

double steady_s() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

double thread_cpu_s() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

double process_cpu_s() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5))];
}

/// The CPU a client thread used while the benchmark measured.
struct CpuWindow {
  bool inside = false;
  double start_s = 0.0, used_s = 0.0;
  void track(bool measuring) {
    if (measuring && !inside) inside = true, start_s = thread_cpu_s();
    if (!measuring && inside) inside = false, used_s += thread_cpu_s() - start_s;
  }
};

struct Totals {
  std::mutex mutex;
  std::vector<double> state_latency_ms;
  std::vector<double> command_latency_ms;
  double client_cpu_s = 0.0;
  std::size_t bytes = 0;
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
  app.add_option("--drones", drones, "Simulated drones at 50 Hz")->check(CLI::Range(1, 100))->capture_default_str();
  app.add_option("--clients", clients, "Spectator clients")->check(CLI::Range(1, 1000))->capture_default_str();
  app.add_option("--duration", duration_s, "Measured seconds")->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  auto loaded = sim::load_scenario(FLOCKXR_DEFAULT_SCENARIO);
  if (!loaded.scenario) {
    std::fprintf(stderr, "flockxr-load: %s\n", loaded.error.c_str());
    return 2;
  }
  sim::Scenario sc = std::move(*loaded.scenario);
  sc.drones.clear();
  for (int i = 0; i < drones; ++i) {  // a lattice of d_ref spacing behind the start
    sim::DroneSpawn spawn;
    spawn.id = "drone" + std::to_string(i);
    spawn.position = Eigen::Vector3d(-1.5 * (i / 4), 1.5 * (i % 4) - 2.25, 1.0);
    sc.drones.push_back(std::move(spawn));
  }

  caf::actor_system_config cfg;
  cfg.set("scheduler.policy", caf::atom("sharing"));  // wakes workers at once: no polling sleeps on the hops
  caf::actor_system system{cfg};
  actors::SessionConfig session;
  session.name = "paper";
  const auto actors = server::spawn_embedded_session(system, sc, session);
  server::NetConfig net;
  net.port = 0;
  server::WsServer web(system, {{"paper", actors.session}}, net);
  const auto started = web.start();
  if (!std::holds_alternative<unsigned short>(started)) {
    std::fprintf(stderr, "flockxr-load: %s\n", std::get<std::string>(started).c_str());
    return 1;
  }
  const unsigned short port = std::get<unsigned short>(started);

  Totals totals;
  std::atomic<bool> measuring{false}, done{false};
  std::vector<std::thread> threads;
  for (int c = 0; c < clients; ++c) {
    threads.emplace_back([&] {
      client::WsClient ws;
      if (!ws.connect("127.0.0.1", port).empty()) return;
      ws.send(hello(session::Role::kSpectator));
      std::vector<double> latency;
      std::size_t bytes = 0;
      CpuWindow cpu;
      while (!done) {
        cpu.track(measuring);
        auto f = ws.receive(50ms);
        if (!f || !measuring) continue;
        bytes += f->size();
        const auto* e = fb::GetEnvelope(f->data());
        if (e->message_type() == fb::Message::TeamState)
          latency.push_back(1e3 * (steady_s() - e->message_as_TeamState()->stamp_s()));
      }
      std::lock_guard<std::mutex> lock(totals.mutex);
      totals.state_latency_ms.insert(totals.state_latency_ms.end(), latency.begin(), latency.end());
      totals.bytes += bytes;
      totals.client_cpu_s += cpu.used_s;
    });
  }
  // The operator: flips the marker from one side of the team to the other every 0.5 s.
  threads.emplace_back([&] {
    client::WsClient ws;
    if (!ws.connect("127.0.0.1", port).empty()) return;
    ws.send(hello(session::Role::kOperator));
    ws.send(protocol::TakeControl{protocol::ControlAction::kAcquire, 0, 0});
    CpuWindow cpu;
    std::uint64_t epoch = 0;
    Eigen::Vector3d bar = Eigen::Vector3d::Zero();
    double side = 1.0, sent_at = 0.0, next_flip = steady_s() + 1.0;
    bool waiting = false;
    std::vector<double> latency;
    while (!done) {
      cpu.track(measuring);
      if (auto f = ws.receive(5ms)) {
        const auto* e = fb::GetEnvelope(f->data());
        if (e->message_type() == fb::Message::ControlStatus && e->message_as_ControlStatus()->has_holder())
          epoch = e->message_as_ControlStatus()->epoch();
        if (e->message_type() == fb::Message::TeamState) {
          const auto* t = e->message_as_TeamState();
          bar = Eigen::Vector3d(t->barycenter()->x(), t->barycenter()->y(), t->barycenter()->z());
          if (waiting && t->user_force()->y() * side > 0.0) {
            latency.push_back(1e3 * (steady_s() - sent_at));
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
        next_flip = sent_at + 0.5;
      }
    }
    std::lock_guard<std::mutex> lock(totals.mutex);
    totals.command_latency_ms = latency;
    totals.client_cpu_s += cpu.used_s;
  });

  std::this_thread::sleep_for(2s);  // joins and the first plans
  const double cpu0 = process_cpu_s(), main0 = thread_cpu_s(), t0 = steady_s();
  measuring = true;
  std::this_thread::sleep_for(std::chrono::duration<double>(duration_s));
  measuring = false;
  const double wall = steady_s() - t0, cpu = process_cpu_s() - cpu0, main_cpu = thread_cpu_s() - main0;
  std::this_thread::sleep_for(100ms);  // every client closes its CPU window
  done = true;
  for (auto& t : threads) t.join();
  web.stop("benchmark over");
  server::stop(actors);

  const double server_cpu = std::max(0.0, cpu - main_cpu - totals.client_cpu_s);
  std::printf("| %d | %d | %.2f | %.2f | %.2f | %.2f | %.0f%% | %.0f |\n", drones, clients,
              percentile(totals.state_latency_ms, 0.5), percentile(totals.state_latency_ms, 0.99),
              percentile(totals.command_latency_ms, 0.5), percentile(totals.command_latency_ms, 0.99),
              100.0 * server_cpu / wall, static_cast<double>(totals.bytes) / clients / wall);
  return 0;
}
