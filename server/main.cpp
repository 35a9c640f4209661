// flockxr-server: one session of the paper's scenario with its drones simulated in-process,
// served over HTTP + WebSocket.
#include "embedded/embedded_session.hpp"
#include "net/ws_server.hpp"
#include "sim/scenario/scenario.hpp"

#include <CLI/CLI.hpp>
#include <caf/all.hpp>

#include <atomic>
#include <chrono>
#include <csignal>
#include <iostream>
#include <thread>
#include <variant>

#ifndef FLOCKXR_DEFAULT_SCENARIO
#define FLOCKXR_DEFAULT_SCENARIO "deploy/scenarios/paper.yaml"
#endif

namespace {
std::atomic<bool> g_stop{false};
void on_signal(int) { g_stop = true; }
}  // namespace

int main(int argc, char** argv) {
  using namespace flockxr;
  CLI::App app{"FlockXR server: shared control of a simulated drone team over WebSocket."};
  std::string scenario_path = FLOCKXR_DEFAULT_SCENARIO, session_name = "paper";
  std::string operator_token, admin_token, spectator_token;
  server::NetConfig net;
  double run_for_s = 0.0;
  app.add_option("--scenario", scenario_path, "Scenario file (YAML)")->capture_default_str();
  app.add_option("--session", session_name, "Name of the session clients join")->capture_default_str();
  app.add_option("--address", net.address, "Address to listen on")->capture_default_str();
  app.add_option("--port", net.port, "Port (0: any free port)")->capture_default_str();
  app.add_option("--operator-token", operator_token, "Token operators must present (empty: none)");
  app.add_option("--admin-token", admin_token, "Token admins must present (empty: none)");
  app.add_option("--spectator-token", spectator_token, "Token spectators must present (empty: none)");
  app.add_option("--run-for", run_for_s, "Stop after this many seconds (0: until SIGINT/SIGTERM)");
  CLI11_PARSE(app, argc, argv);

  const auto loaded = sim::load_scenario(scenario_path);
  if (!loaded.scenario) {
    std::cerr << "flockxr-server: " << loaded.error << "\n";
    return 2;
  }
  caf::actor_system_config cfg;
  caf::actor_system system{cfg};
  actors::SessionConfig session;
  session.name = session_name;
  session.tokens[session::Role::kOperator] = operator_token;
  session.tokens[session::Role::kAdmin] = admin_token;
  session.tokens[session::Role::kSpectator] = spectator_token;
  const auto actors = server::spawn_embedded_session(system, *loaded.scenario, session);

  server::WsServer web(system, actors.session, net);
  const auto started = web.start();
  if (const auto* why = std::get_if<std::string>(&started)) {
    std::cerr << "flockxr-server: " << *why << "\n";
    server::stop(actors);
    return 1;
  }
  const unsigned short port = std::get<unsigned short>(started);
  std::cout << "flockxr-server: session '" << session_name << "' (" << loaded.scenario->drones.size()
            << " simulated drones) on http://" << net.address << ":" << port << "/  WebSocket ws://" << net.address
            << ":" << port << "/ws" << std::endl;

  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  const auto start = std::chrono::steady_clock::now();
  while (!g_stop && (run_for_s <= 0.0 || std::chrono::steady_clock::now() - start < std::chrono::duration<double>(run_for_s)))
    std::this_thread::sleep_for(std::chrono::milliseconds(50));

  std::cout << "flockxr-server: shutting down" << std::endl;
  web.stop("the server is shutting down");  // clients are told why; the team stops with its actors
  server::stop(actors);
  return 0;
}
