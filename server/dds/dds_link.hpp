#pragma once

#include "drone/core/drone_inbox.hpp"
#include "dds/link_sample.hpp"
#include "dds/participant.hpp"
#include "dds/sample_tap.hpp"
#include "drone/remote_drone_interface.hpp"
#include "sim/scenario/scenario.hpp"

#include <array>
#include <atomic>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace flockxr::dds {

struct DdsLinkConfig {
  int domain = -1;            ///< DDS domain id; negative: CYCLONEDDS_URI's, else 0
  Discovery discovery;        ///< multicast discovery and peers beyond CYCLONEDDS_URI's
  drone::LinkLimits limits;   ///< validation and the silence watchdog (lost_after_s)
  double watchdog_period_s = 0.05;  ///< how often silence is checked [s]
  bool verbose = true;        ///< joins, losses and first refusals logged (component "dds")
};

/// Writes a drone's command set-point (with its heading) on the drone's command topic; for a
/// px4 drone also the OffboardControlMode heartbeat, with every set-point (the team loop's
/// rate, >= 2 Hz: when the loop stops, PX4 leaves offboard). Safe from any thread; never
/// blocks longer than the writer's reliability blocking time (2 ms).
using CommandSink = std::function<void(const sim::DroneCommand&)>;

/// What a PX4 drone answered or reported, one line for the session's status
/// ("drone0: PX4 accepted arm", "drone0: PX4 armed, mode offboard").
using Px4ReportSink = std::function<void(const std::string& drone, const std::string& text)>;

/// An action on a PX4 drone that only an admin may ask for: FlockXR never arms or switches
/// mode by itself.
enum class Px4Action { kArm, kDisarm, kOffboard, kHold };

/// The server's DDS drone link: one participant; per drone, by its profile (sim::DdsDroneLink),
/// readers of its odometry and cloud topics and a writer of its command topic (px4: also the
/// heartbeat and VehicleCommand writers, VehicleStatus and VehicleCommandAck readers). One
/// thread of its own waits on a waitset, validates each sample through the drone's DroneInbox
/// (frames, ranges; PX4's NED/FRD converted to ENU/FLU first) and hands the result to the
/// drone's actor with anon_send ((odom, DroneState, stamp), (cloud, Cloud, Isometry3d),
/// (lost)); it never waits on an actor. A drone silent for limits.lost_after_s is reported
/// lost; its next valid odometry rejoins it. on_sample() taps every sample it takes or writes.
class DdsLink {
 public:
  /// The link on its own participant, or why the participant could not be made (kIo).
  static Result<std::unique_ptr<DdsLink>> open(const DdsLinkConfig& config);
  ~DdsLink();
  DdsLink(const DdsLink&) = delete;
  DdsLink& operator=(const DdsLink&) = delete;

  /// Adds the `link: dds` drone `drone` before start(): `spawn` gets the drone's command sink
  /// and returns the actor that receives its samples; or why not (running already, kRefused; a
  /// reader or writer DDS refused, kIo).
  Result<void> add_drone(const sim::DroneSpawn& drone, const std::function<actors::remote_drone_actor(CommandSink)>& spawn);

  /// Where PX4's answers and state changes go (before start()).
  void on_px4_report(Px4ReportSink sink) { px4_reports_ = std::move(sink); }
  /// Sends `action` to the px4 drone `id` (VehicleCommand), or says why not (unknown drone,
  /// kNotFound; not px4, kRefused; write failed, kIo). Safe from any thread.
  Result<void> px4_action(const std::string& id, Px4Action action);

  /// Shows `tap` every sample the link takes from DDS (odometry, clouds, PX4's status and
  /// acks) and every sample it writes (commands; px4: set-points, heartbeats, VehicleCommands)
  /// as its CDR bytes (LinkSample). Received samples are shown as Cyclone received them (after
  /// its own check on arrival: a sample that is not valid CDR of the type never reaches the
  /// link; one from a big-endian writer comes byte-swapped to little endian, header 00 01),
  /// before and whatever the link's validation makes of them: a refused sample (NaN, sizes,
  /// frames, too many points) is recorded too and counted as refused as before. Written
  /// samples are shown once dds_write succeeded (a failed write is only counted).
  /// The tap runs on the link's thread (received samples) and on whichever thread calls a
  /// CommandSink or px4_action() (written ones), concurrently: it must be thread-safe and
  /// cheap (it delays the link's thread and the drone actors' writes). Set it before start()
  /// to see every sample; setting it is safe at any time (an empty one turns tapping off).
  /// Without a tap nothing extra is done: readers take on Cyclone's loan (dds_take) and
  /// writers dds_write, as without this call. With one, readers take the serialized samples
  /// (dds_takecdr: one copy of the bytes, the one deserialization dds_take does) and each
  /// written sample is serialized a second time for the tap (serialize_cdr).
  void on_sample(SampleTap tap) { tap_->set(std::move(tap)); }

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
  void take_px4_odometry(std::size_t i);
  void take_clouds(std::size_t i);
  void take_px4_reports(std::size_t i);
  void accept_odometry(std::size_t i, const drone::OdometryView& odom, double wall_s);

  struct Drone {
    std::string id;
    sim::DdsDroneLink link;
    actors::remote_drone_actor actor;
    dds_entity_t odom = 0, cloud = 0, cmd = 0;
    dds_entity_t px4_heartbeat = 0, px4_command = 0, px4_ack = 0, px4_status = 0;  ///< px4 only
    /// The readers and writers as the tap names their samples (same order as the handles).
    TapEndpoint odom_tap, cloud_tap, cmd_tap, heartbeat_tap, command_tap, ack_tap, status_tap;
    std::uint8_t px4_arming = 0, px4_nav = 0;  ///< the last VehicleStatus seen (0: none)
    drone::DroneInbox inbox;
    std::shared_ptr<std::atomic<std::uint64_t>> commands_written, command_errors;
    std::array<bool, drone::kRefusalKinds> reported{};
  };

  DdsLinkConfig config_;
  Entity participant_;
  Entity waitset_;
  dds_entity_t guard_ = 0;
  std::vector<std::unique_ptr<Drone>> drones_;
  Px4ReportSink px4_reports_;
  /// on_sample's tap, shared with the command sinks (which may outlive the link).
  std::shared_ptr<TapSlot> tap_ = std::make_shared<TapSlot>();
  /// Age of accepted odometry at arrival (wall clocks), 0.05 ms bins up to 200 ms.
  static constexpr double kAgeBinMs = 0.05;
  std::array<std::uint64_t, 4000> odometry_age_{};
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace flockxr::dds
