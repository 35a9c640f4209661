#pragma once

#include "dds/participant.hpp"
#include "dds/wire.hpp"
#include "drone/core/drone_inbox.hpp"
#include "drone/core/failsafe.hpp"
#include "sim/core/depth_sensor.hpp"
#include "sim/scenario/scenario.hpp"

#include <atomic>
#include <memory>
#include <random>
#include <string>
#include <variant>
#include <vector>

namespace flockxr::dronesim {

/// What the simulated fleet flies.
struct FleetConfig {
  sim::Scenario scenario;              ///< dynamics, sensor, control rate and the drones' spawns
  std::vector<std::size_t> drones;     ///< indices into scenario.drones to simulate
  sim::World world;                    ///< what the drones' cameras see
  int domain = -1;                     ///< DDS domain; negative: CYCLONEDDS_URI's, else 0
  double failsafe_timeout_s = 0.5;     ///< hover when commands stop for this long [s]
  drone::LinkLimits limits;            ///< commands are validated like the server's samples
  bool verbose = true;
};

/// N simulated drones on the DDS drone link, as real ones would be: each integrates its
/// dynamics at the scenario's control rate toward its newest valid command (or hovers on its
/// failsafe), publishes rt/<id>/odom every step and its depth cloud rt/<id>/cloud at the
/// sensor's rate (each drone on its own phase), and reads rt/<id>/cmd. One thread: commands are taken as they arrive
/// (waitset), the drones step on a fixed period between them.
class Fleet {
 public:
  static std::variant<std::unique_ptr<Fleet>, std::string> open(FleetConfig config);
  ~Fleet();

  /// Flies until `stop` is set or `run_for_s` [s] has passed (0: no limit).
  void run(const std::atomic<bool>& stop, double run_for_s);

  /// Per-drone counters and the command latency (p50, p99 of wall-clock age at arrival).
  std::string summary() const;

 private:
  struct Drone {
    std::string id;
    sim::DroneState state;
    sim::DepthSensor sensor;
    std::mt19937 rng;
    drone::CommandFailsafe failsafe;
    dds_entity_t odom = 0, cloud = 0, cmd = 0;
    dds::OdometryOut odom_out;
    dds::CloudOut cloud_out;
    drone::LinkCounters counters;
    std::vector<double> latency_ms;
    bool was_engaged = true;
    double next_cloud_s = 0.0;  ///< steady clock [s]
  };

  Fleet(FleetConfig config, dds::Entity participant);
  void take_commands(Drone& d, double now_s);
  void step(double dt_s, double now_s);

  FleetConfig config_;
  dds::Entity participant_;
  dds::Entity waitset_;
  std::vector<std::unique_ptr<Drone>> drones_;
};

}  // namespace flockxr::dronesim
