// flockxr-dronesim: N simulated drones on the DDS drone link, from the simulation core and
// the same scenario files as the server. Each speaks its scenario entry's profile: ros2
// (/<id>/odom, /<id>/cloud, /<id>/cmd), mavros (MAVROS' names) or px4 (px4_msgs in NED, as
// PX4's uXRCE-DDS bridge), follows its commands and hovers when they stop.
#include "fleet.hpp"

#include "common/log/log.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <ctime>
#include <iostream>
#include <sstream>

namespace {
std::atomic<bool> g_stop{false};
void on_signal(int) { g_stop = true; }

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}
}  // namespace

int main(int argc, char** argv) {
  using namespace flockxr;
  CLI::App app{"FlockXR drone simulator: simulated drones over DDS, each in its scenario entry's link profile (ros2, mavros, px4)."};
  std::string scenario_path, world_path, drone_list, log_level = "info";
  bool all = false, quiet = false, px4_preflight = false;
  int domain = -1;
  double failsafe_s = 0.5, run_for_s = 0.0;
  app.add_option("--scenario", scenario_path, "Scenario file (drones, dynamics, sensor, world, rate)")->required();
  app.add_option("--drones", drone_list, "Comma-separated drone ids to simulate (default: the scenario's `link: dds` drones)");
  app.add_flag("--all", all, "Simulate every drone of the scenario");
  app.add_option("--world", world_path, "Take the world the cameras see from this scenario file instead");
  app.add_option("--domain", domain, "DDS domain (default: CYCLONEDDS_URI's, else 0)")->check(CLI::Range(0, 232));
  app.add_option("--failsafe-timeout", failsafe_s, "Hover when commands stop for this long [s]")
      ->capture_default_str()->check(CLI::PositiveNumber);
  app.add_option("--run-for", run_for_s, "Stop after this many seconds (0: until SIGINT or SIGTERM)");
  app.add_flag("--px4-preflight-done", px4_preflight,
               "px4 drones start armed and enter offboard at the first heartbeat (else they wait for the admin's arm and offboard)");
  app.add_flag("--quiet", quiet, "Print only the summary");
  app.add_option("--log-level", log_level,
                 "What goes to stderr: error, warn (failsafes, PX4 leaving offboard), info (PX4's commands) or debug")
      ->check(CLI::IsMember({"error", "warn", "info", "debug"}))
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // each report line reaches a log file as it is printed
  log::set_program("flockxr-dronesim");
  log::set_level(*log::parse_level(log_level));

  auto loaded = sim::load_scenario(scenario_path);
  if (!loaded) {
    log::error("dronesim", loaded.error().reason);
    return 2;
  }
  dronesim::FleetConfig config;
  config.scenario = std::move(loaded).value();
  config.world = config.scenario.world;
  config.domain = domain;
  config.failsafe_timeout_s = failsafe_s;
  config.verbose = !quiet;
  config.px4_preflight_done = px4_preflight;
  if (!world_path.empty()) {
    auto other = sim::load_scenario(world_path);
    if (!other) {
      log::error("dronesim", other.error().reason);
      return 2;
    }
    config.world = other->world;
  }
  const auto& spawns = config.scenario.drones;
  const auto wanted = split(drone_list);
  for (const auto& id : wanted)
    if (std::none_of(spawns.begin(), spawns.end(), [&](const sim::DroneSpawn& s) { return s.id == id; })) {
      log::error("dronesim", "--drones: '" + id + "' is not a drone of " + scenario_path);
      return 2;
    }
  for (std::size_t i = 0; i < spawns.size(); ++i) {
    const bool chosen = !wanted.empty() ? std::find(wanted.begin(), wanted.end(), spawns[i].id) != wanted.end()
                                        : all || spawns[i].link == sim::DroneLink::kDds;
    if (chosen) config.drones.push_back(i);
  }
  if (config.drones.empty()) {
    log::error("dronesim", "no drone to simulate (the scenario has no `link: dds` drone; use --drones or --all)");
    return 2;
  }

  auto opened = dronesim::Fleet::open(config);
  if (!opened) {
    log::error("dds", opened.error().reason);
    return 1;
  }
  auto& fleet = **opened;
  std::cout << "flockxr-dronesim: " << config.drones.size() << " drones (";
  for (std::size_t k = 0; k < config.drones.size(); ++k)
    std::cout << (k ? ", " : "") << spawns[config.drones[k]].id << " " << sim::to_string(spawns[config.drones[k]].dds.profile);
  std::cout << ") at " << config.scenario.loop.control_rate_hz << " Hz, clouds at " << config.scenario.sensor.rate_hz
            << " Hz, failsafe after " << failsafe_s << " s" << std::endl;

  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  const std::clock_t cpu0 = std::clock();
  fleet.run(g_stop, run_for_s);
  std::cout << fleet.summary();
  std::cout << "flockxr-dronesim: CPU " << static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC << " s" << std::endl;
  return 0;
}
