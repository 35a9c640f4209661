#pragma once

#include "drone/core/drone_inbox.hpp"
#include "dds/participant.hpp"

#include <caf/all.hpp>

#include <array>
#include <atomic>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <variant>
#include <vector>

namespace flockxr::dds {

struct DdsLinkConfig {
  int domain = -1;            ///< DDS domain id; negative: CYCLONEDDS_URI's, else 0
  drone::LinkLimits limits;   ///< validation and the silence watchdog (lost_after_s)
  double watchdog_period_s = 0.05;  ///< how often silence is checked [s]
  bool verbose = true;        ///< joins, losses and first refusals on stdout
};

/// Writes a drone's command set-point (rt/<drone>/cmd). Safe from any thread; never blocks
/// longer than the writer's reliability blocking time (2 ms).
using CommandSink = std::function<void(const sim::DroneCommand&)>;

/// The server's DDS drone link: one participant; per drone, readers of rt/<drone>/odom and
/// rt/<drone>/cloud and a writer of rt/<drone>/cmd. One thread of its own waits on a waitset,
/// validates each sample through the drone's DroneInbox and hands the result to the drone's
/// actor with anon_send ((odom, DroneState, stamp), (cloud, Cloud, Isometry3d), (lost)); it
/// never waits on an actor. A drone silent for limits.lost_after_s is reported lost; its next
/// valid odometry rejoins it.
class DdsLink {
 public:
  static std::variant<std::unique_ptr<DdsLink>, std::string> open(const DdsLinkConfig& config);
  ~DdsLink();
  DdsLink(const DdsLink&) = delete;
  DdsLink& operator=(const DdsLink&) = delete;

  /// Adds drone `id` before start(): `spawn` gets the drone's command sink and returns the
  /// actor that receives its samples. Returns an error ("" on success).
  std::string add_drone(const std::string& id, const std::function<caf::actor(CommandSink)>& spawn);

  /// Starts the link's thread.
  void start();
  /// Stops and joins it (idempotent); the actors get nothing afterwards.
  void stop();

  std::size_t drones() const { return drones_.size(); }
  /// Per-drone counters, one line each, and the odometry's age at arrival (p50, p99; after
  /// stop(): exact).
  std::string summary() const;
  /// Every drone's counters added up (after stop()).
  drone::LinkCounters totals() const;

 private:
  explicit DdsLink(const DdsLinkConfig& config, Entity participant);
  void run();
  void take_odometry(std::size_t i);
  void take_clouds(std::size_t i);

  struct Drone {
    std::string id;
    caf::actor actor;
    dds_entity_t odom = 0, cloud = 0, cmd = 0;
    drone::DroneInbox inbox;
    std::shared_ptr<std::atomic<std::uint64_t>> commands_written, command_errors;
    std::array<bool, drone::kRefusalKinds> reported{};
  };

  DdsLinkConfig config_;
  Entity participant_;
  Entity waitset_;
  dds_entity_t guard_ = 0;
  std::vector<std::unique_ptr<Drone>> drones_;
  /// Age of accepted odometry at arrival (wall clocks), 0.05 ms bins up to 200 ms.
  static constexpr double kAgeBinMs = 0.05;
  std::array<std::uint64_t, 4000> odometry_age_{};
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace flockxr::dds
