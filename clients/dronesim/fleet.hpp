#pragma once

#include "dds/participant.hpp"
#include "dds/wire.hpp"
#include "px4_vehicle.hpp"
#include "drone/core/drone_inbox.hpp"
#include "drone/core/failsafe.hpp"
#include "sim/core/depth_sensor.hpp"
#include "sim/scenario/scenario.hpp"

#include <atomic>
#include <memory>
#include <random>
#include <string>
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
  /// px4 drones: start armed and enter offboard at the first heartbeat (a pilot's preflight
  /// done); otherwise they wait for an arm and an offboard VehicleCommand.
  bool px4_preflight_done = false;
  bool verbose = true;
};

/// N simulated drones on the DDS drone link, as real ones would be, each speaking its
/// scenario entry's profile (sim::DdsDroneLink): it integrates its dynamics at the scenario's
/// control rate toward its newest valid command and heading (or hovers on its failsafe),
/// publishes its odometry every step and its depth cloud at the sensor's rate (each drone on
/// its own phase; in its first cloud frame, a camera's optical frame, when the entry lists
/// one) and reads its commands. ros2 and mavros drones: nav_msgs/Odometry with sensor-data
/// QoS as MAVROS publishes it, clouds likewise, commands read reliable. px4 drones: px4_msgs
/// in NED with PX4's QoS (best effort, transient local), VehicleStatus at 5 Hz and on change,
/// a VehicleCommandAck for each VehicleCommand, offboard left when the heartbeat stops (the
/// failsafe: hold where it is). One thread: commands are taken as they arrive (waitset), the
/// drones step on a fixed period between them.
class Fleet {
 public:
  /// The fleet on its own participant with every drone's readers and writers, or why DDS refused (kIo).
  static Result<std::unique_ptr<Fleet>> open(FleetConfig config);
  ~Fleet();

  /// Flies until `stop` is set or `run_for_s` [s] has passed (0: no limit).
  void run(const std::atomic<bool>& stop, double run_for_s);

  /// Per-drone counters and the command latency (p50, p99 of wall-clock age at arrival).
  std::string summary() const;

 private:
  struct Drone {
    std::string id;
    sim::DdsDroneLink link;
    sim::DroneState state;
    sim::DepthSensor sensor;
    std::mt19937 rng;
    drone::CommandFailsafe failsafe;
    Px4Vehicle px4;
    dds_entity_t odom = 0, cloud = 0, cmd = 0;
    dds_entity_t px4_heartbeat = 0, px4_command = 0, px4_ack = 0, px4_status = 0;  ///< px4 only
    dds::OdometryOut odom_out;
    dds::CloudOut cloud_out;
    Eigen::Isometry3f body_to_cloud = Eigen::Isometry3f::Identity();  ///< into the frame clouds are published in
    drone::LinkCounters counters;
    std::vector<double> latency_ms;
    bool was_engaged = true;
    bool was_offboard = false;
    double next_cloud_s = 0.0;   ///< steady clock [s]
    double next_status_s = 0.0;  ///< px4: the next VehicleStatus [s]
  };

  Fleet(FleetConfig config, dds::Entity participant);
  Result<void> add(const sim::DroneSpawn& spawn, std::size_t index);
  void take_commands(Drone& d, double now_s);
  void take_px4_inputs(Drone& d, double now_s);
  void publish_px4_status(Drone& d);
  void step(double dt_s, double now_s);

  FleetConfig config_;
  dds::Entity participant_;
  dds::Entity waitset_;
  std::vector<std::unique_ptr<Drone>> drones_;
};

}  // namespace flockxr::dronesim
