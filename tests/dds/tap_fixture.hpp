#pragma once

// The server's DDS link with its tap, on a loopback domain, and the drones' side in the same
// process (a participant of its own): drone0 speaks the ros2 profile, drone1 the px4 one.
// exchange() sends fixed samples both ways, so that tests check the tapped bytes by value:
//   drone0 -> link  /drone0/odom   Odometry, position kOdomPosition, frames "map" and
//                                  "drone0/base_link"; then one with x NaN (refused)
//                   /drone0/cloud  PointCloud2 of kCloudPoints xyz float32 points (cloud_point(i))
//                                  in "drone0/base_link"
//   link -> drone0  /drone0/cmd    MultiDOFJointTrajectory of kCommand (joint "drone0", frame "map")
//   drone1 -> link  /drone1/fmu/out/vehicle_odometry     position kPx4Position (NED)
//                   /drone1/fmu/out/vehicle_status       armed (2), offboard (14)
//                   /drone1/fmu/out/vehicle_command_ack  command 400 accepted
//   link -> drone1  /drone1/fmu/in/offboard_control_mode position true
//                   /drone1/fmu/in/trajectory_setpoint   kCommand in NED (kCommandNed)
//                   /drone1/fmu/in/vehicle_command       arm: command 400, param1 1

#include "common/core/result.hpp"
#include "common/message_types.hpp"
#include "dds/dds_link.hpp"

#include <Eigen/Core>
#include <caf/all.hpp>

#include <map>
#include <memory>
#include <mutex>
#include <vector>

namespace flockxr::dds::test {

inline const Eigen::Vector3d kOdomPosition{1.5, -2.25, 3.0};  ///< drone0's odometry [m, ENU]
inline constexpr std::size_t kCloudPoints = 37;
/// drone0's cloud point i [m, body FLU].
inline Eigen::Vector3f cloud_point(std::size_t i) { return {0.25f * static_cast<float>(i), 1.0f, -0.5f}; }
inline const Eigen::Vector3d kCommandPosition{4.0, 5.0, 6.5};  ///< both drones' command [m, ENU]
inline const Eigen::Vector3d kCommandNed{5.0, 4.0, -6.5};      ///< drone1's set-point [m, NED]
inline const Eigen::Vector3d kCommandVelocity{0.25, -0.5, 0.0};  ///< [m/s, ENU]
inline constexpr double kCommandYaw = 0.5;                      ///< [rad, ENU]
inline const Eigen::Vector3f kPx4Position{1.0f, 2.0f, -3.0f};  ///< drone1's odometry [m, NED]
/// Samples exchange() makes the link take (6) and write (4).
inline constexpr std::size_t kReceived = 6, kWritten = 4;

class TapFixture {
 public:
  /// The link on `domain` (CYCLONEDDS_URI's loopback configuration) with both drones, started.
  static Result<std::unique_ptr<TapFixture>> open(int domain);
  ~TapFixture();
  TapFixture(const TapFixture&) = delete;
  TapFixture& operator=(const TapFixture&) = delete;

  /// Sends the samples above (once every reader and writer matched) and waits up to
  /// `timeout_s` [s] until the tap saw kReceived + kWritten samples and the drones' readers
  /// took each of the link's.
  Result<void> exchange(double timeout_s);
  /// Stops the link (no sample is tapped afterwards).
  void stop() { link_->stop(); }

  /// What the tap saw, in its order.
  std::vector<LinkSample> samples() const;
  /// The bytes the drones' readers took (dds_takecdr) from the link's writer on `topic` (ROS 2
  /// name): the wire's view of what the link wrote; empty if none.
  std::vector<std::uint8_t> on_wire(const std::string& topic) const;
  /// What the drones' side wrote on `topic`, in order, serialized with serialize_cdr.
  std::vector<std::vector<std::uint8_t>> sent(const std::string& topic) const;
  DdsLink& link() { return *link_; }

 private:
  TapFixture() = default;
  Result<void> make_drone_side(int domain);
  Result<void> wait_matched(double timeout_s) const;
  /// Takes what the link wrote into wire_; true once every reader got its sample.
  bool take_link_writes();
  /// Writes `sample` on `writer` and keeps its serialize_cdr bytes in sent_[topic].
  Result<void> send(dds_entity_t writer, const std::string& topic, const dds_topic_descriptor_t& type, const void* sample);

  actors::ActorSystemConfig caf_config_;
  std::unique_ptr<caf::actor_system> system_;
  std::vector<actors::remote_drone_actor> actors_;
  std::vector<CommandSink> sinks_;
  std::unique_ptr<DdsLink> link_;
  mutable std::mutex mutex_;
  std::vector<LinkSample> samples_;
  Entity drones_;  ///< the drones' participant
  dds_entity_t odom0_ = 0, cloud0_ = 0, cmd0_ = 0;
  dds_entity_t odom1_ = 0, status1_ = 0, ack1_ = 0, setpoint1_ = 0, heartbeat1_ = 0, command1_ = 0;
  std::map<std::string, std::vector<std::uint8_t>> wire_;
  std::map<std::string, std::vector<std::vector<std::uint8_t>>> sent_;
};

}  // namespace flockxr::dds::test
