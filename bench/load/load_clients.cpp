// flockxr-load-clients: spectators of a running flockxr-server, spread over several processes,
// so that the load generator's own threads can be told apart from the server's work.
//
// The parent starts --processes children of itself, each with its share of --clients spectator
// connections (one thread each), and runs one operator that flips the marker from side to side
// every 0.5 s. Every process measures over the same window of the steady clock (shared by all
// processes of the machine): the latency from a drone state's stamp to its arrival (TeamState),
// the bytes each client received, how many were closed by the server, and its own CPU. The
// parent merges them and prints one table row; with --server-pid it reads the server's CPU over
// the window from /proc, so the row says which side used the cores.
#include "../measure.hpp"
#include "protocol/messages.hpp"
#include "ws_client.hpp"

#include "flockxr_generated.h"

#include <CLI/CLI.hpp>

#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <mutex>
#include <sstream>
#include <string>
#include <sys/resource.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>
#include <vector>

using namespace flockxr;
using namespace flockxr::bench;
using namespace std::chrono_literals;
namespace fb = flockxr::wire;

namespace {

/// What one process measured over the window.
struct Measured {
  std::size_t clients = 0;     ///< connections that joined
  std::size_t failed = 0;      ///< connections that could not connect or join
  std::size_t closed = 0;      ///< connections the server closed before the window ended
  double cpu_s = 0.0;          ///< this process's CPU over the window [s]
  std::vector<double> rates;   ///< bytes per second received, one per joined client
  std::vector<double> latency_ms;  ///< drone state stamp to arrival [ms]
};

double process_cpu_s() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

/// utime + stime of process `pid` [s] from /proc; NAN when it cannot be read.
double pid_cpu_s(long pid) { return pid <= 0 ? NAN : proc_stat_cpu_s("/proc/" + std::to_string(pid) + "/stat"); }

void sleep_until_steady(double t) {
  const double now = steady_s();
  if (t > now) std::this_thread::sleep_for(std::chrono::duration<double>(t - now));
}

struct Window {
  double start_s = 0.0, end_s = 0.0;  ///< steady clock [s]
};

/// `count` spectators of `session` on 127.0.0.1:port, measured over `window`.
Measured run_spectators(unsigned short port, const std::string& session, std::size_t count, Window window) {
  Measured out;
  std::mutex mutex;
  std::vector<std::thread> threads;
  for (std::size_t c = 0; c < count; ++c) {
    threads.emplace_back([&] {
      client::WsClient ws;
      protocol::Hello hello;
      hello.session = session;
      bool joined = ws.connect("127.0.0.1", port).ok() && ws.send(hello).empty();
      std::vector<double> latency;
      std::size_t bytes = 0;
      bool closed_early = false;
      while (joined && steady_s() < window.end_s) {
        auto f = ws.receive(50ms);
        if (!f) {
          if (ws.closed()) {
            closed_early = true;
            break;
          }
          continue;
        }
        const double now = steady_s();
        if (now < window.start_s) continue;
        bytes += f->size();
        const auto* e = fb::GetEnvelope(f->data());
        if (e->message_type() == fb::Message::TeamState)
          latency.push_back(1e3 * (now - e->message_as_TeamState()->stamp_s()));
      }
      std::lock_guard lock(mutex);
      if (!joined) {
        ++out.failed;
        return;
      }
      ++out.clients;
      if (closed_early) ++out.closed;
      out.rates.push_back(static_cast<double>(bytes) / (window.end_s - window.start_s));
      out.latency_ms.insert(out.latency_ms.end(), latency.begin(), latency.end());
    });
  }
  sleep_until_steady(window.start_s);
  const double cpu0 = process_cpu_s();
  for (auto& t : threads) t.join();
  out.cpu_s = process_cpu_s() - cpu0;
  return out;
}

/// The operator's latencies from a user_target to the first TeamState whose user force points
/// its way [ms], and why there are none when it could not take control.
struct OperatorResult {
  std::vector<double> latency_ms;
  std::size_t sent = 0;
  std::string problem;
};

OperatorResult run_operator(unsigned short port, const std::string& session, Window window) {
  OperatorResult out;
  client::WsClient ws;
  if (const auto connected = ws.connect("127.0.0.1", port); !connected) {
    out.problem = "the operator could not connect: " + connected.error().reason;
    return out;
  }
  protocol::Hello hello;
  hello.session = session;
  hello.role = session::Role::kOperator;
  ws.send(hello);
  ws.send(protocol::TakeControl{protocol::ControlAction::kAcquire, 0, 0});
  std::uint64_t epoch = 0;
  Eigen::Vector3d bar = Eigen::Vector3d::Zero();
  double side = 1.0, sent_at = 0.0, next_flip = steady_s() + 1.0;
  bool waiting = false;
  while (steady_s() < window.end_s) {
    if (auto f = ws.receive(5ms)) {
      const auto* e = fb::GetEnvelope(f->data());
      if (e->message_type() == fb::Message::ControlStatus && e->message_as_ControlStatus()->has_holder())
        epoch = e->message_as_ControlStatus()->epoch();
      if (e->message_type() == fb::Message::Error && out.problem.empty())
        out.problem = "the server refused: " + std::string(e->message_as_Error()->reason()->c_str());
      if (e->message_type() == fb::Message::TeamState) {
        const auto* t = e->message_as_TeamState();
        bar = Eigen::Vector3d(t->barycenter()->x(), t->barycenter()->y(), t->barycenter()->z());
        if (waiting && t->user_force()->y() * side > 0.0) {
          out.latency_ms.push_back(1e3 * (steady_s() - sent_at));
          waiting = false;
        }
      }
    } else if (ws.closed()) {
      out.problem = "the server closed the operator's connection";
      return out;
    }
    if (epoch != 0 && steady_s() >= next_flip) {
      side = -side;
      ws.send(protocol::TakeControl{protocol::ControlAction::kKeepAlive, epoch, 0});
      ws.send(protocol::UserTarget{epoch, bar + Eigen::Vector3d(0, side, 0), Eigen::Vector3d::Zero()});
      sent_at = steady_s();
      waiting = sent_at >= window.start_s;
      out.sent += waiting ? 1 : 0;
      next_flip = sent_at + 0.5;
    }
  }
  if (epoch == 0 && out.problem.empty()) out.problem = "the operator never held control";
  return out;
}

/// A child's result as text: one header line, then the rates, then the latencies.
void write_measured(const Measured& m, const std::string& path) {
  std::ofstream out(path);
  out << m.clients << ' ' << m.failed << ' ' << m.closed << ' ' << m.cpu_s << ' ' << m.rates.size() << ' '
      << m.latency_ms.size() << '\n';
  for (double r : m.rates) out << r << '\n';
  for (double l : m.latency_ms) out << l << '\n';
}

bool read_measured(const std::string& path, Measured& m) {
  std::ifstream in(path);
  std::size_t rates = 0, latencies = 0;
  if (!(in >> m.clients >> m.failed >> m.closed >> m.cpu_s >> rates >> latencies)) return false;
  m.rates.resize(rates);
  m.latency_ms.resize(latencies);
  for (double& r : m.rates) in >> r;
  for (double& l : m.latency_ms) in >> l;
  return static_cast<bool>(in);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Spectators of a running flockxr-server on 127.0.0.1, spread over processes."};
  unsigned short port = 0;
  std::string session = "paper";
  std::size_t clients = 100, processes = 4;
  double duration_s = 10.0, warmup_s = 3.0;
  long server_pid = 0;
  std::string label = "-";
  // The child's part (set by the parent).
  double child_start = 0.0, child_end = 0.0;
  std::string child_out;
  app.add_option("--port", port, "The server's port on 127.0.0.1")->required();
  app.add_option("--session", session, "Session to join")->capture_default_str();
  app.add_option("--clients", clients, "Spectators in all")->check(CLI::Range(1, 5000))->capture_default_str();
  app.add_option("--processes", processes, "Processes the spectators are spread over")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  app.add_option("--duration", duration_s, "Measured seconds")->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--warmup", warmup_s, "Seconds for the joins before the window")->check(CLI::NonNegativeNumber)->capture_default_str();
  app.add_option("--server-pid", server_pid, "The server's process id: its CPU over the window");
  app.add_option("--label", label, "First column of the row (e.g. the drone count)");
  app.add_option("--child-window", child_start, "(internal) the window's start on the steady clock [s]")->group("");
  app.add_option("--child-end", child_end, "(internal) the window's end [s]")->group("");
  app.add_option("--child-out", child_out, "(internal) where the child writes what it measured")->group("");
  CLI11_PARSE(app, argc, argv);

  if (!child_out.empty()) {
    write_measured(run_spectators(port, session, clients, {child_start, child_end}), child_out);
    return 0;
  }

  const Window window{steady_s() + warmup_s, steady_s() + warmup_s + duration_s};
  char dir_template[] = "/tmp/flockxr-load-XXXXXX";
  if (!mkdtemp(dir_template)) {
    std::fprintf(stderr, "flockxr-load-clients: cannot make a temporary folder: %s\n", std::strerror(errno));
    return 1;
  }
  const std::string dir = dir_template;
  std::vector<pid_t> children;
  for (std::size_t p = 0; p < processes; ++p) {
    const std::size_t share = clients / processes + (p < clients % processes ? 1 : 0);
    if (share == 0) continue;
    const std::vector<std::string> args = {"/proc/self/exe", "--port", std::to_string(port), "--session", session,
                                           "--clients", std::to_string(share), "--child-window", std::to_string(window.start_s),
                                           "--child-end", std::to_string(window.end_s), "--child-out",
                                           dir + "/" + std::to_string(p)};
    const pid_t pid = fork();
    if (pid < 0) {
      std::fprintf(stderr, "flockxr-load-clients: fork: %s\n", std::strerror(errno));
      return 1;
    }
    if (pid == 0) {
      std::vector<char*> argv_child;
      for (const auto& a : args) argv_child.push_back(const_cast<char*>(a.c_str()));
      argv_child.push_back(nullptr);
      execv("/proc/self/exe", argv_child.data());
      _exit(127);
    }
    children.push_back(pid);
  }
  OperatorResult op;
  std::thread operator_thread([&] { op = run_operator(port, session, window); });
  sleep_until_steady(window.start_s);
  const double server0 = pid_cpu_s(server_pid), wall0 = steady_s();
  sleep_until_steady(window.end_s);
  const double server_cpu = pid_cpu_s(server_pid) - server0, wall = steady_s() - wall0;
  operator_thread.join();

  Measured all;
  std::size_t lost_children = 0;
  for (std::size_t i = 0; i < children.size(); ++i) {
    int status = 0;
    waitpid(children[i], &status, 0);
    Measured m;
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || !read_measured(dir + "/" + std::to_string(i), m)) {
      ++lost_children;
      continue;
    }
    all.clients += m.clients;
    all.failed += m.failed;
    all.closed += m.closed;
    all.cpu_s += m.cpu_s;
    all.rates.insert(all.rates.end(), m.rates.begin(), m.rates.end());
    all.latency_ms.insert(all.latency_ms.end(), m.latency_ms.begin(), m.latency_ms.end());
    std::remove((dir + "/" + std::to_string(i)).c_str());
  }
  rmdir(dir.c_str());

  const auto ms = [](const std::vector<double>& v, double q) {
    char text[32];
    if (v.empty()) return std::string("-");
    std::snprintf(text, sizeof text, "%.2f", percentile(v, q));
    return std::string(text);
  };
  std::printf("| %s | %zu | %zu | %s | %s | %s | %s (%zu of %zu) | %s | %.0f | %.0f / %.0f | %zu closed, %zu failed | %.1f%% |\n",
              label.c_str(), clients, processes, ms(all.latency_ms, 0.5).c_str(), ms(all.latency_ms, 0.99).c_str(),
              ms(op.latency_ms, 0.5).c_str(), ms(op.latency_ms, 0.99).c_str(), op.latency_ms.size(), op.sent,
              std::isnan(server_cpu) ? "-" : (std::to_string(static_cast<int>(std::lround(100.0 * server_cpu / wall))) + "%").c_str(),
              percentile(all.rates, 0.5), percentile(all.rates, 0.0), percentile(all.rates, 1.0), all.closed, all.failed,
              100.0 * all.cpu_s / wall);
  if (!op.problem.empty()) std::printf("# operator: %s\n", op.problem.c_str());
  if (lost_children > 0) std::printf("# %zu client processes failed\n", lost_children);
  return lost_children > 0 || all.clients == 0 ? 1 : 0;
}
