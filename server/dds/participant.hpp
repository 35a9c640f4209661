#pragma once

// Cyclone DDS entities as FlockXR uses them: a participant that a ROS 2 graph recognises,
// ROS 2's QoS profiles and topic names.

#include "common/core/result.hpp"
#include <dds/dds.h>

#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace flockxr::dds {

/// An owned Cyclone DDS entity; deleting it deletes its children (readers, writers, ...).
class Entity {
 public:
  Entity() = default;
  explicit Entity(dds_entity_t handle) : handle_(handle) {}
  Entity(Entity&& o) noexcept : handle_(std::exchange(o.handle_, 0)) {}
  Entity& operator=(Entity&& o) noexcept {
    if (this != &o) reset(), handle_ = std::exchange(o.handle_, 0);
    return *this;
  }
  Entity(const Entity&) = delete;
  Entity& operator=(const Entity&) = delete;
  ~Entity() { reset(); }

  dds_entity_t get() const { return handle_; }
  void reset() {
    if (handle_ > 0) dds_delete(handle_);
    handle_ = 0;
  }

 private:
  dds_entity_t handle_ = 0;
};

/// The QoS of the link's readers and writers (all volatile):
/// - kSensorData: ROS 2's sensor-data profile (best effort, keep last 5). Readers with it
///   match best-effort and reliable writers alike; MAVROS publishes odometry with it.
/// - kDefault: ROS 2's default profile (reliable, keep last 10), for commands.
/// - kPx4Out: what PX4's uXRCE-DDS client writes with (best effort, transient local, keep
///   last 1); flockxr-dronesim's px4 profile writes like it.
enum class Profile { kSensorData, kDefault, kPx4Out };

/// How participants find each other beyond CYCLONEDDS_URI's configuration (which still
/// applies; these are added to it).
struct Discovery {
  /// SPDP over multicast, as a stock ROS 2 node discovers (only on a trusted network: anyone
  /// on it sees the drone link). Off: unicast to the configured peers only.
  bool multicast = false;
  std::vector<std::string> peers;  ///< unicast discovery addresses (host names or IPs of the drones)
};

/// A participant in `domain` (negative: the domain of CYCLONEDDS_URI's configuration, else 0)
/// with USER_DATA "enclave=/;" as rmw_cyclonedds sets it; or why it failed (kIo).
/// `discovery` beyond the default creates the domain with CYCLONEDDS_URI's configuration plus
/// multicast discovery and the peers (domain 0 when `domain` is negative).
Result<Entity> make_participant(int domain, const Discovery& discovery = {});

/// The Cyclone configuration fragment for `discovery` ("" when it adds nothing).
std::string discovery_config(const Discovery& discovery);

/// "rt/<drone>/<leaf>": the ROS 2 topic /<drone>/<leaf>.
std::string topic_name(std::string_view drone, std::string_view leaf);

/// A reader or writer of `type` on `topic` with `profile`; a negative handle on failure
/// (dds_strretcode tells why). The topic is created on the participant if needed.
dds_entity_t make_reader(dds_entity_t participant, const dds_topic_descriptor_t& type, const std::string& topic,
                         Profile profile);
dds_entity_t make_writer(dds_entity_t participant, const dds_topic_descriptor_t& type, const std::string& topic,
                         Profile profile);

/// The wall clock as DDS stamps it [s].
double wall_now_s();

}  // namespace flockxr::dds
